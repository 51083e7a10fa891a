// Verification of a placement (DESIGN §5): the chosen cylinders are put into
// the world and the same route is rerun with M paired seeds — seed s drives
// the same odometry noise and the same true path in every arm (the simulator
// keeps odometry and sonar on separate random streams), so arms differ only
// by what the sonar sees. Per run: time-averaged det P_vv (whole run and
// second half, as the first paper's Fig. 11c), ATE RMSE, max error, mean
// NEES. Per arm versus the first arm (the baseline, normally "none"): paired
// differences with 95 % t-intervals and a verdict.
#ifndef SALIENT_PLANNING_VERIFICATION_H_
#define SALIENT_PLANNING_VERIFICATION_H_

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "salient/geometry/shapes.h"
#include "salient/planning/pipeline.h"
#include "salient/planning/statistics.h"
#include "salient/sim/simulator.h"
#include "salient/world/floor_plan.h"

namespace salient {

// One configuration of the world: the plan plus these cylinders.
struct VerificationArm {
  VerificationArm() = default;
  VerificationArm(std::string arm_name, std::vector<Circle> arm_cylinders)
      : name(std::move(arm_name)), cylinders(std::move(arm_cylinders)) {}

  std::string name;  // "none", "optimized", "random", "weak-area centroids", ...
  std::vector<Circle> cylinders;
  // When non-empty, run s (0-based seed index) uses cylinders_per_seed[s]
  // instead of `cylinders`: a baseline redrawn per seed (random placement),
  // so that the arm measures the placement method, not one lucky or unlucky
  // draw. Must then hold at least num_seeds entries.
  std::vector<std::vector<Circle>> cylinders_per_seed;
};

struct VerificationOptions {
  int num_seeds = 10;
  uint64_t first_seed = 1;       // seeds first_seed .. first_seed + num_seeds − 1
  Simulator::Options simulator;  // its seed is overwritten per run
  PipelineOptions pipeline;
  int threads = 0;  // 0 = all cores
  // Cylinders as surveyed landmarks. When > 0, every arm's SLAM starts with
  // its cylinders' planned centres in the map (SlamRunnerOptions::
  // surveyed_points: σ = this per axis, radius = the cylinder's) and each
  // world cylinder stands off its planned centre by a placement error drawn
  // with this σ (PlaceCylinders; seeded by the run's seed and the cylinder's
  // index, so arms stay paired). 0: the cylinders are unknown landmarks,
  // found by the front end like any feature (the paper's setting).
  double surveyed_cylinder_sigma_m = 0.0;
  // A run whose ATE RMSE exceeds this (or is not finite) counts as diverged.
  double divergence_ate_m = 1.0;
  // Time step of the det P_vv(t) curves kept for plots (s).
  double curve_step_s = 5.0;
  // Called after every finished run with (done, total); from worker threads.
  std::function<void(int, int)> progress;
};

struct RunMetrics {
  uint64_t seed = 0;
  double mean_det = 0.0;              // time average of det P_vv over the run
  double mean_det_second_half = 0.0;  // ... over the second half
  double ate_rmse_m = 0.0;
  double max_error_m = 0.0;
  double mean_nees = 0.0;
  int num_landmarks = 0;
  bool diverged = false;
  std::vector<double> det_curve;  // det P_vv at curve_step_s intervals from t = 0
};

struct ArmResult {
  VerificationArm arm;
  std::vector<RunMetrics> runs;  // by seed
  MeanCi mean_det, mean_det_second_half, ate_rmse_m, max_error_m, mean_nees;
  int num_diverged = 0;
  // Over seeds, per curve sample: mean, 10th and 90th percentile of det P_vv.
  std::vector<double> det_curve_mean, det_curve_p10, det_curve_p90;
};

// Arm versus the baseline arm, paired by seed.
struct PairedComparison {
  std::string arm;
  std::string baseline;
  // Relative change of the time-averaged det (whole run and second half):
  // exp(mean log ratio) − 1, with its 95 % CI; negative = better.
  double det_change = 0.0, det_change_ci_low = 0.0, det_change_ci_high = 0.0;
  double det2_change = 0.0, det2_change_ci_low = 0.0, det2_change_ci_high = 0.0;
  // ATE RMSE: paired difference (m) with CI, and relative change of the means.
  MeanCi ate_diff_m;
  double ate_change = 0.0;
  MeanCi max_error_diff_m;
  bool det_better = false;  // CI of the det change entirely below zero
  bool ate_better = false;  // CI of the ATE difference entirely below zero
};

struct VerificationResult {
  std::vector<ArmResult> arms;                // arms[0] is the baseline
  std::vector<PairedComparison> comparisons;  // arms[1..] vs arms[0]
  double curve_step_s = 5.0;
  std::string verdict;  // one sentence about arms[1] vs arms[0]
};

// Returns `plan` with `cylinders` added (named "cyl-1", ...).
FloorPlan WithCylinders(const FloorPlan& plan, const std::vector<Circle>& cylinders,
                        const std::string& prefix = "cyl");

// One rerun's world and SLAM configuration with `planned` cylinders. When
// surveyed_sigma_m > 0 the SLAM gets the planned centres as surveyed round
// landmarks (σ per axis, the cylinder's radius) and the world has each
// cylinder off its planned centre by a placement error N(0, σ² I) drawn from
// Rng::Stream(seed, 1000 + i); otherwise the world has them as planned and
// the SLAM knows nothing of them.
struct CylinderRun {
  FloorPlan world;
  PipelineOptions pipeline;
};
CylinderRun PlaceCylinders(const FloorPlan& plan, const std::vector<Circle>& planned,
                           double surveyed_sigma_m, uint64_t seed, const PipelineOptions& pipeline);

// Throws InputError(source, 0, "cylinders[i]", ...) when cylinder i cannot
// stand where it is (it overlaps a wall, obstacle or another cylinder) and
// InputError(source, 0, "cylinders", ...) when the cylinders together make
// the plan's route undrivable for the robot (world/plan_validation.h; the
// message names the blocking cylinder and the waypoint or leg). Placements
// that `salient plan` writes pass by construction; hand-edited ones may not,
// and a simulated robot driving through a cylinder proves nothing.
void ValidateCylinders(const FloorPlan& plan, const std::vector<Circle>& cylinders,
                       const std::string& source);

// Runs every arm × seed (in parallel, results independent of the thread
// count) and compares arms[1..] with arms[0]. Precondition: !arms.empty().
VerificationResult Verify(const FloorPlan& plan, const std::vector<VerificationArm>& arms,
                          const VerificationOptions& options);

// Metrics of one finished SLAM run.
RunMetrics MetricsOf(const SlamResult& result, double curve_step_s, double divergence_ate_m);

}  // namespace salient

#endif  // SALIENT_PLANNING_VERIFICATION_H_
