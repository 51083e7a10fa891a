#include "salient/report/survey.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "salient/io/error.h"
#include "salient/world/plan_loader.h"
#include "salient/world/scene.h"

namespace salient {
namespace {

class StageClock {
 public:
  explicit StageClock(SurveyResult* r, const SurveyOptions& o) : r_(r), o_(o) {}
  void Begin(const std::string& name) {
    End();
    name_ = name;
    start_ = std::chrono::steady_clock::now();
    if (o_.progress) o_.progress(name_, 0.0);
  }
  void End() {
    if (name_.empty()) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    r_->stage_seconds.push_back({name_, s});
    if (o_.progress) o_.progress(name_, 1.0);
    name_.clear();
  }

 private:
  SurveyResult* r_;
  const SurveyOptions& o_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

// Registration runs only when the start pose is unknown (a recorded run
// without --start); otherwise the known start is used as is.
MapRunResult Map(const SurveyResult& r, const std::optional<Pose2>& given_start,
                 const SurveyOptions& o, bool register_to_plan) {
  MapRunInputs in;
  in.log = &r.log;
  in.slam = r.slam.slam;
  in.odom = r.slam.odom;
  in.truth = r.slam.truth;
  in.landmarks = r.slam.map;
  in.plan = &r.plan;
  in.given_start = given_start;
  MapRunOptions mo;
  mo.occupancy.resolution_m = o.occupancy_resolution_m;
  mo.feature_match_radius_m = o.feature_match_radius_m;
  mo.register_to_plan = register_to_plan;
  return RunMapping(in, mo);
}

// The plan with the recorded run's SLAM trajectory as its route (every
// ~0.5 m), so verification reruns what the robot really drove.
FloorPlan RouteFromTrajectory(const FloorPlan& plan, const Trajectory& slam, double speed) {
  FloorPlan out = plan;
  out.route.waypoints.clear();
  out.route.speed_mps = speed;
  for (const StampedPose& s : slam) {
    const Vec2 p = s.pose.translation();
    if (out.route.waypoints.empty() || (p - out.route.waypoints.back()).norm() >= 0.5) {
      out.route.waypoints.push_back(p);
    }
  }
  if (out.route.waypoints.size() < 2) {
    throw InputError("recorded run: the SLAM trajectory is too short to rerun for verification");
  }
  return out;
}

std::vector<Circle> Circles(const std::vector<Vec2>& positions, double radius) {
  std::vector<Circle> c;
  for (const Vec2& p : positions) c.push_back({p, radius});
  return c;
}

}  // namespace

void ComputeFieldAndPlacement(const SurveyOptions& options, SurveyResult* r,
                              const std::function<void()>& on_placement) {
  const Scene scene(r->plan);
  std::vector<RunPoseSample> run;
  if (options.use_run_uncertainty) {
    for (const SlamStep& s : r->slam.steps) run.push_back({s.pose, s.Pvv});
  }
  const ObservabilityField field(scene, r->slam.map, options.field, run);
  r->field_grid = field.grid();
  r->operating_area = field.operating_area();
  r->min_eigen_before = field.MinEigenRaster();
  r->log_det_before = field.LogDetRaster();
  r->weak = FindWeakAreas(field);
  r->slam_able_before = field.SlamAbleFraction();
  r->operating_area_m2 = field.AreaM2();
  std::vector<std::pair<Pose2, double>> det_samples;
  for (const SlamStep& s : r->slam.steps) det_samples.push_back({s.pose, s.det_Pvv});
  r->det_pvv_along_path = RasterizeTrajectoryValues(r->field_grid, det_samples);

  if (on_placement) on_placement();
  PlacementOptions placement = options.placement;
  placement.surveyed_cylinders = options.surveyed_cylinders;
  const PlacementOptimizer optimizer(scene, field, placement);
  r->cylinder_radius_m = options.placement.cylinder_radius_m;
  r->optimized = options.target_fraction ? optimizer.OptimizeForFraction(*options.target_fraction)
                                         : optimizer.Optimize(options.k);
  const int k = static_cast<int>(r->optimized.positions.size());
  r->random_draws.clear();
  for (int i = 0; i < std::max(1, options.verification_seeds); ++i) {
    r->random_draws.push_back(optimizer.RandomPlacement(k, options.seed + i));
  }
  r->random_baseline = r->random_draws.front();
  r->centroid_baseline = optimizer.WeakAreaCentroids(r->weak.areas, k);
  double previous = r->optimized.before.slam_able_fraction;
  for (size_t i = 0; i < r->optimized.candidates.size(); ++i) {
    const std::vector<int> prefix(r->optimized.candidates.begin(),
                                  r->optimized.candidates.begin() + i + 1);
    const double f = optimizer.Evaluate(prefix).slam_able_fraction;
    r->cylinder_gain.push_back(f - previous);
    previous = f;
  }
  for (const Vec2& p : r->optimized.positions) {
    Vec2 best = p;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Corner& c : scene.corners()) {
      const double d = (c.point - p).norm();
      if (d < best_d) best_d = d, best = c.point;
    }
    r->cylinder_reference_corner.push_back(best);
  }
  {
    LandmarkMap with = r->slam.map;
    for (const Vec2& p : r->optimized.positions) {
      PointLandmark l;
      l.position = p;
      l.covariance =
          Mat2::Identity() * options.placement.prior_sigma_m * options.placement.prior_sigma_m;
      l.surveyed = options.surveyed_cylinders;
      with.points.push_back(l);
    }
    const ObservabilityField after(scene, with, r->field_grid, r->operating_area, options.field,
                                   run);
    r->min_eigen_after = after.MinEigenRaster();
    r->slam_able_after_predicted = after.SlamAbleFraction();
  }
}

SurveyResult RunSurvey(const SurveyOptions& options) {
  SurveyResult r;
  r.options = options;
  StageClock clock(&r, options);

  clock.Begin("plan");
  r.plan = LoadPlanAnyFormat(options.plan_path);

  clock.Begin("exploration");
  if (options.log_path) {
    r.log = ReadExplorationLog(*options.log_path);
    r.run_source = "recorded: " + *options.log_path;
    if (options.start_in_plan) r.log.header.start_in_plan = options.start_in_plan;
  } else {
    Simulator::Options sim = options.simulator;
    sim.seed = options.seed;
    r.log = Simulator(sim).Run(r.plan, &r.simulation);
    r.run_source = "simulated along the plan's route, seed " + std::to_string(options.seed) + ", " +
                   std::to_string(static_cast<int>(std::lround(r.simulation.duration_s / 60.0))) +
                   " min";
  }

  clock.Begin("slam");
  r.slam = RunSonarSlam(r.log, options.pipeline);

  clock.Begin("map");
  const bool knows_start = r.log.header.start_in_plan.has_value();
  r.mapping = std::make_shared<MapRunResult>(Map(r, std::nullopt, options, !knows_start));
  if (!knows_start) {
    // A recorded run in its odometry frame: register it to the plan, then
    // rerun SLAM from the estimated start so everything is in the plan frame.
    r.registered_start = r.mapping->start;
    if (r.mapping->registration)
      r.registration_residual_m = r.mapping->registration->residual_rms_m;
    r.log.header.start_in_plan = r.mapping->start;
    r.slam = RunSonarSlam(r.log, options.pipeline);
    r.mapping = std::make_shared<MapRunResult>(Map(r, r.log.header.start_in_plan, options, false));
  }
  r.occupancy_frame = r.mapping->frame;
  for (const TrajectoryMap& m : r.mapping->maps) {
    const OccupancyScore s = m.score.value_or(OccupancyScore{});
    if (m.name == "slam") {
      r.occupancy = m.trinary;
      r.occupancy_score_slam = s;
    } else if (m.name == "odom") {
      r.occupancy_score_odom = s;
    } else if (m.name == "truth") {
      r.occupancy_score_truth = s;
    }
  }
  if (r.mapping->features) r.feature_score = *r.mapping->features;

  clock.Begin("field");
  ComputeFieldAndPlacement(options, &r, [&clock]() { clock.Begin("placement"); });

  clock.Begin("verification");
  std::vector<VerificationArm> arms = {
      {"none", {}},
      {"optimized", Circles(r.optimized.positions, r.cylinder_radius_m)},
      {"random", Circles(r.random_baseline.positions, r.cylinder_radius_m)},
      {"weak-area centroids", Circles(r.centroid_baseline.positions, r.cylinder_radius_m)}};
  for (const PlacementResult& draw : r.random_draws) {
    arms[2].cylinders_per_seed.push_back(Circles(draw.positions, r.cylinder_radius_m));
  }
  VerificationOptions vo;
  vo.num_seeds = options.verification_seeds;
  vo.first_seed = options.seed;
  vo.simulator = options.simulator;
  vo.pipeline = options.pipeline;
  vo.threads = options.threads;
  vo.surveyed_cylinder_sigma_m = options.surveyed_cylinders ? options.placement.prior_sigma_m : 0.0;
  if (options.progress) {
    vo.progress = [&options](int done, int total) {
      options.progress("verification", static_cast<double>(done) / total);
    };
  }
  const FloorPlan world =
      options.log_path ? RouteFromTrajectory(r.plan, r.slam.slam, r.plan.route.speed_mps) : r.plan;
  r.verification = Verify(world, arms, vo);
  clock.End();
  return r;
}

}  // namespace salient
