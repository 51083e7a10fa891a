#include "salient/slam/landmark_map.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"

namespace salient {
namespace {

using nlohmann::json;
constexpr int kLandmarkMapVersion = 1;

json Matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (int j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}

struct Reader {
  const std::string& name;

  [[noreturn]] void Fail(const std::string& key, const std::string& msg) const {
    throw InputError(name, 0, key, msg);
  }
  const json& Get(const json& o, const char* k, const std::string& path) const {
    if (!o.is_object() || !o.contains(k)) Fail(path + "." + k, "missing");
    return o.at(k);
  }
  double Num(const json& v, const std::string& key) const {
    if (!v.is_number()) Fail(key, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) Fail(key, "expected a finite number");
    return d;
  }
  int Int(const json& v, const std::string& key) const {
    if (!v.is_number_integer()) Fail(key, "expected an integer");
    return v.get<int>();
  }
  Vec2 Point(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 2) Fail(key, "expected [x, y]");
    return {Num(v[0], key + "[0]"), Num(v[1], key + "[1]")};
  }
  Eigen::MatrixXd Mat(const json& v, int n, const std::string& key) const {
    if (!v.is_array() || static_cast<int>(v.size()) != n)
      Fail(key, "expected a " + std::to_string(n) + "×" + std::to_string(n) + " array");
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i) {
      if (!v[i].is_array() || static_cast<int>(v[i].size()) != n)
        Fail(key, "expected rows of " + std::to_string(n));
      for (int j = 0; j < n; ++j)
        m(i, j) = Num(v[i][j], key + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
    }
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + m.cwiseAbs().maxCoeff()))
      Fail(key, "covariance is not symmetric");
    return m;
  }
};

}  // namespace

std::string LandmarkMapToJson(const LandmarkMap& map) {
  json j;
  j["version"] = kLandmarkMapVersion;
  j["frame"] = "plan";
  j["points"] = json::array();
  for (const PointLandmark& p : map.points) {
    json point = {{"id", p.id},
                  {"position", {p.position.x(), p.position.y()}},
                  {"covariance", Matrix(p.covariance)},
                  {"num_observations", p.num_observations}};
    if (p.surveyed) point["surveyed"] = true;
    j["points"].push_back(point);
  }
  j["lines"] = json::array();
  for (const LineLandmark& l : map.lines) {
    j["lines"].push_back({{"id", l.id},
                          {"end_a", {l.end_a.x(), l.end_a.y()}},
                          {"end_b", {l.end_b.x(), l.end_b.y()}},
                          {"covariance", Matrix(l.covariance)},
                          {"num_observations", l.num_observations}});
  }
  return j.dump(2) + "\n";
}

LandmarkMap ParseLandmarkMapJson(const std::string& text, const std::string& name) {
  const Reader r{name};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(name, 0, "", std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) r.Fail("", "expected a JSON object");
  const int version = r.Int(r.Get(j, "version", ""), "version");
  if (version != kLandmarkMapVersion)
    r.Fail("version", "unsupported version " + std::to_string(version));
  LandmarkMap map;
  const json& pts = r.Get(j, "points", "");
  if (!pts.is_array()) r.Fail("points", "expected an array");
  for (size_t i = 0; i < pts.size(); ++i) {
    const std::string k = "points[" + std::to_string(i) + "]";
    PointLandmark p;
    p.id = r.Int(r.Get(pts[i], "id", k), k + ".id");
    p.position = r.Point(r.Get(pts[i], "position", k), k + ".position");
    p.covariance = r.Mat(r.Get(pts[i], "covariance", k), 2, k + ".covariance");
    p.num_observations = r.Int(r.Get(pts[i], "num_observations", k), k + ".num_observations");
    if (pts[i].contains("surveyed")) {
      if (!pts[i]["surveyed"].is_boolean()) r.Fail(k + ".surveyed", "expected true or false");
      p.surveyed = pts[i]["surveyed"].get<bool>();
    }
    map.points.push_back(p);
  }
  const json& lines = r.Get(j, "lines", "");
  if (!lines.is_array()) r.Fail("lines", "expected an array");
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string k = "lines[" + std::to_string(i) + "]";
    LineLandmark l;
    l.id = r.Int(r.Get(lines[i], "id", k), k + ".id");
    l.end_a = r.Point(r.Get(lines[i], "end_a", k), k + ".end_a");
    l.end_b = r.Point(r.Get(lines[i], "end_b", k), k + ".end_b");
    l.covariance = r.Mat(r.Get(lines[i], "covariance", k), 4, k + ".covariance");
    l.num_observations = r.Int(r.Get(lines[i], "num_observations", k), k + ".num_observations");
    map.lines.push_back(l);
  }
  return map;
}

LandmarkMap ReadLandmarkMap(const std::string& path) {
  return ParseLandmarkMapJson(ReadFile(path), path);
}

void WriteLandmarkMap(const std::string& json_path, const std::string& csv_path,
                      const LandmarkMap& map) {
  WriteFileAtomic(json_path, LandmarkMapToJson(map));
  WriteStreamAtomic(csv_path, [&](std::ostream& os) {
    os.precision(17);
    // Points fill ax, ay and the 2×2 block (c00 c01 c11); lines the 4×4
    // covariance of (a.x, a.y, b.x, b.y), upper triangle row by row.
    os << "kind,id,ax,ay,bx,by,num_observations,c00,c01,c02,c03,c11,c12,c13,c22,c23,c33\n";
    for (const PointLandmark& p : map.points) {
      os << "point," << p.id << ',' << p.position.x() << ',' << p.position.y() << ",,,"
         << p.num_observations << ',' << p.covariance(0, 0) << ',' << p.covariance(0, 1) << ",,,"
         << p.covariance(1, 1) << ",,,,,\n";
    }
    for (const LineLandmark& l : map.lines) {
      os << "line," << l.id << ',' << l.end_a.x() << ',' << l.end_a.y() << ',' << l.end_b.x() << ','
         << l.end_b.y() << ',' << l.num_observations;
      for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j) os << ',' << l.covariance(i, j);
      os << '\n';
    }
  });
}

}  // namespace salient
