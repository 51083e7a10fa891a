#include "salient/batch/sweep.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <set>
#include <sstream>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/io/yaml_input.h"

namespace salient {
namespace {

namespace fs = std::filesystem;

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

// Returns `s` with every character outside [A-Za-z0-9_.+-] replaced by '_'.
std::string Sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '+' || c == '-';
    out.push_back(ok ? c : '_');
  }
  return out.empty() ? "_" : out;
}

// Shortest round-trip text of a number ("30", "0.1").
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  return buf;
}

// Reads one sweep document, failing with file:line: key.
class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {
    dir_ = fs::path(file_).parent_path().string();
  }

  Sweep Parse(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw InputError(file_, e.mark.line + 1, "", "invalid YAML: " + e.msg);
    }
    if (!root.IsMap()) {
      Fail(root, "",
           "expected a mapping starting with 'salient_sweep: 1', got " + DescribeYamlNode(root));
    }
    const YAML::Node version = root["salient_sweep"];
    if (!version) Fail(root, "salient_sweep", "missing; expected 'salient_sweep: 1'");
    if (Int(version, "salient_sweep") != 1) {
      Fail(version, "salient_sweep", "expected format version 1, got " + DescribeYamlNode(version));
    }
    CheckKeys(root, "",
              {"salient_sweep", "name", "maps", "strategies", "sensors", "seeds", "simulation",
               "placement", "metrics", "runs"});
    Sweep sweep;
    sweep.file = file_;
    sweep.name = root["name"] ? String(root["name"], "name") : Stem(file_);

    const YAML::Node maps = Required(root, "", "maps");
    ForEach(maps, "maps", [&](const YAML::Node& m, const std::string& key) {
      sweep.maps.push_back(Map(m, key));
    });
    if (sweep.maps.empty()) Fail(maps, "maps", "expected at least one map");
    std::set<std::string> names;
    for (size_t i = 0; i < sweep.maps.size(); ++i) {
      if (!names.insert(sweep.maps[i].name).second) {
        Fail(maps[i], "maps[" + std::to_string(i) + "]",
             "duplicate map name '" + sweep.maps[i].name + "' (give it a `name:`)");
      }
    }

    if (root["strategies"]) {
      ForEach(root["strategies"], "strategies", [&](const YAML::Node& s, const std::string& key) {
        for (PlacementStrategy& st : Strategies(s, key)) sweep.strategies.push_back(st);
      });
      if (sweep.strategies.empty()) Fail(root["strategies"], "strategies", "expected a strategy");
    } else {
      sweep.strategies.push_back(PlacementStrategy{});
    }

    sweep.sensors = root["sensors"] ? SensorGrid(root["sensors"], "sensors")
                                    : std::vector<SensorSetting>{SensorSetting{}};
    sweep.seeds = root["seeds"] ? Seeds(root["seeds"], "seeds") : std::vector<uint64_t>{1};

    RunSettings& st = sweep.settings;
    if (const YAML::Node sim = root["simulation"]) {
      CheckMap(sim, "simulation");
      CheckKeys(sim, "simulation", {"duration_s"});
      if (sim["duration_s"])
        st.duration_s = NonNegative(sim["duration_s"], "simulation.duration_s");
    }
    if (const YAML::Node p = root["placement"]) {
      CheckMap(p, "placement");
      CheckKeys(p, "placement",
                {"cylinder_radius_m", "min_spacing_m", "candidate_stride_m", "field_resolution_m",
                 "surveyed_sigma_m"});
      if (p["cylinder_radius_m"])
        st.cylinder_radius_m = Positive(p["cylinder_radius_m"], "placement.cylinder_radius_m");
      if (p["min_spacing_m"])
        st.min_spacing_m = NonNegative(p["min_spacing_m"], "placement.min_spacing_m");
      if (p["candidate_stride_m"])
        st.candidate_stride_m = Positive(p["candidate_stride_m"], "placement.candidate_stride_m");
      if (p["field_resolution_m"])
        st.field_resolution_m = Positive(p["field_resolution_m"], "placement.field_resolution_m");
      if (p["surveyed_sigma_m"])
        st.surveyed_sigma_m = NonNegative(p["surveyed_sigma_m"], "placement.surveyed_sigma_m");
    }
    if (const YAML::Node m = root["metrics"]) {
      CheckMap(m, "metrics");
      CheckKeys(m, "metrics", {"divergence_ate_m", "curve_step_s"});
      if (m["divergence_ate_m"])
        st.divergence_ate_m = Positive(m["divergence_ate_m"], "metrics.divergence_ate_m");
      if (m["curve_step_s"]) st.curve_step_s = Positive(m["curve_step_s"], "metrics.curve_step_s");
    }

    // The grid is a product: cap it before expanding it (a typo such as
    // seeds: {count: 1000000} times a sensor grid would otherwise try to
    // build billions of run specs).
    const double grid = static_cast<double>(sweep.maps.size()) * sweep.strategies.size() *
                        sweep.sensors.size() * sweep.seeds.size();
    const YAML::Node extra = root["runs"];
    const double listed = extra && extra.IsSequence() ? static_cast<double>(extra.size()) : 0.0;
    if (grid + listed > kMaxRuns) {
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    "the sweep expands to %.0f runs (%zu maps x %zu strategies x %zu sensor "
                    "settings x %zu seeds + %.0f listed), more than %d",
                    grid + listed, sweep.maps.size(), sweep.strategies.size(), sweep.sensors.size(),
                    sweep.seeds.size(), listed, kMaxRuns);
      Fail(root, "", buf);
    }
    std::set<std::string> hashes;
    auto add = [&](RunSpec run) {
      if (!hashes.insert(run.config_hash).second) return;
      run.index = static_cast<int>(sweep.runs.size());
      sweep.runs.push_back(std::move(run));
    };
    for (const SweepMap& map : sweep.maps)
      for (const PlacementStrategy& strategy : sweep.strategies)
        for (const SensorSetting& sensor : sweep.sensors)
          for (uint64_t seed : sweep.seeds) add(MakeRunSpec(map, strategy, sensor, seed, st));

    if (const YAML::Node runs = root["runs"]) {
      ForEach(runs, "runs", [&](const YAML::Node& r, const std::string& key) {
        CheckMap(r, key);
        CheckKeys(r, key,
                  {"map", "strategy", "seed", "active_sonars", "beam_width_deg", "noise_scale",
                   "odom_error_scale"});
        const YAML::Node m = Required(r, key, "map");
        const std::string ms = String(m, key + ".map");
        std::optional<SweepMap> map;
        for (const SweepMap& sm : sweep.maps) {
          if (sm.name == ms || sm.path == ms) map = sm;
        }
        if (!map) map = Map(m, key + ".map");
        PlacementStrategy strategy;
        if (r["strategy"]) {
          const std::vector<PlacementStrategy> s = Strategies(r["strategy"], key + ".strategy");
          if (s.size() != 1) Fail(r["strategy"], key + ".strategy", "expected a single strategy");
          strategy = s.front();
        }
        SensorSetting sensor;
        if (r["active_sonars"]) sensor.active_sonars = Sonars(r["active_sonars"], key);
        if (r["beam_width_deg"]) sensor.beam_width_deg = Beam(r["beam_width_deg"], key);
        if (r["noise_scale"])
          sensor.noise_scale = NonNegative(r["noise_scale"], key + ".noise_scale");
        if (r["odom_error_scale"])
          sensor.odom_error_scale = NonNegative(r["odom_error_scale"], key + ".odom_error_scale");
        const uint64_t seed = Seed(Required(r, key, "seed"), key + ".seed");
        add(MakeRunSpec(*map, strategy, sensor, seed, st));
      });
    }
    return sweep;
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key,
                         const std::string& message) const {
    const int line = n.IsDefined() ? n.Mark().line + 1 : 0;
    throw InputError(file_, line > 0 ? line : 0, key, message);
  }

  void CheckMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) Fail(n, key, "expected a mapping, got " + DescribeYamlNode(n));
  }

  void CheckKeys(const YAML::Node& n, const std::string& key,
                 std::initializer_list<const char*> allowed) const {
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(kv.first, key.empty() ? k : key + "." + k, "unknown key; expected one of " + list);
      }
    }
  }

  YAML::Node Required(const YAML::Node& n, const std::string& key, const char* child) const {
    const YAML::Node c = n[child];
    const std::string k = key.empty() ? child : key + "." + child;
    if (!c) Fail(n, k, "missing");
    return c;
  }

  void ForEach(const YAML::Node& n, const std::string& key,
               const std::function<void(const YAML::Node&, const std::string&)>& f) const {
    if (!n.IsSequence()) Fail(n, key, "expected a list, got " + DescribeYamlNode(n));
    for (size_t i = 0; i < n.size(); ++i) f(n[i], key + "[" + std::to_string(i) + "]");
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty())
      Fail(n, key, "expected a string, got " + DescribeYamlNode(n));
    return n.Scalar();
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      Fail(n, key, "expected a number, got " + DescribeYamlNode(n));
    }
    return v;
  }
  double Positive(const YAML::Node& n, const std::string& key) const {
    const double v = Number(n, key);
    if (!(v > 0.0)) Fail(n, key, "expected a positive number, got " + DescribeYamlNode(n));
    return v;
  }
  double NonNegative(const YAML::Node& n, const std::string& key) const {
    const double v = Number(n, key);
    if (v < 0.0) Fail(n, key, "expected a number >= 0, got " + DescribeYamlNode(n));
    return v;
  }
  long long Int(const YAML::Node& n, const std::string& key) const {
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
      Fail(n, key, "expected an integer, got " + DescribeYamlNode(n));
    }
    return v;
  }
  uint64_t Seed(const YAML::Node& n, const std::string& key) const {
    const long long v = Int(n, key);
    if (v < 0) Fail(n, key, "expected a seed >= 0, got " + DescribeYamlNode(n));
    return static_cast<uint64_t>(v);
  }

  SweepMap Map(const YAML::Node& n, const std::string& key) const {
    SweepMap m;
    if (n.IsMap()) {
      CheckKeys(n, key, {"path", "name"});
      m.path = String(Required(n, key, "path"), key + ".path");
      m.name = n["name"] ? String(n["name"], key + ".name") : Stem(m.path);
    } else {
      m.path = String(n, key);
      m.name = Stem(m.path);
    }
    const fs::path p(m.path);
    m.file = p.is_absolute() || dir_.empty() ? m.path : (fs::path(dir_) / p).string();
    std::ifstream in(m.file, std::ios::binary);
    std::ostringstream bytes;
    if (in && fs::is_regular_file(m.file)) {
      bytes << in.rdbuf();
      m.content_hash = HashHex(Fnv1a64(bytes.str()));
    } else {
      m.content_hash = "unreadable";
    }
    return m;
  }

  int K(const YAML::Node& n, const std::string& key) const {
    const long long k = Int(n, key);
    if (k < 1 || k > 1000) Fail(n, key, "expected a cylinder count k in 1..1000");
    return static_cast<int>(k);
  }

  // One entry of `strategies`: "none", {optimized: k | [k...]}, {random: k |
  // [k...]}, {manual: {name, cylinders: [[x, y, r], ...]}}.
  std::vector<PlacementStrategy> Strategies(const YAML::Node& n, const std::string& key) const {
    std::vector<PlacementStrategy> out;
    if (n.IsScalar()) {
      if (n.Scalar() != "none") {
        Fail(n, key, "expected 'none' or a mapping {optimized|random: k} or {manual: ...}");
      }
      out.push_back(PlacementStrategy{});
      return out;
    }
    CheckMap(n, key);
    if (n.size() != 1) Fail(n, key, "expected exactly one of optimized, random, manual");
    CheckKeys(n, key, {"optimized", "random", "manual"});
    for (const char* kind : {"optimized", "random"}) {
      const YAML::Node v = n[kind];
      if (!v) continue;
      const std::string k = key + "." + kind;
      std::vector<int> ks;
      if (v.IsSequence()) {
        for (size_t i = 0; i < v.size(); ++i)
          ks.push_back(K(v[i], k + "[" + std::to_string(i) + "]"));
        if (ks.empty()) Fail(v, k, "expected at least one k");
      } else {
        ks.push_back(K(v, k));
      }
      for (int kk : ks) {
        PlacementStrategy s;
        s.kind =
            std::string(kind) == "optimized" ? StrategyKind::kOptimized : StrategyKind::kRandom;
        s.k = kk;
        out.push_back(s);
      }
    }
    if (const YAML::Node m = n["manual"]) {
      const std::string k = key + ".manual";
      CheckMap(m, k);
      CheckKeys(m, k, {"name", "cylinders"});
      PlacementStrategy s;
      s.kind = StrategyKind::kManual;
      s.name = String(Required(m, k, "name"), k + ".name");
      const YAML::Node cyl = Required(m, k, "cylinders");
      ForEach(cyl, k + ".cylinders", [&](const YAML::Node& c, const std::string& ck) {
        if (!c.IsSequence() || c.size() != 3) Fail(c, ck, "expected [x, y, radius]");
        Circle circle;
        circle.center = Vec2(Number(c[0], ck), Number(c[1], ck));
        circle.radius_m = Positive(c[2], ck);
        s.cylinders.push_back(circle);
      });
      out.push_back(s);
    }
    return out;
  }

  std::vector<int> Sonars(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() == 0) Fail(n, key, "expected a list of sonar numbers");
    std::vector<int> ids;
    for (size_t i = 0; i < n.size(); ++i) {
      const long long id = Int(n[i], key);
      if (id < 0 || id > 63) Fail(n[i], key, "expected a sonar number in 0..63");
      ids.push_back(static_cast<int>(id));
    }
    return ids;
  }
  double Beam(const YAML::Node& n, const std::string& key) const {
    const double b = Positive(n, key);
    if (b >= 180.0) Fail(n, key, "expected a beam width below 180 degrees");
    return b;
  }

  // A value or a list of values of one sensor axis.
  template <typename T, typename F>
  std::vector<T> Axis(const YAML::Node& n, const std::string& key, F read,
                      bool list_is_value = false) const {
    std::vector<T> out;
    // active_sonars: a list of ints is one value, a list of lists (or
    // 'default') a list of values.
    const bool is_list =
        n.IsSequence() &&
        (!list_is_value ||
         (n.size() > 0 && (n[0].IsSequence() || (n[0].IsScalar() && n[0].Scalar() == "default"))));
    if (is_list) {
      for (size_t i = 0; i < n.size(); ++i)
        out.push_back(read(n[i], key + "[" + std::to_string(i) + "]"));
      if (out.empty()) Fail(n, key, "expected at least one value");
    } else {
      out.push_back(read(n, key));
    }
    return out;
  }

  std::vector<SensorSetting> SensorGrid(const YAML::Node& n, const std::string& key) const {
    CheckMap(n, key);
    CheckKeys(n, key, {"active_sonars", "beam_width_deg", "noise_scale", "odom_error_scale"});
    using OptSonars = std::optional<std::vector<int>>;
    using OptBeam = std::optional<double>;
    std::vector<OptSonars> sonars{std::nullopt};
    std::vector<OptBeam> beams{std::nullopt};
    std::vector<double> noise{1.0}, odom{1.0};
    auto is_default = [](const YAML::Node& v) { return v.IsScalar() && v.Scalar() == "default"; };
    if (n["active_sonars"]) {
      sonars = Axis<OptSonars>(
          n["active_sonars"], key + ".active_sonars",
          [&](const YAML::Node& v, const std::string& k) -> OptSonars {
            if (is_default(v)) return std::nullopt;
            return Sonars(v, k);
          },
          true);
    }
    if (n["beam_width_deg"]) {
      beams = Axis<OptBeam>(n["beam_width_deg"], key + ".beam_width_deg",
                            [&](const YAML::Node& v, const std::string& k) -> OptBeam {
                              if (is_default(v)) return std::nullopt;
                              return Beam(v, k);
                            });
    }
    auto non_negative = [&](const YAML::Node& v, const std::string& k) {
      return NonNegative(v, k);
    };
    if (n["noise_scale"])
      noise = Axis<double>(n["noise_scale"], key + ".noise_scale", non_negative);
    if (n["odom_error_scale"]) {
      odom = Axis<double>(n["odom_error_scale"], key + ".odom_error_scale", non_negative);
    }
    std::vector<SensorSetting> grid;
    for (const OptSonars& s : sonars)
      for (const OptBeam& b : beams)
        for (double ns : noise)
          for (double os : odom) grid.push_back(SensorSetting{s, b, ns, os});
    return grid;
  }

  std::vector<uint64_t> Seeds(const YAML::Node& n, const std::string& key) const {
    std::vector<uint64_t> seeds;
    if (n.IsMap()) {
      CheckKeys(n, key, {"first", "count"});
      const uint64_t first = n["first"] ? Seed(n["first"], key + ".first") : 1;
      const long long count = Int(Required(n, key, "count"), key + ".count");
      if (count < 1 || count > 1000000) Fail(n["count"], key + ".count", "expected 1..1000000");
      for (long long i = 0; i < count; ++i) seeds.push_back(first + static_cast<uint64_t>(i));
    } else if (n.IsSequence()) {
      std::set<uint64_t> seen;
      for (size_t i = 0; i < n.size(); ++i) {
        const std::string k = key + "[" + std::to_string(i) + "]";
        const uint64_t s = Seed(n[i], k);
        if (!seen.insert(s).second) Fail(n[i], k, "duplicate seed");
        seeds.push_back(s);
      }
      if (seeds.empty()) Fail(n, key, "expected at least one seed");
    } else {
      seeds.push_back(Seed(n, key));
    }
    return seeds;
  }

  std::string file_;
  std::string dir_;
};

}  // namespace

