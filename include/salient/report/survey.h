// `salient survey`: the whole pipeline a site surveyor runs (DESIGN §1).
//   plan (+ recorded log, or a simulated exploration along the plan's route)
//   -> features -> EKF-SLAM -> occupancy (OctoMap) -> observability field and
//   weak areas -> cylinder placement (optimized + baselines) -> verification
//   by paired reruns -> report.
// RunSurvey computes; WriteSurveyOutputs (report.h) writes.
#ifndef SALIENT_REPORT_SURVEY_H_
#define SALIENT_REPORT_SURVEY_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "salient/features/scoring.h"
#include "salient/io/exploration_log.h"
#include "salient/mapping/grid_frame.h"
#include "salient/mapping/map_run.h"
#include "salient/mapping/scores.h"
#include "salient/planning/observability_field.h"
#include "salient/planning/pipeline.h"
#include "salient/planning/placement.h"
#include "salient/planning/verification.h"
#include "salient/planning/weak_areas.h"
#include "salient/sim/simulator.h"
#include "salient/slam/slam_runner.h"
#include "salient/world/floor_plan.h"

namespace salient {

struct SurveyOptions {
  std::string plan_path;                  // any format LoadPlanAnyFormat reads
  std::optional<std::string> log_path;    // a recorded run; empty = simulate
  std::optional<Pose2> start_in_plan;     // recorded run: --start (else registration)
  uint64_t seed = 1;                      // exploration run (simulated)
  int k = 5;                              // cylinders (ignored with target_fraction)
  std::optional<double> target_fraction;  // smallest k reaching this SLAM-able fraction
  int verification_seeds = 10;
  int threads = 0;  // 0 = all cores
  Simulator::Options simulator;
  PipelineOptions pipeline;
  ObservabilityOptions field;
  PlacementOptions placement;
  // The field's run test (ObservabilityField::RunWeak) from the exploration
  // run's P_vv.
  bool use_run_uncertainty = true;
  // The integrator places the cylinders at the planned positions, measured
  // from the reference corners, and the robot's SLAM gets them as surveyed
  // landmarks with σ = placement.prior_sigma_m (the σ the optimizer models);
  // verification draws the placement error with the same σ. False: the
  // cylinders are unknown landmarks the front end must find (the paper's
  // setting; VerificationOptions::surveyed_cylinder_sigma_m = 0).
  bool surveyed_cylinders = true;
  double occupancy_resolution_m = 0.05;
  double feature_match_radius_m = 0.3;
  // Stage progress: (stage name, fraction done in [0, 1]).
  std::function<void(const std::string&, double)> progress;
};

// Everything one survey found; the report draws and writes this.
struct SurveyResult {
  SurveyOptions options;
  FloorPlan plan;
  std::string run_source;  // "simulated (seed 1)" or the recorded log path
  ExplorationLog log;      // the exploration run
  SlamResult slam;         // the exploration's SLAM (without cylinders)
  // Registration of a recorded run to the plan (absent for simulated runs).
  std::optional<Pose2> registered_start;
  double registration_residual_m = 0.0;
  SimulationStats simulation;  // simulated runs

  // The mapping stage (OctoMap trees, CAD layers, registration, scores);
  // shared so that SurveyResult stays copyable.
  std::shared_ptr<MapRunResult> mapping;
  // Occupancy slice (map_server trinary: 0 occupied, 254 free, 205 unknown)
  // built from sonar on the SLAM trajectory, in `occupancy_frame`.
  GridFrame occupancy_frame;
  cv::Mat1b occupancy;
  OccupancyScore occupancy_score_slam, occupancy_score_odom, occupancy_score_truth;
  FeatureScore feature_score;  // SLAM point landmarks vs CAD saliencies

  // Observability before and (predicted) after the optimized placement.
  FieldGrid field_grid;
  cv::Mat operating_area;    // CV_8U 255 inside
  cv::Mat min_eigen_before;  // CV_32F λ_min(D J D), NaN outside
  cv::Mat min_eigen_after;
  cv::Mat log_det_before;      // CV_32F
  cv::Mat det_pvv_along_path;  // CV_32F, the run's own det P_vv rasterized
  WeakAreaMap weak;
  double slam_able_before = 0.0;
  double slam_able_after_predicted = 0.0;
  double operating_area_m2 = 0.0;

  PlacementResult optimized, random_baseline, centroid_baseline;
  // Random placements redrawn per verification seed (seed + i);
  // random_draws[0] is random_baseline.
  std::vector<PlacementResult> random_draws;
  double cylinder_radius_m = 0.1;
  // Per optimized cylinder: predicted SLAM-able fraction gained when it is
  // added in choice order, and the nearest CAD corner for a technician.
  std::vector<double> cylinder_gain;
  std::vector<Vec2> cylinder_reference_corner;

  VerificationResult verification;  // arms: none, optimized, random, centroids
  std::vector<std::pair<std::string, double>> stage_seconds;
};

// The field, weak-area and placement stages on r->plan and r->slam.map
// (plan frame): fills field_grid .. cylinder_reference_corner of *r.
// `on_placement` (may be empty) is called between field and placement.
void ComputeFieldAndPlacement(const SurveyOptions& options, SurveyResult* r,
                              const std::function<void()>& on_placement = {});

// Runs every stage. Throws InputError on bad input (plan, log, options).
SurveyResult RunSurvey(const SurveyOptions& options);

}  // namespace salient

#endif  // SALIENT_REPORT_SURVEY_H_
