// Batch what-if sweeps (DESIGN §1, last stage): a YAML sweep file spans
// maps × placement strategies × sensor settings × seeds as a cartesian grid
// (plus optional explicit runs) and expands into a manifest of runs. Each run
// has a canonical resolved config (JSON, keys sorted), a config hash (FNV-1a
// 64 of that JSON's compact dump) and a stable id built from its map,
// strategy, seed and hash, so ids do not depend on the run's position in the
// manifest and survive edits that add or remove other runs.
//
// Sweep file (`salient_sweep: 1`; paths relative to the sweep file):
//   salient_sweep: 1
//   name: demo                       # default: the file's stem
//   maps: [../maps/home.yaml, {path: plans/x.yaml, name: x}]
//   strategies:
//     - none
//     - optimized: [2, 4]            # one strategy per k
//     - random: 3
//     - manual: {name: pillars, cylinders: [[1.0, 2.0, 0.1], [4, 1, 0.08]]}
//   sensors:                         # each axis a value or a list (grid)
//     active_sonars: [default, [0, 1, 2, 3, 4, 5, 6, 7]]
//     beam_width_deg: [30, 20]       # default = the plan's / the ring's
//     noise_scale: [1, 2]
//     odom_error_scale: 1
//   seeds: {first: 1, count: 10}     # or an explicit list [1, 2, 7]
//   simulation: {duration_s: 120}    # 0 = the whole route
//   placement: {cylinder_radius_m: 0.1, min_spacing_m: 1.0, candidate_stride_m: 0.2,
//               field_resolution_m: 0.1, surveyed_sigma_m: 0.02}
//   metrics: {divergence_ate_m: 1.0, curve_step_s: 5}
//   runs:                            # optional explicit runs after the grid
//     - {map: 0, strategy: {optimized: 3}, seed: 11, beam_width_deg: 25}
// Expansion order: maps, then strategies, then sensor settings (active
// sonars, beam, noise, odometry, outermost first), then seeds; explicit runs
// follow (a run equal to an earlier one, same hash, is dropped).
#ifndef SALIENT_BATCH_SWEEP_H_
#define SALIENT_BATCH_SWEEP_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "salient/geometry/shapes.h"

namespace salient {

// Returns the FNV-1a 64-bit hash of `bytes`.
uint64_t Fnv1a64(std::string_view bytes);
// Returns `h` as 16 lower-case hex digits.
std::string HashHex(uint64_t h);

struct SensorSetting {
  std::optional<std::vector<int>> active_sonars;  // nullopt: the plan's set
  std::optional<double> beam_width_deg;           // nullopt: the plan's / ring's β
  double noise_scale = 1.0;                       // multiplies the sonar range σ
  double odom_error_scale = 1.0;                  // multiplies every odometry error

  // Returns e.g. "sonars=default beam=30 noise=1 odom=1".
  std::string Label() const;
  nlohmann::json ToJson() const;
};

enum class StrategyKind { kNone, kOptimized, kRandom, kManual };
const char* ToString(StrategyKind kind);

struct PlacementStrategy {
  StrategyKind kind = StrategyKind::kNone;
  int k = 0;                      // optimized / random
  std::string name;               // manual: the user's label
  std::vector<Circle> cylinders;  // manual

  // Returns "none", "optimized-k3", "random-k3" or "manual-<name>".
  std::string Label() const;
  nlohmann::json ToJson() const;
};

struct SweepMap {
  std::string name;          // label (default: the file's stem)
  std::string path;          // as written in the sweep file
  std::string file;          // resolved against the sweep file's folder
  std::string content_hash;  // FNV-1a 64 hex of the file, "unreadable" when it cannot be read
};

// Settings shared by every run of a sweep.
struct RunSettings {
  double duration_s = 0.0;  // simulated time per run; 0 = the whole route
  double cylinder_radius_m = 0.1;
  double min_spacing_m = 1.0;
  double candidate_stride_m = 0.2;
  double field_resolution_m = 0.1;
  // Placement σ of the cylinders, given to the SLAM as surveyed landmarks
  // (as `salient survey` verifies; VerificationOptions::
  // surveyed_cylinder_sigma_m); 0 = unknown landmarks (the paper's setting).
  double surveyed_sigma_m = 0.02;
  double divergence_ate_m = 1.0;
  double curve_step_s = 5.0;

  nlohmann::json ToJson() const;
};

struct RunSpec {
  int index = 0;            // position in the manifest (0-based)
  std::string id;           // "<map>-<strategy>-s<seed>-<hash[0..8)>", folder name
  std::string config_hash;  // 16 hex digits
  SweepMap map;
  PlacementStrategy strategy;
  SensorSetting sensor;
  uint64_t seed = 1;
  RunSettings settings;
  // The canonical resolved config: {map: {name, path, content_fnv1a64},
  // strategy, sensor, seed, settings}. The resolved file name is not part of
  // it (moving the checkout keeps hashes); the map's content hash is.
  nlohmann::json config;
};

struct Sweep {
  std::string name;
  std::string file;  // the sweep file
  std::vector<SweepMap> maps;
  std::vector<PlacementStrategy> strategies;
  std::vector<SensorSetting> sensors;  // the expanded sensor grid
  std::vector<uint64_t> seeds;
  RunSettings settings;
  std::vector<RunSpec> runs;  // the manifest
};

// A sweep expands to at most this many runs (grid plus listed runs); more is
// an input error, reported before anything is expanded.
constexpr int kMaxRuns = 100000;

// Parses a sweep document (`file` names it in errors and anchors relative
// paths) and expands it. Throws InputError with file:line: key on bad input;
// unreadable maps are not an error here (their runs fail when executed).
Sweep ParseSweep(const std::string& yaml_text, const std::string& file);
// Reads and parses the sweep file at `path`.
Sweep LoadSweep(const std::string& path);

// Returns the run spec for the given parts (config, hash and id filled in).
RunSpec MakeRunSpec(const SweepMap& map, const PlacementStrategy& strategy,
                    const SensorSetting& sensor, uint64_t seed, const RunSettings& settings);

// Returns the manifest: {schema, sweep: {name, file}, runs: [{index, id,
// config_hash, map, strategy, sensor, seed}]} (no timestamps: identical for
// every invocation on the same sweep).
nlohmann::json ManifestJson(const Sweep& sweep);

// Parses "I/N" (1 ≤ I ≤ N). Throws InputError otherwise.
void ParseShard(const std::string& text, int* shard_index, int* shard_count);

// Returns the manifest indices a process runs: {index} when `run_index` is
// set (checked against `total`), else every index i with
// i mod shard_count == shard_index − 1 (round-robin, so every shard gets a
// mix of maps and strategies). Throws InputError for an out-of-range index
// or shard.
std::vector<int> SelectRuns(int total, int shard_index, int shard_count,
                            std::optional<int> run_index);

}  // namespace salient

#endif  // SALIENT_BATCH_SWEEP_H_
