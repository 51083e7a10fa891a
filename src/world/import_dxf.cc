#include "salient/world/import_dxf.h"

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <regex>
#include <utility>

#include "salient/geometry/angles.h"
#include "salient/io/error.h"
#include "salient/world/import_aria.h"

namespace salient {
namespace {

std::string Stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

// A model-space entity in drawing units, already flattened to points.
struct RawEntity {
  enum Kind { kLine, kPolyline, kCircle } kind = kLine;
  std::string layer;
  std::vector<Vec2> points;  // line: 2 points; polyline: vertices (arcs sampled)
  bool closed = false;
  Vec2 center = Vec2::Zero();  // circle
  double radius = 0.0;
};

// At most this many chords per arc (a drawing's bulge can describe an arc of
// astronomical radius, whose chord-error step underflows to 0).
constexpr int kMaxArcSamples = 4096;

// Arc samples from angle a0 over `sweep` (radians, signed), both ends
// included, with chord limits given in drawing units: the step keeps the
// sagitta radius·(1 − cos(step/2)) ≤ max_error, i.e. step = 2·acos(1 − e/r),
// ≈ 2·sqrt(2e/r) when e/r is too small for acos in double precision.
std::vector<Vec2> SampleArc(const Vec2& center, double radius, double a0, double sweep,
                            double max_step, double max_error) {
  double step = max_step;
  if (radius > max_error) {
    const double x = max_error / radius;
    step = std::min(step, x < 1e-8 ? 2.0 * std::sqrt(2.0 * x) : 2.0 * std::acos(1.0 - x));
  }
  const double chords = std::ceil(std::abs(sweep) / step);
  const int n = chords >= 1.0 && chords <= kMaxArcSamples ? static_cast<int>(chords)
                : chords > kMaxArcSamples                 ? kMaxArcSamples
                                                          : 1;
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + sweep * i / n;
    pts.push_back(center + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

class Collector : public DL_CreationAdapter {
 public:
  // Chord errors are converted to drawing units with $INSUNITS, which the
  // HEADER section delivers before the entities.
  explicit Collector(const DxfImportOptions& options) : options_(options) {}

  // Sees every group before dxflib converts it (dxflib turns unparsable
  // numbers such as "nan" into 0): remembers the first floating-point group
  // whose value is not a finite number.
  void processCodeValuePair(unsigned int code, const std::string& value) override {
    ++pairs_;
    const bool real = (code >= 10 && code <= 59) || (code >= 110 && code <= 149) ||
                      (code >= 210 && code <= 239) || (code >= 1010 && code <= 1059);
    if (!real || !bad_value_.empty()) return;
    const char* begin = value.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    while (end != nullptr && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
    if (end == begin || end == nullptr || *end != '\0' || !std::isfinite(v)) {
      bad_value_ = value;
      bad_code_ = static_cast<int>(code);
      bad_line_ = 2 * pairs_;  // the value line of the pair (no comments counted)
    }
  }
  const std::string& bad_value() const { return bad_value_; }
  int bad_code() const { return bad_code_; }
  int bad_line() const { return bad_line_; }

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits_ = value;
  }
  void addBlock(const DL_BlockData&) override {
    Flush();
    in_block_ = true;
  }
  void endBlock() override {
    Flush();
    in_block_ = false;
  }
  // (dxflib calls endSection() at the start of every entity, so it cannot end
  // a polyline; the next entity, SEQEND or the end of the file does.)
  void endSequence() override { Flush(); }

  void addLine(const DL_LineData& d) override {
    Flush();
    if (in_block_) return;
    RawEntity e;
    e.kind = RawEntity::kLine;
    e.layer = attributes.getLayer();
    e.points = {Vec2(d.x1, d.y1), Vec2(d.x2, d.y2)};
    entities_.push_back(std::move(e));
  }
  void addArc(const DL_ArcData& d) override {
    Flush();
    if (in_block_) return;
    // Counter-clockwise from angle1 to angle2, in (0, 2π]. Each angle is
    // reduced first (fmod is exact), so angles of any finite size neither
    // overflow the difference nor need a loop of 2π steps.
    double sweep = DegToRad(std::fmod(d.angle2, 360.0) - std::fmod(d.angle1, 360.0));
    sweep = std::fmod(sweep, 2.0 * kPi);
    if (sweep <= 0.0) sweep += 2.0 * kPi;
    RawEntity e;
    e.kind = RawEntity::kPolyline;
    e.layer = attributes.getLayer();
    e.points = SampleArc(Vec2(d.cx, d.cy), d.radius, DegToRad(std::fmod(d.angle1, 360.0)), sweep,
                         options_.arc_max_step_rad, MaxErrorUnits(d.radius));
    if (Mirrored()) Mirror(&e);
    entities_.push_back(std::move(e));
  }
  void addCircle(const DL_CircleData& d) override {
    Flush();
    if (in_block_) return;
    RawEntity e;
    e.kind = RawEntity::kCircle;
    e.layer = attributes.getLayer();
    e.center = Vec2(d.cx, d.cy);
    e.radius = d.radius;
    if (Mirrored()) e.center.x() = -e.center.x();
    entities_.push_back(std::move(e));
  }
  void addPolyline(const DL_PolylineData& d) override {
    Flush();
    if (in_block_) return;
    if (d.flags & (16 | 64)) {  // polygon / polyface meshes: not 2D outlines
      ++skipped_["POLYLINE mesh"];
      return;
    }
    poly_ = std::make_unique<RawEntity>();
    poly_->kind = RawEntity::kPolyline;
    poly_->layer = attributes.getLayer();
    poly_->closed = (d.flags & 1) != 0;
    bulges_.clear();
    mirrored_poly_ = Mirrored();
  }
  void addVertex(const DL_VertexData& d) override {
    if (!poly_) return;
    poly_->points.emplace_back(d.x, d.y);
    bulges_.push_back(d.bulge);
  }
  void addInsert(const DL_InsertData&) override {
    Flush();
    if (!in_block_) ++skipped_["INSERT (block reference)"];
  }
  void addEllipse(const DL_EllipseData&) override { Skip("ELLIPSE"); }
  void addSpline(const DL_SplineData&) override { Skip("SPLINE"); }
  void addPoint(const DL_PointData&) override { Skip("POINT"); }
  void addText(const DL_TextData&) override { Flush(); }
  void addMText(const DL_MTextData&) override { Flush(); }
  void addHatch(const DL_HatchData&) override { Skip("HATCH"); }
  void addSolid(const DL_SolidData&) override { Skip("SOLID"); }

  // Ends the polyline being collected, expanding bulges into arcs.
  void Flush() {
    if (!poly_) return;
    std::unique_ptr<RawEntity> p = std::move(poly_);
    const size_t n = p->points.size();
    if (n < 2) return;
    std::vector<Vec2> pts;
    const size_t edges = p->closed ? n : n - 1;
    for (size_t i = 0; i < edges; ++i) {
      const Vec2 a = p->points[i], b = p->points[(i + 1) % n];
      const double bulge = bulges_[i];
      if (pts.empty()) pts.push_back(a);
      const double chord = (b - a).norm();
      if (std::abs(bulge) < 1e-9 || chord <= 0.0) {
        pts.push_back(b);
        continue;
      }
      const double theta = 4.0 * std::atan(bulge);  // signed included angle
      const double radius = chord / (2.0 * std::abs(std::sin(theta / 2.0)));
      const Vec2 mid = 0.5 * (a + b);
      const Vec2 left = Vec2(-(b - a).y(), (b - a).x()) / chord;
      const Vec2 center = mid + left * (0.5 * chord / std::tan(theta / 2.0));
      const double a0 = std::atan2(a.y() - center.y(), a.x() - center.x());
      std::vector<Vec2> arc =
          SampleArc(center, radius, a0, theta, options_.arc_max_step_rad, MaxErrorUnits(radius));
      arc.back() = b;  // exact end point
      pts.insert(pts.end(), arc.begin() + 1, arc.end());
    }
    if (p->closed) {
      pts.back() = pts.front();  // closed outline: first point repeated
    }
    p->points = std::move(pts);
    if (mirrored_poly_) Mirror(p.get());
    entities_.push_back(std::move(*p));
  }

  int insunits() const { return insunits_; }
  std::vector<RawEntity>& entities() { return entities_; }
  const std::map<std::string, int>& skipped() const { return skipped_; }

 private:
  bool Mirrored() {
    const DL_Extrusion* ex = getExtrusion();
    return ex != nullptr && ex->getDirection()[2] < 0.0;
  }
  static void Mirror(RawEntity* e) {
    for (Vec2& p : e->points) p.x() = -p.x();
  }
  void Skip(const std::string& what) {
    Flush();
    if (!in_block_) ++skipped_[what];
  }
  double MaxErrorUnits(double radius) const {
    const double scale = UnitScale();
    const double err = options_.arc_max_chord_error_m / scale;
    return std::min(err, 0.5 * radius);
  }
  double UnitScale() const {
    if (options_.units_scale_m > 0.0) return options_.units_scale_m;
    const double s = DxfInsUnitsToMetres(insunits_);
    return s > 0.0 ? s : options_.unitless_scale_m;
  }

  const DxfImportOptions& options_;
  int insunits_ = 0;
  int pairs_ = 0;
  std::string bad_value_;
  int bad_code_ = 0;
  int bad_line_ = 0;
  bool in_block_ = false;
  bool mirrored_poly_ = false;
  std::unique_ptr<RawEntity> poly_;
  std::vector<double> bulges_;
  std::vector<RawEntity> entities_;
  std::map<std::string, int> skipped_;
};

std::regex MakeRegex(const std::string& pattern, const std::string& key, const std::string& path) {
  try {
    return std::regex(pattern, std::regex::ECMAScript | std::regex::icase);
  } catch (const std::regex_error& e) {
    throw InputError(path, 0, key, "invalid regular expression '" + pattern + "': " + e.what());
  }
}

Polygon CirclePolygon(const Vec2& c, double r, const DxfImportOptions& o) {
  std::vector<Vec2> pts = SampleArc(c, r, 0.0, 2.0 * kPi, o.arc_max_step_rad,
                                    std::min(o.arc_max_chord_error_m, 0.5 * r));
  pts.pop_back();  // the closing point repeats the first
  Polygon poly;
  poly.vertices = std::move(pts);
  return poly;
}

bool IsClosed(const std::vector<Vec2>& pts) {
  return pts.size() >= 4 && (pts.front() - pts.back()).norm() < 1e-9;
}

// A closed point list (first repeated) as a CCW polygon without the repeat.
Polygon ToPolygon(std::vector<Vec2> pts) {
  pts.pop_back();
  Polygon poly;
  poly.vertices = std::move(pts);
  if (poly.SignedArea() < 0.0) std::reverse(poly.vertices.begin(), poly.vertices.end());
  return poly;
}

}  // namespace

double DxfInsUnitsToMetres(int insunits) {
  switch (insunits) {
    case 1:
      return 0.0254;  // inches
    case 2:
      return 0.3048;  // feet
    case 3:
      return 1609.344;  // miles
    case 4:
      return 0.001;  // millimetres
    case 5:
      return 0.01;  // centimetres
    case 6:
      return 1.0;  // metres
    case 7:
      return 1000.0;  // kilometres
    case 8:
      return 0.0254e-6;  // microinches
    case 9:
      return 0.0254e-3;  // mils
    case 10:
      return 0.9144;  // yards
    case 11:
      return 1e-10;  // angstroms
    case 12:
      return 1e-9;  // nanometres
    case 13:
      return 1e-6;  // microns
    case 14:
      return 0.1;  // decimetres
    default:
      return 0.0;
  }
}

namespace {

// dxflib trusts a few values it reads and crashes on hostile ones:
//  * it sizes arrays from counts (LWPOLYLINE 90: vertices; SPLINE 72/73/74:
//    knots, control and fit points; LEADER 76: vertices) with
//    `new double[4 * n]` in int arithmetic and no bound, so n = 2^29 overflows
//    the size and n = 10^9 asks for gigabytes;
//  * a 999 comment "dxflib" with nothing after it makes it call substr(7) on
//    a 6-character string, which throws out of the reader with the file open.
// Every counted item needs at least a few bytes of the file, so a count
// above the file's size is refused, as is that comment, before dxflib reads
// the file. To see the groups exactly as dxflib does, this replays its
// reader (DL_Dxf::in, readDxfGroups, getStrippedLine and processDXFGroup in
// dl_dxf.cpp, dxflib 3.26): lines come from fgets in chunks of
// DL_DXF_MAXLINE bytes, a chunk that is empty or starts with NUL leaves the
// previous code or value in place, a code is strtol's value cast to int
// (so "090" and 2^32 + 90 are 90), codes 0 and 9 switch the current object,
// and handlers see only codes below DL_DXF_MAXGROUPCODE.
// Throws InputError naming the value's line.
void CheckDxfHazards(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> fp(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!fp) throw InputError(path, 0, "", "cannot open the DXF file");
  std::fseek(fp.get(), 0, SEEK_END);
  const long bytes = std::ftell(fp.get());
  std::rewind(fp.get());

  int newlines = 0;  // newlines consumed so far; the next chunk starts on line newlines + 1
  char chunk[DL_DXF_MAXLINE];
  // getStrippedLine: returns false at end of file; `*s` keeps its value when
  // fgets gives nothing or a chunk that starts with NUL.
  auto next = [&](std::string* s, bool strip_space, int* first_line) {
    if (std::feof(fp.get())) return false;
    *first_line = newlines + 1;
    const char* line = std::fgets(chunk, sizeof chunk, fp.get());
    // A read error (a directory, say) never sets EOF: dxflib would loop.
    if (line == nullptr && std::ferror(fp.get())) {
      throw InputError(path, *first_line, "", "cannot read the DXF file");
    }
    if (line == nullptr || line[0] == '\0') return true;
    std::string text(line);
    if (!text.empty() && text.back() == '\n') ++newlines;
    auto strippable = [&](char c) {
      return c == '\n' || c == '\r' || (strip_space && (c == ' ' || c == '\t'));
    };
    while (!text.empty() && strippable(text.back())) text.pop_back();
    if (strip_space) text.erase(0, text.find_first_not_of(" \t"));
    *s = text;
    return true;
  };

  std::string code_text, value, object;
  int code_line = 0, value_line = 0;
  do {
    if (!next(&code_text, true, &code_line) || !next(&value, false, &value_line)) continue;
    const int code = static_cast<int>(std::strtol(code_text.c_str(), nullptr, 10));
    if (code == 999 && value.rfind("dxflib", 0) == 0 && value.size() < 7) {
      throw InputError(path, value_line, "group 999",
                       "expected 'dxflib <version>' in a dxflib comment, got '" + value + "'");
    }
    if (code == 0 || code == 9) {
      object = value;
      continue;
    }
    if (code < 0 || code >= DL_DXF_MAXGROUPCODE) continue;
    const bool count = (object == "LWPOLYLINE" && code == 90) ||
                       (object == "SPLINE" && (code == 72 || code == 73 || code == 74)) ||
                       (object == "LEADER" && code == 76);
    if (!count) continue;
    const int n = static_cast<int>(std::strtol(value.c_str(), nullptr, 10));  // DL_Dxf::toInt
    if (n > bytes) {
      throw InputError(path, value_line, object + " group " + std::to_string(code),
                       "expected a count of at most the file size (" + std::to_string(bytes) +
                           "), got '" + value + "'");
    }
  } while (!std::feof(fp.get()));
}

}  // namespace

ImportedPlan ImportDxf(const std::string& path, const DxfImportOptions& options) {
  const std::regex walls_re = MakeRegex(options.walls_layer_regex, "walls_layer_regex", path);
  const std::regex furn_re =
      MakeRegex(options.furniture_layer_regex, "furniture_layer_regex", path);
  const std::regex keep_re = MakeRegex(options.keep_out_layer_regex, "keep_out_layer_regex", path);
  CheckDxfHazards(path);
  Collector collector(options);
  DL_Dxf dxf;
  if (!dxf.in(path, &collector)) throw InputError(path, 0, "", "dxflib could not read the file");
  collector.Flush();
  if (!collector.bad_value().empty()) {
    throw InputError(path, collector.bad_line(), "group " + std::to_string(collector.bad_code()),
                     "expected a finite number, got '" + collector.bad_value() + "'");
  }

  ImportedPlan out;
  out.plan.name = Stem(path);
  out.plan.source_path = path;
  double scale = options.units_scale_m;
  if (scale <= 0.0) {
    scale = DxfInsUnitsToMetres(collector.insunits());
    if (scale <= 0.0) {
      scale = options.unitless_scale_m;
      out.notes.push_back("$INSUNITS " + std::to_string(collector.insunits()) +
                          " (unitless): " + std::to_string(scale) + " m per drawing unit assumed");
    } else {
      out.notes.push_back("$INSUNITS " + std::to_string(collector.insunits()) + ": " +
                          std::to_string(scale) + " m per drawing unit");
    }
  }

  std::map<std::string, DxfLayerRole> role_of;
  auto role = [&](const std::string& layer) {
    auto it = role_of.find(layer);
    if (it != role_of.end()) return it->second;
    DxfLayerRole r = options.default_role;
    if (std::regex_search(layer, keep_re)) {
      r = DxfLayerRole::kKeepOut;
    } else if (std::regex_search(layer, furn_re)) {
      r = DxfLayerRole::kFurniture;
    } else if (std::regex_search(layer, walls_re)) {
      r = DxfLayerRole::kWalls;
    }
    role_of.emplace(layer, r);
    return r;
  };

  // Segments of LINEs per (role, layer), chained after all are read.
  std::map<std::pair<DxfLayerRole, std::string>, std::vector<Segment>> lines;
  int open_keep_out = 0, bad_polygons = 0;
  // Adds a closed or open point list of the given role.
  auto add_outline = [&](DxfLayerRole r, const std::string& layer, std::vector<Vec2> pts) {
    const bool closed = IsClosed(pts);
    if (r == DxfLayerRole::kKeepOut) {
      if (!closed) {
        ++open_keep_out;
        return;
      }
      Polygon poly = ToPolygon(std::move(pts));
      if (IsSelfIntersecting(poly)) {
        ++bad_polygons;
        return;
      }
      out.plan.keep_out.push_back({layer + "_" + std::to_string(out.plan.keep_out.size()), poly});
      return;
    }
    if (r == DxfLayerRole::kFurniture && closed) {
      Polygon poly = ToPolygon(pts);
      if (!IsSelfIntersecting(poly) && std::abs(poly.SignedArea()) > 0.0) {
        Obstacle ob;
        ob.name = layer + "_" + std::to_string(out.plan.obstacles.size());
        ob.kind = layer;
        ob.polygon = std::move(poly);
        out.plan.obstacles.push_back(std::move(ob));
        return;
      }
      ++bad_polygons;  // kept as a closed wall below
    }
    Wall wall;
    wall.name = layer + "_" + std::to_string(out.plan.walls.size());
    wall.points = std::move(pts);
    out.plan.walls.push_back(std::move(wall));
  };

  int circles_to_polygons = 0;
  // Decimal units (mm, cm, ...) are divided by their integer inverse, so that
  // 2500 mm becomes exactly the double 2.5.
  const double inverse = std::round(1.0 / scale);
  const bool divide = scale < 1.0 && std::abs(1.0 / scale - inverse) < 1e-9 * inverse;
  auto to_metres = [&](double v) { return divide ? v / inverse : v * scale; };
  for (RawEntity& e : collector.entities()) {
    const DxfLayerRole r = role(e.layer);
    if (r == DxfLayerRole::kIgnore) continue;
    for (Vec2& p : e.points) p = Vec2(to_metres(p.x()), to_metres(p.y()));
    e.center = Vec2(to_metres(e.center.x()), to_metres(e.center.y()));
    e.radius = to_metres(e.radius);
    switch (e.kind) {
      case RawEntity::kLine:
        if ((e.points[1] - e.points[0]).norm() > 0.0) {
          lines[{r, e.layer}].push_back({e.points[0], e.points[1]});
        }
        break;
      case RawEntity::kPolyline:
        if (e.points.size() >= 2) add_outline(r, e.layer, std::move(e.points));
        break;
      case RawEntity::kCircle:
        if (e.radius <= 0.0) break;
        if (r != DxfLayerRole::kKeepOut && e.radius <= options.cylinder_max_radius_m) {
          out.plan.cylinders.push_back(
              {e.layer + "_" + std::to_string(out.plan.cylinders.size()), {e.center, e.radius}});
        } else {
          Polygon poly = CirclePolygon(e.center, e.radius, options);
          if (r == DxfLayerRole::kKeepOut) {
            out.plan.keep_out.push_back(
                {e.layer + "_" + std::to_string(out.plan.keep_out.size()), poly});
          } else {
            Obstacle ob;
            ob.name = e.layer + "_" + std::to_string(out.plan.obstacles.size());
            ob.kind = "circle";
            ob.polygon = std::move(poly);
            out.plan.obstacles.push_back(std::move(ob));
            ++circles_to_polygons;
          }
        }
        break;
    }
  }
  // Coordinates must be finite and of building scale (|v| <= 1e6 m).
  auto check = [&](const Vec2& q, const std::string& layer) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || std::abs(q.x()) > 1e6 ||
        std::abs(q.y()) > 1e6) {
      throw InputError(path, 0, "ENTITIES",
                       "layer '" + layer + "': coordinate is not finite or beyond 1e6 m");
    }
  };
  for (const auto& [key, segs] : lines) {
    for (const Segment& sgm : segs) {
      check(sgm.a, key.second);
      check(sgm.b, key.second);
    }
  }
  for (const Wall& w : out.plan.walls) {
    for (const Vec2& q : w.points) check(q, w.name);
  }
  for (const Obstacle& o : out.plan.obstacles) {
    for (const Vec2& q : o.polygon.vertices) check(q, o.name);
  }
  for (const KeepOutZone& k : out.plan.keep_out) {
    for (const Vec2& q : k.polygon.vertices) check(q, k.name);
  }
  for (const CylinderObject& c : out.plan.cylinders) {
    check(c.circle.center, c.name);
    if (!std::isfinite(c.circle.radius_m) || c.circle.radius_m > 1e6) {
      throw InputError(path, 0, "ENTITIES", c.name + ": circle radius is not finite");
    }
  }
  for (auto& [key, segs] : lines) {
    const double tol = 1e-6;
    for (Wall& w : ChainSegmentsIntoWalls(segs, tol, key.second + "_line")) {
      add_outline(key.first, key.second, std::move(w.points));
    }
  }
  if (out.plan.walls.empty() && out.plan.obstacles.empty() && out.plan.cylinders.empty()) {
    throw InputError(
        path, 0, "ENTITIES",
        "no usable geometry (LINE, LWPOLYLINE, POLYLINE, ARC, CIRCLE) on mapped layers");
  }
  out.notes.push_back(std::to_string(out.plan.walls.size()) + " walls, " +
                      std::to_string(out.plan.obstacles.size()) + " obstacles, " +
                      std::to_string(out.plan.cylinders.size()) + " cylinders, " +
                      std::to_string(out.plan.keep_out.size()) + " keep-out zones");
  for (const auto& [layer, r] : role_of) {
    const char* names[] = {"walls", "furniture", "keep-out", "ignored"};
    out.notes.push_back("layer '" + layer + "' -> " + names[static_cast<int>(r)]);
  }
  if (circles_to_polygons > 0) {
    out.notes.push_back(std::to_string(circles_to_polygons) +
                        " circles larger than the cylinder radius became obstacle polygons");
  }
  if (open_keep_out > 0) {
    out.notes.push_back(std::to_string(open_keep_out) +
                        " open outlines on keep-out layers skipped");
  }
  if (bad_polygons > 0) {
    out.notes.push_back(std::to_string(bad_polygons) +
                        " self-intersecting closed outlines kept as walls (or skipped)");
  }
  for (const auto& [what, count] : collector.skipped()) {
    out.notes.push_back(std::to_string(count) + " " + what + " entities ignored");
  }
  return out;
}

}  // namespace salient
