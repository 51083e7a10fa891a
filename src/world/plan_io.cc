#include "salient/world/plan_io.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <set>
#include <sstream>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/io/yaml_input.h"

namespace salient {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

std::string Stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
  return base;
}

// Reads one YAML document into a FloorPlan, failing with file:line: key.
class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  FloorPlan Parse(const std::string& text, PlanSourceLines* lines) {
    YAML::Node loaded;
    try {
      loaded = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw InputError(file_, e.mark.line + 1, "", "invalid YAML: " + e.msg);
    }
    const YAML::Node& root = loaded;
    if (!root.IsMap()) {
      Fail(
          root, "",
          "expected a YAML mapping starting with 'salient_plan: 1', got " + DescribeYamlNode(root));
    }
    const YAML::Node version = root["salient_plan"];
    if (!version)
      Fail(root, "salient_plan", "missing; expected 'salient_plan: 1' (format version)");
    int v = 0;
    if (!version.IsScalar() || !YAML::convert<int>::decode(version, v) || v != 1) {
      Fail(version, "salient_plan", "expected format version 1, got " + DescribeYamlNode(version));
    }
    CheckKeys(
        root, "",
        {"salient_plan", "name", "walls", "obstacles", "cylinders", "keep_out", "route", "robot"});

    FloorPlan plan;
    plan.source_path = file_;
    plan.name = root["name"] ? String(root["name"], "name") : Stem(file_);

    const YAML::Node walls = root["walls"];
    if (!walls) Fail(root, "walls", "missing; expected a list of walls {name, points}");
    ForEach(walls, "walls", [&](const YAML::Node& w, const std::string& key, size_t i) {
      CheckMap(w, key);
      CheckKeys(w, key, {"name", "points"});
      Wall wall;
      wall.name = w["name"] ? String(w["name"], key + ".name") : "wall_" + std::to_string(i);
      wall.points = Points(Required(w, key, "points"), key + ".points", 2, "[x, y] points");
      for (size_t j = 1; j < wall.points.size(); ++j) {
        if (wall.points[j] == wall.points[j - 1]) {
          Fail(w["points"][j], key + ".points[" + std::to_string(j) + "]",
               "expected a point different from the previous one (zero-length segment)");
        }
      }
      plan.walls.push_back(std::move(wall));
    });
    if (plan.walls.empty()) Fail(walls, "walls", "expected at least one wall");