uint64_t Fnv1a64(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string HashHex(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string SensorSetting::Label() const {
  std::string sonars = "default";
  if (active_sonars) {
    sonars.clear();
    for (int id : *active_sonars) sonars += (sonars.empty() ? "" : ",") + std::to_string(id);
  }
  return "sonars=" + sonars + " beam=" + (beam_width_deg ? Num(*beam_width_deg) : "default") +
         " noise=" + Num(noise_scale) + " odom=" + Num(odom_error_scale);
}

nlohmann::json SensorSetting::ToJson() const {
  nlohmann::json j;
  j["active_sonars"] = active_sonars ? nlohmann::json(*active_sonars) : nlohmann::json(nullptr);
  j["beam_width_deg"] = beam_width_deg ? nlohmann::json(*beam_width_deg) : nlohmann::json(nullptr);
  j["noise_scale"] = noise_scale;
  j["odom_error_scale"] = odom_error_scale;
  return j;
}

const char* ToString(StrategyKind kind) {
  switch (kind) {
    case StrategyKind::kNone:
      return "none";
    case StrategyKind::kOptimized:
      return "optimized";
    case StrategyKind::kRandom:
      return "random";
    case StrategyKind::kManual:
      return "manual";
  }
  return "none";
}

std::string PlacementStrategy::Label() const {
  switch (kind) {
    case StrategyKind::kNone:
      return "none";
    case StrategyKind::kOptimized:
    case StrategyKind::kRandom:
      return std::string(ToString(kind)) + "-k" + std::to_string(k);
    case StrategyKind::kManual:
      return "manual-" + name;
  }
  return "none";
}

nlohmann::json PlacementStrategy::ToJson() const {
  nlohmann::json j;
  j["kind"] = ToString(kind);
  if (kind == StrategyKind::kOptimized || kind == StrategyKind::kRandom) j["k"] = k;
  if (kind == StrategyKind::kManual) {
    j["name"] = name;
    nlohmann::json c = nlohmann::json::array();
    for (const Circle& circle : cylinders) {
      c.push_back({circle.center.x(), circle.center.y(), circle.radius_m});
    }
    j["cylinders"] = c;
  }
  return j;
}

nlohmann::json RunSettings::ToJson() const {
  nlohmann::json j;
  j["duration_s"] = duration_s;
  j["cylinder_radius_m"] = cylinder_radius_m;
  j["min_spacing_m"] = min_spacing_m;
  j["candidate_stride_m"] = candidate_stride_m;
  j["field_resolution_m"] = field_resolution_m;
  j["surveyed_sigma_m"] = surveyed_sigma_m;
  j["divergence_ate_m"] = divergence_ate_m;
  j["curve_step_s"] = curve_step_s;
  return j;
}

RunSpec MakeRunSpec(const SweepMap& map, const PlacementStrategy& strategy,
                    const SensorSetting& sensor, uint64_t seed, const RunSettings& settings) {
  RunSpec r;
  r.map = map;
  r.strategy = strategy;
  r.sensor = sensor;
  r.seed = seed;
  r.settings = settings;
  nlohmann::json c;
  c["map"] = {{"name", map.name}, {"path", map.path}, {"content_fnv1a64", map.content_hash}};
  c["strategy"] = strategy.ToJson();
  c["sensor"] = sensor.ToJson();
  c["seed"] = seed;
  c["settings"] = settings.ToJson();
  r.config = c;
  // nlohmann::json objects are std::maps: dump() is canonical (sorted keys,
  // shortest round-trip numbers).
  r.config_hash =
      HashHex(Fnv1a64(c.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  r.id = Sanitize(map.name) + "-" + Sanitize(strategy.Label()) + "-s" + std::to_string(seed) + "-" +
         r.config_hash.substr(0, 8);
  return r;
}

Sweep ParseSweep(const std::string& yaml_text, const std::string& file) {
  return Parser(file).Parse(yaml_text);
}

Sweep LoadSweep(const std::string& path) { return ParseSweep(ReadFile(path), path); }

nlohmann::json ManifestJson(const Sweep& sweep) {
  nlohmann::json j;
  j["schema"] = "salient_batch_manifest/1";
  j["sweep"] = {{"name", sweep.name}, {"file", sweep.file}};
  nlohmann::json runs = nlohmann::json::array();
  for (const RunSpec& r : sweep.runs) {
    runs.push_back({{"index", r.index},
                    {"id", r.id},
                    {"config_hash", r.config_hash},
                    {"map", r.map.name},
                    {"strategy", r.strategy.Label()},
                    {"sensor", r.sensor.Label()},
                    {"seed", r.seed}});
  }
  j["runs"] = runs;
  return j;
}

void ParseShard(const std::string& text, int* shard_index, int* shard_count) {
  const size_t slash = text.find('/');
  int i = 0, n = 0;
  char tail = 0;
  if (slash == std::string::npos || std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 ||
      n < 1 || i < 1 || i > n) {
    throw InputError("", 0, "--shard", "expected I/N with 1 <= I <= N, got '" + text + "'");
  }
  *shard_index = i;
  *shard_count = n;
}

std::vector<int> SelectRuns(int total, int shard_index, int shard_count,
                            std::optional<int> run_index) {
  std::vector<int> out;
  if (run_index) {
    if (*run_index < 0 || *run_index >= total) {
      throw InputError(
          "", 0, "--index",
          "run index " + std::to_string(*run_index) + " outside 0.." + std::to_string(total - 1));
    }
    out.push_back(*run_index);
    return out;
  }
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count) {
    throw InputError("", 0, "--shard", "expected 1 <= I <= N");
  }
  for (int i = shard_index - 1; i < total; i += shard_count) out.push_back(i);
  return out;
}

}  // namespace salient
