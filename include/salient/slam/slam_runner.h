// Drives the EKF-SLAM (ekf_slam.h) from a log and collects everything the
// `salient slam` outputs need.
//
// Inputs:
//  * ExplorationLog (io/exploration_log.h): odometry from any of `odom`
//    (pose differences Between(prev, cur)), `dodom`, `wheels` or `vw`
//    (speeds held until the next record, integrated with eq. 7 in the
//    chord form), observations from `lm` records (grouped by timestamp; ids
//    used when known and allowed) and/or `sonar` scans through a feature
//    front end (a callback, normally features::FeatureExtractor::AddScan).
//  * RbLog (rb_log.h): the MRPT side-by-side range–bearing logs.
// Frames: the filter runs in the plan frame when the header has `start`
// (initial pose = start, P0 = 0, as the paper); otherwise it starts at the
// first truth pose when there is one, else at the odometry origin.
// Odometry trajectory = start ∘ dead-reckoned odometry.
#ifndef SALIENT_SLAM_SLAM_RUNNER_H_
#define SALIENT_SLAM_SLAM_RUNNER_H_

#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "salient/features/observation.h"
#include "salient/io/exploration_log.h"
#include "salient/io/trajectory_io.h"
#include "salient/slam/data_association.h"
#include "salient/slam/ekf_slam.h"
#include "salient/slam/landmark_map.h"
#include "salient/slam/rb_log.h"

namespace salient {

// A point landmark whose plan-frame position is known before the run (a
// cylinder placed and measured by the integrator): it enters the map at the
// start, confirmed, with this covariance, and is associated like any other
// point landmark.
struct SurveyedPoint {
  Vec2 position = Vec2::Zero();
  Mat2 covariance = Mat2::Identity();
  // A round landmark (cylinder) of this radius: sonar echoes come from its
  // surface, so a point observation paired with it measures |c − s| − ρ and
  // its range is lengthened by ρ before the update. 0: a point.
  double radius_m = 0.0;
};

struct SlamRunnerOptions {
  EkfSlamOptions ekf;
  // Landmarks known before the run (plan frame). Used only when the filter
  // runs in the plan frame (the log header has `start`); empty by default:
  // the paper's SLAM knows nothing of the world.
  std::vector<SurveyedPoint> surveyed_points;
  AssociationOptions association;
  TentativeOptions tentative;
  // wheel_base_m is taken from the log header. Default k = 3e-6 m²/m per
  // wheel: 1.5× the simulator's random k, covering its systematic errors
  // (chosen with the 20-seed home-route Monte Carlo, see README).
  OdometryNoiseOptions odometry = DefaultOdometryNoise();
  static OdometryNoiseOptions DefaultOdometryNoise() {
    OdometryNoiseOptions o;
    o.variance_per_m = 3.0e-6;
    return o;
  }
  // Use observation ids when the source has them (lm / rb / front end).
  bool use_known_ids = true;
  // rb logs: use the log's own σ for Q (true) or the wheel-travel model.
  bool rb_use_log_sigma = true;
  // Point observations closer than this are dropped (the bearing of a
  // landmark a few cm away is meaningless and the model is singular at 0).
  double min_range_m = 0.1;
  // Closer than this, an unassociated sighting starts a landmark only when it
  // is also incompatible (d² ≥ association.new_landmark_chi2) with every
  // point landmark in the plan frame (MinPointDistanceChi2): the polar gate
  // is unreliable at short range (the bearing of a landmark a few σ away
  // swings by radians; earlier, on large.txt, a 0.2 m sighting started a
  // duplicate), but dropping such sightings outright lost large.txt's id 147,
  // seen at 0.50 and 0.44 m from the first two poses (P0 = 0) and next at
  // step 103: the best-anchored landmark of the map, whose loss alone raised
  // the ATE from 0.0353 to 0.0413 m (known ids) and 0.0357 to 0.0417 m (NN).
  double min_new_landmark_range_m = 0.5;
  // Multiplies the covariance of front-end (sonar) observations; lm records
  // and rb logs use their headers' σ as is. Default 1.5: the sonar
  // salient features' group covariances are optimistic (home run, seeds 1–20).
  double observation_covariance_scale = 1.5;
  // Extra factor on line (rho, alpha) covariances from the front end, whose
  // least-squares fits of a few sonar points are overconfident (home run,
  // seed 3, t = 40 s: a 0.84 m line 4σ off in alpha with σ_α = 0.013).
  // Default 9 (σ × 3), chosen on the home run seeds 1–5.
  double line_covariance_scale = 9.0;
  // A landmark is updated at most once per this interval (0 = every time);
  // extra sightings within it are dropped (overlapping sonar windows re-emit
  // the same feature, which is not an independent observation).
  double min_update_interval_s = 0.0;
  // Lines: σ of the end points along the line at creation and extension;
  // maximum gap between an observed and a map segment along the line.
  double line_along_sigma_m = 0.10;
  double line_max_gap_m = 0.30;
  // A line seen from the other side than the one its landmark was first
  // seen from is that landmark only when it matches tightly (NIS below this
  // χ²(2) value, 4.61 = 90 %): a thin wall has two faces on one line, but a
  // face across a wall is another object. With the ordinary gate (13.8 and
  // line covariances ×9) the hall wall seen from the hall was taken for the
  // TV-stand face 0.45 m behind it and dragged the pose 0.4 m (home, seed 2,
  // one cylinder in the living room). +inf disables the rule.
  double back_face_gate_chi2 = 4.61;
};

struct ErrorStats {  // as evo names them
  double rmse = 0.0, mean = 0.0, median = 0.0, std = 0.0, min = 0.0, max = 0.0;
  int count = 0;
};
// Translation errors of `estimate` against `truth` interpolated at the
// estimate's timestamps (estimates outside the truth's time span skipped),
// no alignment (both are in the plan frame).
ErrorStats ComputeAte(const Trajectory& truth, const Trajectory& estimate);
ErrorStats Stats(std::vector<double> v);

struct SlamStep {
  double t = 0.0;
  Pose2 pose;
  Mat3 Pvv = Mat3::Zero();
  double det_Pvv = 0.0;
  std::optional<double> nees;  // 3-DOF pose NEES when truth is known
  int num_landmarks = 0;
  int num_updates = 0;  // measurements applied at this step
  std::optional<double> mean_nis;
};

struct SlamResult {
  Trajectory truth, odom, slam;
  std::vector<SlamStep> steps;
  LandmarkMap map;
  int total_updates = 0;
  int new_landmarks = 0;
  int discarded = 0;
  int tentative_pending = 0;  // still tentative at the end (not in the map)
  int removed_tentative = 0;  // tentative landmarks removed unconfirmed
  double nis_sum = 0.0;       // Σ per-measurement NIS (2 DOF each)
  int nis_count = 0;
  // For rb logs with own association: map landmarks whose sightings came
  // mostly from an id already claimed by another map landmark.
  int duplicate_landmarks = -1;
  int distinct_true_ids = -1;
  double predict_seconds = 0.0, update_seconds = 0.0, total_seconds = 0.0;
  int num_predicts = 0, num_update_calls = 0;
};

// The feature front end: `add_scan` is FeatureExtractor::AddScan (the scan
// at odometry-frame pose `odom_pose`), `flush` (optional) FeatureExtractor::
// Flush at the end of the log. Observations are relative to the robot pose
// at the scan's time.
// A callable f(odom_pose, scan) converts implicitly (add_scan only).
struct FrontEnd {
  using AddScanFn =
      std::function<FeatureObservations(const Pose2& odom_pose, const SonarScanRecord&)>;
  FrontEnd() = default;
  template <typename F, typename = std::enable_if_t<std::is_invocable_r_v<
                            FeatureObservations, F, const Pose2&, const SonarScanRecord&>>>
  FrontEnd(F add) : add_scan(std::move(add)) {}  // NOLINT(google-explicit-constructor)