    if (root["obstacles"]) {
      ForEach(root["obstacles"], "obstacles",
              [&](const YAML::Node& o, const std::string& key, size_t i) {
                CheckMap(o, key);
                CheckKeys(o, key, {"name", "kind", "polygon", "box"});
                Obstacle ob;
                ob.name =
                    o["name"] ? String(o["name"], key + ".name") : "obstacle_" + std::to_string(i);
                ob.kind = o["kind"] ? String(o["kind"], key + ".kind") : "obstacle";
                ob.polygon = Shape(o, key);
                if (lines) lines->obstacles.push_back(Line(o));
                plan.obstacles.push_back(std::move(ob));
              });
    }
    if (root["cylinders"]) {
      ForEach(root["cylinders"], "cylinders",
              [&](const YAML::Node& c, const std::string& key, size_t i) {
                CheckMap(c, key);
                CheckKeys(c, key, {"name", "center", "radius"});
                CylinderObject cyl;
                cyl.name =
                    c["name"] ? String(c["name"], key + ".name") : "cylinder_" + std::to_string(i);
                cyl.circle.center = Point(Required(c, key, "center"), key + ".center");
                cyl.circle.radius_m = Positive(Required(c, key, "radius"), key + ".radius");
                if (lines) lines->cylinders.push_back(Line(c));
                plan.cylinders.push_back(std::move(cyl));
              });
    }
    if (root["keep_out"]) {
      ForEach(root["keep_out"], "keep_out",
              [&](const YAML::Node& z, const std::string& key, size_t i) {
                CheckMap(z, key);
                CheckKeys(z, key, {"name", "polygon", "box"});
                KeepOutZone zone;
                zone.name =
                    z["name"] ? String(z["name"], key + ".name") : "keep_out_" + std::to_string(i);
                zone.polygon = Shape(z, key);
                plan.keep_out.push_back(std::move(zone));
              });
    }
    std::vector<int> waypoint_lines;
    if (root["route"]) {
      const YAML::Node& r = root["route"];
      CheckMap(r, "route");
      CheckKeys(r, "route", {"speed", "waypoints"});
      if (r["speed"]) plan.route.speed_mps = Positive(r["speed"], "route.speed");
      const YAML::Node wp = Required(r, "route", "waypoints");
      plan.route.waypoints = Points(wp, "route.waypoints", 2, "[x, y] waypoints");
      for (size_t i = 0; i < wp.size(); ++i) waypoint_lines.push_back(Line(wp[i]));
    }
    if (root["robot"]) {
      const YAML::Node r = root["robot"];
      CheckMap(r, "robot");
      CheckKeys(r, "robot", {"radius", "active_sonars", "beam_width_deg", "max_range"});
      if (r["radius"]) plan.overrides.robot_radius_m = Positive(r["radius"], "robot.radius");
      if (r["max_range"]) plan.overrides.max_range_m = Positive(r["max_range"], "robot.max_range");
      if (r["beam_width_deg"]) {
        const double deg = Number(r["beam_width_deg"], "robot.beam_width_deg");
        if (!(deg > 0.0 && deg < 180.0)) {
          Fail(r["beam_width_deg"], "robot.beam_width_deg", "expected degrees in (0, 180)");
        }
        plan.overrides.beam_width_rad = deg * kDegToRad;
      }
      if (r["active_sonars"]) plan.overrides.active_sonars = Sonars(r["active_sonars"]);
    }
    if (lines) lines->waypoints = waypoint_lines;
    return plan;
  }

 private:
  static int Line(const YAML::Node& n) { return n.Mark().line + 1; }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key,
                         const std::string& message) const {
    throw InputError(file_, Line(n), key, message);
  }

  void CheckMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) Fail(n, key, "expected a mapping, got " + DescribeYamlNode(n));
  }

  void CheckKeys(const YAML::Node& map, const std::string& key,
                 std::initializer_list<const char*> allowed) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!seen.insert(k).second) {
        Fail(it->first, key.empty() ? k : key + "." + k, "duplicate key");
      }
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || k == a;
        list += std::string(list.empty() ? "" : ", ") + a;
      }
      if (!known) {
        Fail(it->first, key.empty() ? k : key + "." + k, "unknown key; expected one of: " + list);
      }
    }
  }

  YAML::Node Required(const YAML::Node& map, const std::string& key, const char* child) const {
    const YAML::Node n = map[child];
    if (!n) Fail(map, key + "." + child, "missing");
    return n;
  }

  template <typename F>
  void ForEach(const YAML::Node& list, const std::string& key, F&& f) const {
    if (!list.IsSequence()) Fail(list, key, "expected a list, got " + DescribeYamlNode(list));
    for (size_t i = 0; i < list.size(); ++i) {
      f(list[i], key + "[" + std::to_string(i) + "]", i);
    }
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a string, got " + DescribeYamlNode(n));
    return n.Scalar();
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
      Fail(n, key, "expected a number, got " + DescribeYamlNode(n));
    }
    if (!std::isfinite(v)) Fail(n, key, "expected a finite number, got " + DescribeYamlNode(n));
    return v;
  }

  double Positive(const YAML::Node& n, const std::string& key) const {
    const double v = Number(n, key);
    if (!(v > 0.0)) Fail(n, key, "expected a positive number, got " + DescribeYamlNode(n));
    return v;
  }

  Vec2 Point(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) {
      Fail(n, key, "expected an [x, y] point, got " + DescribeYamlNode(n));
    }
    return {Number(n[0], key), Number(n[1], key)};
  }

  std::vector<Vec2> Points(const YAML::Node& n, const std::string& key, size_t min_count,
                           const char* what) const {
    if (!n.IsSequence() || n.size() < min_count) {
      Fail(n, key,
           "expected at least " + std::to_string(min_count) + " " + what + ", got " +
               (n.IsSequence() ? std::to_string(n.size()) : DescribeYamlNode(n)));
    }
    std::vector<Vec2> out;
    for (size_t i = 0; i < n.size(); ++i) {
      out.push_back(Point(n[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  // A polygon given as `polygon: [[x, y], ...]` or `box: {center, size, angle_deg}`.
  Polygon Shape(const YAML::Node& o, const std::string& key) const {
    const YAML::Node poly = o["polygon"];
    const YAML::Node box = o["box"];
    if (poly && box) Fail(o, key, "expected either 'polygon' or 'box', not both");
    if (!poly && !box) Fail(o, key + ".polygon", "missing; expected 'polygon' or 'box'");
    Polygon polygon;
    if (poly) {
      polygon.vertices = Points(poly, key + ".polygon", 3, "[x, y] points");
      const std::string problem = PolygonProblem(polygon);
      if (!problem.empty()) Fail(poly, key + ".polygon", problem);
      return polygon;
    }
    const std::string bkey = key + ".box";
    CheckMap(box, bkey);
    CheckKeys(box, bkey, {"center", "size", "angle_deg"});
    const Vec2 c = Point(Required(box, bkey, "center"), bkey + ".center");
    const YAML::Node size = Required(box, bkey, "size");
    const Vec2 s = Point(size, bkey + ".size");
    if (!(s.x() > 0.0 && s.y() > 0.0)) {
      Fail(size, bkey + ".size", "expected positive [size_x, size_y]");
    }
    const double a =
        box["angle_deg"] ? Number(box["angle_deg"], bkey + ".angle_deg") * kDegToRad : 0.0;
    const double ca = std::cos(a), sa = std::sin(a);
    for (const Vec2& corner :
         {Vec2(-0.5, -0.5), Vec2(0.5, -0.5), Vec2(0.5, 0.5), Vec2(-0.5, 0.5)}) {
      const Vec2 d = corner.cwiseProduct(s);
      polygon.vertices.push_back(c + Vec2(ca * d.x() - sa * d.y(), sa * d.x() + ca * d.y()));
    }
    return polygon;
  }

  std::vector<int> Sonars(const YAML::Node& n) const {
    const std::string key = "robot.active_sonars";
    if (!n.IsSequence() || n.size() == 0) {
      Fail(n, key, "expected a non-empty list of sonar numbers 0..15, got " + DescribeYamlNode(n));
    }
    std::vector<int> out;
    std::set<int> seen;
    const int count = SonarRing::Pioneer3DX().size();
    for (size_t i = 0; i < n.size(); ++i) {
      int s = -1;
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!n[i].IsScalar() || !YAML::convert<int>::decode(n[i], s) || s < 0 || s >= count) {
        Fail(n[i], k,
             "expected a sonar number 0.." + std::to_string(count - 1) + ", got " +
                 DescribeYamlNode(n[i]));
      }
      if (!seen.insert(s).second) Fail(n[i], k, "sonar " + std::to_string(s) + " listed twice");
      out.push_back(s);
    }
    return out;
  }

  std::string file_;
};

// Shortest text that parses back to exactly v.
std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// A degree value whose conversion back to radians gives exactly `rad`.
std::string Degrees(double rad) {
  double deg = rad / kDegToRad;
  for (int i = 0; i < 8 && deg * kDegToRad != rad; ++i) {
    deg = std::nextafter(deg, deg * kDegToRad < rad ? INFINITY : -INFINITY);
  }
  return Num(deg);
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string PointText(const Vec2& p) { return "[" + Num(p.x()) + ", " + Num(p.y()) + "]"; }

std::string PointsText(const std::vector<Vec2>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + PointText(points[i]);
  return s + "]";
}

}  // namespace

FloorPlan ParsePlanYaml(const std::string& text, const std::string& name,
                        const PlanLoadOptions& options, PlanSourceLines* lines) {
  PlanSourceLines local;
  PlanSourceLines* out = lines ? lines : &local;
  *out = PlanSourceLines{};
  FloorPlan plan = Parser(name).Parse(text, out);
  if (options.validate) ValidatePlan(plan, options.validation, out->waypoints);
  return plan;
}

FloorPlan LoadPlanYaml(const std::string& path, const PlanLoadOptions& options) {
  return ParsePlanYaml(ReadFile(path), path, options);
}

std::string FormatPlanYaml(const FloorPlan& plan) {
  std::ostringstream s;
  s << "# salient floor plan (native format, metres / degrees)\n";
  s << "salient_plan: 1\n";
  s << "name: " << Quote(plan.name) << "\n";
  s << "walls:" << (plan.walls.empty() ? " []" : "") << "\n";
  for (const Wall& w : plan.walls) {
    s << "  - name: " << Quote(w.name) << "\n";
    s << "    points: " << PointsText(w.points) << "\n";
  }
  if (!plan.obstacles.empty()) {
    s << "obstacles:\n";
    for (const Obstacle& o : plan.obstacles) {
      s << "  - name: " << Quote(o.name) << "\n";
      s << "    kind: " << Quote(o.kind) << "\n";
      s << "    polygon: " << PointsText(o.polygon.vertices) << "\n";
    }
  }
  if (!plan.cylinders.empty()) {
    s << "cylinders:\n";
    for (const CylinderObject& c : plan.cylinders) {
      s << "  - {name: " << Quote(c.name) << ", center: " << PointText(c.circle.center)
        << ", radius: " << Num(c.circle.radius_m) << "}\n";
    }
  }
  if (!plan.keep_out.empty()) {
    s << "keep_out:\n";
    for (const KeepOutZone& z : plan.keep_out) {
      s << "  - name: " << Quote(z.name) << "\n";
      s << "    polygon: " << PointsText(z.polygon.vertices) << "\n";
    }
  }
  if (!plan.route.waypoints.empty()) {
    s << "route:\n";
    s << "  speed: " << Num(plan.route.speed_mps) << "\n";
    s << "  waypoints:\n";
    for (const Vec2& p : plan.route.waypoints) s << "    - " << PointText(p) << "\n";
  }
  const PlanOverrides& o = plan.overrides;
  if (o.robot_radius_m || o.active_sonars || o.beam_width_rad || o.max_range_m) {
    s << "robot:\n";
    if (o.robot_radius_m) s << "  radius: " << Num(*o.robot_radius_m) << "\n";
    if (o.active_sonars) {
      s << "  active_sonars: [";
      for (size_t i = 0; i < o.active_sonars->size(); ++i) {
        s << (i ? ", " : "") << (*o.active_sonars)[i];
      }
      s << "]\n";
    }
    if (o.beam_width_rad) s << "  beam_width_deg: " << Degrees(*o.beam_width_rad) << "\n";
    if (o.max_range_m) s << "  max_range: " << Num(*o.max_range_m) << "\n";
  }
  return s.str();
}

void SavePlanYaml(const std::string& path, const FloorPlan& plan) {
  WriteFileAtomic(path, FormatPlanYaml(plan));
}

}  // namespace salient
