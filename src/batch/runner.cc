#include "salient/batch/runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "salient/geometry/angles.h"
#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/planning/observability_field.h"
#include "salient/planning/pipeline.h"
#include "salient/planning/placement.h"
#include "salient/planning/verification.h"
#include "salient/sim/simulator.h"
#include "salient/world/plan_loader.h"
#include "salient/world/scene.h"

namespace salient {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void SetStage(std::string* stage, const char* s) {
  if (stage) *stage = s;
}

// A number, or null when not finite (JSON has no NaN).
json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

Simulator::Options SimOptions(const RunSpec& run) {
  Simulator::Options o;
  o.seed = run.seed;
  o.duration_s = run.settings.duration_s;
  if (run.sensor.active_sonars) o.active_sonars = *run.sensor.active_sonars;
  if (run.sensor.beam_width_deg) o.beam_width_rad = DegToRad(*run.sensor.beam_width_deg);
  o.sonar_noise_scale = run.sensor.noise_scale;
  o.odom_error_scale = run.sensor.odom_error_scale;
  return o;
}

struct Evaluated {
  SimulationStats stats;
  SlamResult slam;
  RunMetrics metrics;
  ErrorStats ate;
};

Evaluated SimulateAndSlam(const FloorPlan& plan, const RunSpec& run, std::string* stage,
                          const char* sim_stage, const char* slam_stage,
                          const PipelineOptions& pipeline = {}) {
  Evaluated e;
  SetStage(stage, sim_stage);
  const ExplorationLog log = Simulator(SimOptions(run)).Run(plan, &e.stats);
  SetStage(stage, slam_stage);
  e.slam = RunSonarSlam(log, pipeline);
  e.metrics = MetricsOf(e.slam, run.settings.curve_step_s, run.settings.divergence_ate_m);
  e.ate = ComputeAte(e.slam.truth, e.slam.slam);
  return e;
}

json MetricsJson(const Evaluated& e, double curve_step_s) {
  json j;
  j["ate"] = {
      {"rmse", Finite(e.ate.rmse)}, {"mean", Finite(e.ate.mean)}, {"median", Finite(e.ate.median)},
      {"std", Finite(e.ate.std)},   {"min", Finite(e.ate.min)},   {"max", Finite(e.ate.max)},
      {"count", e.ate.count}};
  json curve = json::array();
  for (double d : e.metrics.det_curve) curve.push_back(Finite(d));
  j["det_pvv"] = {
      {"time_average", Finite(e.metrics.mean_det)},
      {"time_average_second_half", Finite(e.metrics.mean_det_second_half)},
      {"final", e.slam.steps.empty() ? json(nullptr) : Finite(e.slam.steps.back().det_Pvv)},
      {"curve_step_s", curve_step_s},
      {"curve", curve}};
  j["max_error_m"] = Finite(e.metrics.max_error_m);
  j["mean_nees"] = Finite(e.metrics.mean_nees);
  j["num_landmarks"] = e.metrics.num_landmarks;
  j["num_point_landmarks"] = static_cast<int>(e.slam.map.points.size());
  j["num_line_landmarks"] = static_cast<int>(e.slam.map.lines.size());
  j["diverged"] = e.metrics.diverged;
  j["simulation"] = {{"duration_s", e.stats.duration_s},
                     {"path_length_m", e.stats.path_length_m},
                     {"route_completed", e.stats.route_completed},
                     {"num_scans", e.stats.num_scans},
                     {"num_echoes", e.stats.num_echoes},
                     {"min_clearance_m", Finite(e.stats.min_clearance_m)},
                     {"odom_endpoint_error_m", Finite(e.stats.odom_endpoint_error_m)}};
  return j;
}

json ObjectiveJson(const PlacementObjective& o) {
  return {{"slam_able_cells", o.slam_able_cells},
          {"slam_able_fraction", Finite(o.slam_able_fraction)},
          {"total_information", Finite(o.total_information)}};
}

std::string Hostname() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

void WriteJson(const std::string& path, const json& j) {
  WriteFileAtomic(path, j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

// Returns true when <dir>/error.json carries the run's config hash.
bool ErrorRecorded(const std::string& dir, const RunSpec& run) {
  const std::string path = dir + "/error.json";
  if (!fs::exists(path)) return false;
  try {
    const json j = json::parse(ReadFile(path));
    return j.value("config_hash", std::string()) == run.config_hash;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kSkippedComplete:
      return "complete";
    case RunStatus::kSkippedFailed:
      return "failed-before";
  }
  return "ok";
}

std::string RunDir(const std::string& out_dir, const RunSpec& run) {
  return (fs::path(out_dir) / "runs" / run.id).string();
}

bool SummaryComplete(const std::string& dir, const RunSpec& run) {
  const std::string path = dir + "/summary.json";
  if (!fs::exists(path)) return false;
  try {
    const json j = json::parse(ReadFile(path));
    return j.value("config_hash", std::string()) == run.config_hash && j.contains("status");
  } catch (const std::exception&) {
    return false;
  }
}

json ExecuteRun(const RunSpec& run, std::string* stage) {
  SetStage(stage, "load map");
  if (run.map.content_hash == "unreadable") {
    throw InputError(run.map.file, 0, "", "map file not readable");
  }
  const FloorPlan plan = LoadPlanAnyFormat(run.map.file);

  json summary;
  summary["schema"] = "salient_batch_summary/1";
  summary["id"] = run.id;
  summary["config_hash"] = run.config_hash;
  summary["config"] = run.config;
  summary["plan_name"] = plan.name;

  std::vector<Circle> cylinders;
  json placement;
  placement["strategy"] = run.strategy.Label();
  switch (run.strategy.kind) {
    case StrategyKind::kNone:
      break;
    case StrategyKind::kManual:
      cylinders = run.strategy.cylinders;
      ValidateCylinders(plan, cylinders, "strategy " + run.strategy.Label());
      break;
    case StrategyKind::kOptimized:
    case StrategyKind::kRandom: {
      const Evaluated pre = SimulateAndSlam(plan, run, stage, "pre-run simulate", "pre-run slam");
      summary["pre_run"] = MetricsJson(pre, run.settings.curve_step_s);
      SetStage(stage, "observability field");
      const Scene scene(plan);
      ObservabilityOptions field_options;
      field_options.resolution_m = run.settings.field_resolution_m;
      std::vector<RunPoseSample> pre_run;
      for (const SlamStep& s : pre.slam.steps) pre_run.push_back({s.pose, s.Pvv});
      const ObservabilityField field(scene, pre.slam.map, field_options, pre_run);
      SetStage(stage, "placement");
      PlacementOptions popt;
      popt.cylinder_radius_m = run.settings.cylinder_radius_m;
      popt.min_spacing_m = run.settings.min_spacing_m;
      popt.candidate_stride_m = run.settings.candidate_stride_m;
      popt.surveyed_cylinders = run.settings.surveyed_sigma_m > 0.0;
      const PlacementOptimizer optimizer(scene, field, popt);
      const PlacementResult result = run.strategy.kind == StrategyKind::kOptimized
                                         ? optimizer.Optimize(run.strategy.k)
                                         : optimizer.RandomPlacement(run.strategy.k, run.seed);
      for (const Vec2& p : result.positions) cylinders.push_back({p, popt.cylinder_radius_m});
      placement["method"] = result.method;
      placement["requested_k"] = result.requested_k;
      placement["candidates"] = static_cast<int>(optimizer.candidates().size());
      placement["objective_before"] = ObjectiveJson(result.before);
      placement["objective_after"] = ObjectiveJson(result.after);
      break;
    }
  }
  json cyl = json::array();
  for (const Circle& c : cylinders) cyl.push_back({c.center.x(), c.center.y(), c.radius_m});
  placement["cylinders"] = cyl;
  placement["num_cylinders"] = static_cast<int>(cylinders.size());
  placement["surveyed_sigma_m"] = run.settings.surveyed_sigma_m;
  summary["placement"] = placement;

  const CylinderRun placed =
      PlaceCylinders(plan, cylinders, run.settings.surveyed_sigma_m, run.seed, PipelineOptions{});
  const Evaluated e =
      SimulateAndSlam(placed.world, run, stage, "simulate", "slam", placed.pipeline);
  const json m = MetricsJson(e, run.settings.curve_step_s);
  for (auto it = m.begin(); it != m.end(); ++it) summary[it.key()] = it.value();
  summary["status"] = e.metrics.diverged ? "diverged" : "ok";
  SetStage(stage, "write");
  return summary;
}

BatchReport RunBatch(const Sweep& sweep, const BatchOptions& options) {
  if (options.out_dir.empty()) throw InputError("", 0, "--out", "expected an output folder");
  const std::vector<int> selected =
      SelectRuns(static_cast<int>(sweep.runs.size()), options.shard_index, options.shard_count,
                 options.run_index);
  MakeDirs(options.out_dir);
  WriteJson((fs::path(options.out_dir) / "manifest.json").string(), ManifestJson(sweep));

  BatchReport report;
  report.total_runs = static_cast<int>(sweep.runs.size());
  report.selected = static_cast<int>(selected.size());
  report.outcomes.resize(selected.size());

  std::atomic<size_t> next{0};
  std::mutex mutex;  // guards the progress callback and `done`
  int done = 0;
  auto worker = [&]() {
    for (size_t slot = next++; slot < selected.size(); slot = next++) {
      const RunSpec& run = sweep.runs[selected[slot]];
      const std::string dir = RunDir(options.out_dir, run);
      RunOutcome outcome;
      outcome.index = run.index;
      outcome.id = run.id;
      if (SummaryComplete(dir, run)) {
        outcome.status = RunStatus::kSkippedComplete;
      } else if (!options.retry_failed && ErrorRecorded(dir, run)) {
        outcome.status = RunStatus::kSkippedFailed;
      } else {
        const auto t0 = std::chrono::steady_clock::now();
        std::string stage = "start";
        json summary, error;
        try {
          MakeDirs(dir);
          WriteJson(dir + "/config.json", run.config);
          summary = ExecuteRun(run, &stage);
        } catch (const std::exception& ex) {
          outcome.error = stage + ": " + ex.what();
          error = {{"schema", "salient_batch_error/1"},
                   {"id", run.id},
                   {"config_hash", run.config_hash},
                   {"stage", stage},
                   {"error", ex.what()}};
        }
        outcome.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // Timing is kept out of summary.json (which must be byte-deterministic).
        std::ostringstream thread_id;
        thread_id << std::this_thread::get_id();
        const json info = {{"id", run.id},
                           {"index", run.index},
                           {"wall_seconds", outcome.seconds},
                           {"host", Hostname()},
                           {"pid", static_cast<long long>(getpid())},
                           {"thread", thread_id.str()}};
        try {
          WriteJson(dir + "/run.json", info);
          if (error.is_null()) {
            if (fs::exists(dir + "/error.json")) fs::remove(dir + "/error.json");
            WriteJson(dir + "/summary.json", summary);  // last: marks completion
            outcome.status =
                summary["status"] == "diverged" ? RunStatus::kDiverged : RunStatus::kOk;
          } else {
            WriteJson(dir + "/error.json", error);
            outcome.status = RunStatus::kFailed;
          }
        } catch (const std::exception& ex) {
          outcome.status = RunStatus::kFailed;
          outcome.error = std::string("write: ") + ex.what();
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      report.outcomes[slot] = outcome;
      ++done;
      if (options.progress) options.progress(outcome, done, static_cast<int>(selected.size()));
    }
  };
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(selected.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  for (const RunOutcome& o : report.outcomes) {
    switch (o.status) {
      case RunStatus::kOk:
        ++report.ok;
        break;
      case RunStatus::kDiverged:
        ++report.diverged;
        break;
      case RunStatus::kFailed:
        ++report.failed;
        break;
      case RunStatus::kSkippedComplete:
        ++report.skipped_complete;
        break;
      case RunStatus::kSkippedFailed:
        ++report.skipped_failed;
        break;
    }
  }
  return report;
}

}  // namespace salient