  AddScanFn add_scan;
  std::function<FeatureObservations()> flush;
};

class SlamRunner {
 public:
  explicit SlamRunner(const SlamRunnerOptions& options);

  // Runs the whole log; sonar records are ignored when `front_end.add_scan`
  // is empty, lm records when `use_lm` is false.
  SlamResult Run(const ExplorationLog& log, const FrontEnd& front_end = {}, bool use_lm = true);
  SlamResult Run(const RbLog& log);

  const EkfSlam& ekf() const { return ekf_; }

 private:
  void Start(const Pose2& pose);
  // Puts options_.surveyed_points into the map (first sighting time t).
  void AddSurveyedPoints(double t);
  void Predict(const Pose2& delta, const Mat3& Q);
  // One measurement step with point (range, bearing) and line observations.
  void Observe(double t, const std::vector<PointObservation>& points,
               const std::vector<LineObservation>& lines);
  void Record(double t, const std::optional<Pose2>& truth);
  // Confirms tentative landmarks with enough sightings; removes those that
  // timed out.
  void Maintain(double t);
  int NumConfirmed() const;
  SlamResult Finish();

  SlamRunnerOptions options_;
  EkfSlam ekf_;
  std::vector<int> id_to_landmark_;           // known id → landmark index
  std::vector<std::vector<int>> source_ids_;  // per landmark: true ids seen (scoring)
  SlamResult result_;
  int num_surveyed_ = 0;  // landmarks 0 .. num_surveyed_ − 1 are surveyed_points
  double obs_scale_ = 1.0;
  int step_updates_ = 0;
  double step_nis_ = 0.0;
};

// Returns the steps of a timeseries.csv written by WriteSlamOutputs (t, pose,
// det_Pvv, P_vv from the sigmas and covariances, nees, counts, mean_nis).
// Throws InputError naming the file, line and column on anything else.
std::vector<SlamStep> ParseSlamTimeseries(const std::string& text, const std::string& name);
std::vector<SlamStep> ReadSlamTimeseries(const std::string& path);

// Writes trajectory_{truth,odom,slam}.tum, landmarks.{json,csv},
// timeseries.csv and summary.json into `dir` (created). `extra` is merged
// into summary.json's "input" object.
void WriteSlamOutputs(const std::string& dir, const SlamResult& result,
                      const std::string& input_description);

}  // namespace salient

#endif  // SALIENT_SLAM_SLAM_RUNNER_H_
