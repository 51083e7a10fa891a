#include "salient/slam/slam_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "salient/geometry/angles.h"
#include "salient/io/error.h"
#include "salient/sim/random.h"

namespace salient {
namespace {

const std::string kRbDir = std::string(SALIENT_SHARED_DIR) + "/data/rb/";

// A synthetic range–bearing log like shared/data/rb (robot on a circle,
// odometry increments with σ per step, observations within 4 m and ±90°).
RbLog SyntheticRbLog(uint64_t seed, int steps, int num_landmarks, double clutter_per_step = 0.0,
                     bool ids = true) {
  Rng rng(seed);
  RbLog log;
  log.odom_sigma = Vec3(0.01, 0.01, 0.005);
  log.range_sigma_m = 0.05;
  log.bearing_sigma_rad = 0.0175;
  std::vector<Vec2> lm;
  Rng lrng(1000 + num_landmarks);  // same map for every seed
  while (static_cast<int>(lm.size()) < num_landmarks) {
    const Vec2 p(lrng.Uniform(0, 12), lrng.Uniform(0, 10));
    bool ok = true;
    for (const Vec2& q : lm) ok = ok && (p - q).norm() >= 0.5;
    if (ok) lm.push_back(p);
  }
  Pose2 truth{10.0, 5.0, kPi / 2};
  const double w = 0.2 / 4.0;  // circle of radius 4 m at 0.2 m/step
  for (int k = 0; k <= steps; ++k) {
    RbStep s;
    s.t = k;
    if (k > 0) {
      const Pose2 d = {4.0 * std::sin(w), 4.0 * (1 - std::cos(w)), w};
      truth = Compose(truth, d);
      s.odom = {d.x + rng.Normal(0, 0.01), d.y + rng.Normal(0, 0.01),
                d.theta + rng.Normal(0, 0.005)};
    }
    s.truth = truth;
    for (int i = 0; i < num_landmarks; ++i) {
      const Vec2 z = RangeBearing(truth, lm[i]);
      if (z.x() > 4.0 || std::abs(z.y()) > kPi / 2) continue;
      s.observations.push_back(
          {ids ? i : -1, z.x() + rng.Normal(0, 0.05), WrapAngle(z.y() + rng.Normal(0, 0.0175))});
    }
    if (rng.Uniform() < clutter_per_step) {
      s.observations.push_back({-1, rng.Uniform(0.5, 4.0), rng.Uniform(-kPi / 2, kPi / 2)});
    }
    log.steps.push_back(s);
  }
  return log;
}

TEST(RbLog, ParsesStepsAndReportsFileLine) {
  const RbLog log = ParseRbLog(
      "# c\nsigma 0.01 0.01 0.005 0.05 0.0175\ntruth 0 1 2 0.5\nobs 0 4 3.5 0.1\n"
      "odom 1 0.2 0 0.01\nobs 1 -1 2.0 -0.3\ntruth 1 1.2 2 0.51\n",
      "x.txt");
  ASSERT_EQ(log.steps.size(), 2u);
  EXPECT_EQ(log.steps[0].observations.size(), 1u);
  EXPECT_EQ(log.steps[0].observations[0].id, 4);
  EXPECT_NEAR(log.steps[1].odom.x, 0.2, 1e-15);
  EXPECT_EQ(log.steps[1].observations[0].id, -1);
  ASSERT_TRUE(log.steps[1].truth.has_value());
  EXPECT_NEAR(log.range_sigma_m, 0.05, 1e-15);
  try {
    ParseRbLog("sigma 0.01 0.01 0.005 0.05 0.0175\nodom 1 0.2 zz 0\n", "bad.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2: odom"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseRbLog("odom 1 0 0 0\n", "a"), InputError);
  EXPECT_THROW(ParseRbLog("sigma 1 1 1 1 1\nodom 2 0 0 0\nodom 1 0 0 0\n", "a"), InputError);
  EXPECT_THROW(ParseRbLog("sigma 1 1 1 1 1\nfoo 2 0 0 0\n", "a"), InputError);
  EXPECT_THROW(ParseRbLog("sigma 1 1 1 1\n", "a"), InputError);
  EXPECT_TRUE(LooksLikeRbLog("# x\n\nsigma 1 1 1 1 1\n"));
  EXPECT_FALSE(LooksLikeRbLog("salient-log 1\n"));
}

TEST(ChiSquare, Quantiles) {
  EXPECT_NEAR(ChiSquareQuantile(0.99, 2), 9.2103, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(0.975, 3), 9.3484, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(0.95, 60), 79.082, 1e-2);
  EXPECT_NEAR(ChiSquareQuantile(0.025, 60), 40.482, 1e-2);
}

// Monte Carlo consistency on synthetic range–bearing logs: the average pose
// NEES of 20 runs lies in the two-sided 95 % band for 3 DOF, M = 20
// ([2.02, 4.17], DESIGN §6) for known ids and for own association.
TEST(SlamRunner, MonteCarloNeesOnSyntheticRangeBearingLogs) {
  for (bool known : {true, false}) {
    SlamRunnerOptions o;
    o.use_known_ids = known;
    double sum = 0.0;
    int n = 0;
    const int runs = 20;
    std::vector<double> per_step_sum;
    for (int run = 0; run < runs; ++run) {
      const SlamResult r = SlamRunner(o).Run(SyntheticRbLog(100 + run, 250, 30, 0.0, known));
      if (per_step_sum.empty()) per_step_sum.assign(r.steps.size(), 0.0);
      for (size_t k = 0; k < r.steps.size() && k < per_step_sum.size(); ++k)
        if (r.steps[k].nees) per_step_sum[k] += *r.steps[k].nees;
      EXPECT_LT(ComputeAte(r.truth, r.slam).rmse, ComputeAte(r.truth, r.odom).rmse);
    }
    for (size_t k = 1; k < per_step_sum.size(); ++k) {
      sum += per_step_sum[k] / runs;
      ++n;
    }
    const double avg = sum / n;
    EXPECT_GT(avg, 2.02) << (known ? "known ids" : "own association");
    EXPECT_LT(avg, 4.17) << (known ? "known ids" : "own association");
  }
}

TEST(SlamRunner, SmallRbLogKnownIdsAndOwnAssociation) {
  const RbLog log = ReadRbLog(kRbDir + "small.txt");
  SlamRunnerOptions o;
  const SlamResult k = SlamRunner(o).Run(log);
  EXPECT_EQ(k.map.points.size(), 20u);
  const double ate = ComputeAte(k.truth, k.slam).rmse;
  EXPECT_LT(ate, 0.25);  // MRPT: 0.19 m
  EXPECT_LT(ate, ComputeAte(k.truth, k.odom).rmse);
  o.use_known_ids = false;
  const SlamResult own = SlamRunner(o).Run(log);
  EXPECT_EQ(own.duplicate_landmarks, 0);
  EXPECT_EQ(own.distinct_true_ids, 20);
  EXPECT_LT(ComputeAte(own.truth, own.slam).rmse, 0.25);
}

// Clutter: spurious observations never become landmarks (tentative list)
// and do not break the estimate, with NN and with JCBB.
TEST(SlamRunner, ClutterDoesNotCreateLandmarks) {
  for (AssociationMethod m : {AssociationMethod::kNearestNeighbour, AssociationMethod::kJcbb}) {
    SlamRunnerOptions o;
    o.use_known_ids = false;
    o.association.method = m;
    const RbLog log = SyntheticRbLog(7, 250, 30, 0.5, false);
    const SlamResult r = SlamRunner(o).Run(log);
    int visible = 0;  // landmarks the synthetic run ever sees
    {
      const RbLog ids = SyntheticRbLog(7, 250, 30, 0.0, true);
      std::vector<bool> seen(30, false);
      for (const RbStep& s : ids.steps)
        for (const RbObservation& ob : s.observations) seen[ob.id] = true;
      for (bool b : seen) visible += b;
    }
    EXPECT_LE(static_cast<int>(r.map.points.size()), visible + 1);
    EXPECT_GE(static_cast<int>(r.map.points.size()), visible - 1);
    EXPECT_LT(ComputeAte(r.truth, r.slam).rmse, 0.2);
  }
}

// JCBB rejects a clutter reading that is individually compatible but
// contradicts the heading error the other readings agree on; NN takes it.
TEST(Associate, JcbbRejectsJointlyIncompatibleClutter) {
  EkfSlam ekf({});
  ekf.Reset({0, 0, 0});
  const Mat2 R = Eigen::Vector2d(1e-4, 1e-5).asDiagonal();
  const std::vector<Vec2> L = {{3, 0}, {3, 2}, {2, -3}};
  for (const Vec2& p : L) ekf.AddPoint(RangeBearing(ekf.pose(), p), 1e-8 * Mat2::Identity(), -1, 0);
  // Standing still, the heading becomes uncertain relative to the map: σθ = 0.1.
  ekf.Predict({0, 0, 0}, Eigen::Vector3d(1e-4, 1e-4, 0.01).asDiagonal());
  const Pose2 truth{0, 0, 0.1};  // the true heading is off by +0.1
  std::vector<Vec2> z = {RangeBearing(truth, L[0]), RangeBearing(truth, L[1])};
  Pose2 other{0, 0, -0.15};  // clutter near L[2] as if the heading were −0.15
  z.push_back(RangeBearing(other, L[2]));
  const std::vector<Mat2> Rs(3, R);
  AssociationOptions o;
  o.gate_chi2 = 13.82;
  const std::vector<int> nn = Associate(ekf, LandmarkKind::kPoint, z, Rs, o);
  EXPECT_EQ(nn[0], 0);
  EXPECT_EQ(nn[1], 1);
  EXPECT_EQ(nn[2], 2);
  o.method = AssociationMethod::kJcbb;
  const std::vector<int> jc = Associate(ekf, LandmarkKind::kPoint, z, Rs, o);
  EXPECT_EQ(jc[0], 0);
  EXPECT_EQ(jc[1], 1);
  EXPECT_EQ(jc[2], kDiscarded);
}

// A tentative landmark started next to a confirmed one (as by a range
// outlier) gets no sightings the confirmed one explains, so it is never
// confirmed into a duplicate; without a confirmed rival it is matched. The
// tentative one is closer to z, so the old ML choice was the tentative one.
TEST(Associate, ConfirmedLandmarksComeFirst) {
  EkfSlam ekf({});
  ekf.Reset({0, 0, 0});
  const Mat2 R = Eigen::Vector2d(0.05 * 0.05, 0.0175 * 0.0175).asDiagonal();
  ekf.AddPoint({2.0, 0.3}, 1e-4 * Mat2::Identity(), -1, 0);  // confirmed
  const int t = ekf.AddPoint({2.1, 0.3}, R, -1, 1);          // tentative
  ekf.SetConfirmed(t, false);
  const std::vector<Vec2> z = {{2.07, 0.3}};
  const std::vector<Mat2> Rs = {R};
  AssociationOptions o;
  for (AssociationMethod m : {AssociationMethod::kNearestNeighbour, AssociationMethod::kJcbb}) {
    o.method = m;
    o.confirmed_first = true;
    EXPECT_EQ(Associate(ekf, LandmarkKind::kPoint, z, Rs, o)[0], 0);
    o.confirmed_first = false;
    EXPECT_EQ(Associate(ekf, LandmarkKind::kPoint, z, Rs, o)[0], t);
  }
  // An observation only the tentative landmark explains still confirms it.
  o.confirmed_first = true;
  o.method = AssociationMethod::kNearestNeighbour;
  EXPECT_EQ(Associate(ekf, LandmarkKind::kPoint, {{2.2, 0.3}}, Rs, o)[0], t);
}

// Close to the robot the polar gate misjudges a sighting of a known
// landmark (the bearing swings by radians within a few σ of the estimate):
// Associate calls it new, the plan-frame test MinPointDistanceChi2 finds it
// compatible; far from every landmark both agree that it is new.
TEST(Associate, NearRangeNewLandmarkTestInThePlanFrame) {
  EkfSlam ekf({});
  ekf.Reset({0, 0, 0});
  const Mat2 R = Eigen::Vector2d(0.05 * 0.05, 0.0175 * 0.0175).asDiagonal();
  EXPECT_TRUE(std::isinf(MinPointDistanceChi2(ekf, {0.3, 0.0}, R)));  // no landmark yet
  ekf.AddPoint({0.10, 0.0}, 0.05 * 0.05 * Mat2::Identity(), -1, 0);   // σ = 5 cm, 0.1 m ahead
  const Vec2 z = RangeBearing(ekf.pose(), {-0.06, 0.04});             // 0.16 m from the estimate
  AssociationOptions o;
  EXPECT_EQ(Associate(ekf, LandmarkKind::kPoint, {z}, {R}, o)[0], kNewLandmark);
  EXPECT_LT(MinPointDistanceChi2(ekf, z, R), o.gate_chi2);
  EXPECT_GT(MinPointDistanceChi2(ekf, {0.45, -1.2}, R), o.new_landmark_chi2);
}

// A landmark seen only closer than min_new_landmark_range_m (here from the
// start pose, P0 = 0, the best anchor of the map) is started with own
// association as with known ids, instead of being dropped.
TEST(SlamRunner, CloseFirstSightingStartsALandmark) {
  RbLog log;
  log.odom_sigma = Vec3(0.01, 0.01, 0.005);
  log.range_sigma_m = 0.05;
  log.bearing_sigma_rad = 0.0175;
  const Vec2 lm(0.35, 0.1);
  Pose2 truth{0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    RbStep s;
    s.t = k;
    if (k > 0) {
      s.odom = {0.02, 0, 0};
      truth = Compose(truth, s.odom);
    }
    s.truth = truth;
    const Vec2 z = RangeBearing(truth, lm);
    s.observations.push_back({0, z.x(), z.y()});
    log.steps.push_back(s);
  }
  SlamRunnerOptions o;
  ASSERT_GT(o.min_new_landmark_range_m, (lm - Vec2(0.06, 0)).norm());
  for (bool known : {true, false}) {
    o.use_known_ids = known;
    const SlamResult r = SlamRunner(o).Run(log);
    ASSERT_EQ(r.map.points.size(), 1u) << known;
    EXPECT_EQ(r.new_landmarks, 1);
    EXPECT_EQ(r.total_updates, 3);
    EXPECT_LT((r.map.points[0].position - lm).norm(), 1e-6);
  }
}

// The landmark path of exploration logs: a straight drive past two known
// landmarks with exact `lm` records reproduces the truth exactly.
TEST(SlamRunner, ExplorationLogLandmarkPathHandChecked) {
  ExplorationLog log;
  log.header.start_in_plan = Pose2{1.0, 1.0, 0.0};
  const Vec2 A(3.0, 2.0), B(5.0, 0.0);
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k;
    const Pose2 odom{0.1 * k, 0.0, 0.0};
    const Pose2 truth = Compose(*log.header.start_in_plan, odom);
    log.records.push_back(OdometryPoseRecord{t, odom});
    log.records.push_back(TruthRecord{t, truth});
    for (int id : {0, 1}) {
      const Vec2 z = RangeBearing(truth, id == 0 ? A : B);
      log.records.push_back(LandmarkRecord{t, id, z.x(), z.y()});
    }
  }
  const SlamResult r = SlamRunner(SlamRunnerOptions{}).Run(log);
  ASSERT_EQ(r.map.points.size(), 2u);
  EXPECT_LT((r.map.points[0].position - A).norm(), 1e-9);
  EXPECT_LT((r.map.points[1].position - B).norm(), 1e-9);
  ASSERT_EQ(r.slam.size(), 11u);
  for (const StampedPose& p : r.slam) {
    EXPECT_NEAR(p.pose.x, 1.0 + 0.2 * p.t, 1e-9);
    EXPECT_NEAR(p.pose.y, 1.0, 1e-9);
  }
  EXPECT_NEAR(ComputeAte(r.truth, r.slam).max, 0.0, 1e-9);
  EXPECT_NEAR(r.odom.back().pose.x, 2.0, 1e-12);
}

// Surveyed points are in the map from the start, confirmed, and a sighting
// of one corrects a pose that odometry got wrong (an unknown landmark would
// only be mapped at the wrong place). The landmark lies almost straight
// ahead, so its range measures the odometry's error along x.
TEST(SlamRunner, SurveyedPointCorrectsThePoseOnFirstSighting) {
  ExplorationLog log;
  log.header.start_in_plan = Pose2{0.0, 0.0, 0.0};
  const Vec2 A(3.0, 0.2);
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k;
    const Pose2 truth{0.1 * k, 0.0, 0.0};
    const Pose2 odom{0.1 * k + 0.01 * k, 0.0, 0.0};  // odometry overshoots 10 %
    log.records.push_back(OdometryPoseRecord{t, odom});
    log.records.push_back(TruthRecord{t, truth});
    if (k == 10) {
      const Vec2 z = RangeBearing(truth, A);
      log.records.push_back(LandmarkRecord{t, -1, z.x(), z.y()});
    }
  }
  SlamRunnerOptions o;
  o.odometry.variance_per_m = 0.01;  // σ ≈ 0.1 m after 1 m: the 0.1 m error is in the gate
  SlamRunnerOptions without_options = o;
  o.surveyed_points.push_back({A, 1e-6 * Mat2::Identity()});
  const SlamResult with = SlamRunner(o).Run(log);
  const SlamResult without = SlamRunner(without_options).Run(log);
  ASSERT_EQ(with.map.points.size(), 1u);
  EXPECT_TRUE(with.map.points[0].surveyed);
  EXPECT_LT((with.map.points[0].position - A).norm(), 1e-3);
  EXPECT_EQ(with.new_landmarks, 0);
  EXPECT_NEAR(without.slam.back().pose.x, 1.1, 1e-9);             // dead reckoning
  EXPECT_LT(std::abs(with.slam.back().pose.x - 1.0), 0.4 * 0.1);  // error cut by > 60 %
  EXPECT_LT(with.steps.back().det_Pvv, without.steps.back().det_Pvv);
}

// A round surveyed landmark is seen at its surface: with its radius given,
// a sighting at |c − s| − ρ agrees with the exact odometry and leaves the
// pose where it is; taken for a point, it pulls the pose ρ-wards.
TEST(SlamRunner, RoundSurveyedLandmarkIsSeenAtItsSurface) {
  ExplorationLog log;
  log.header.start_in_plan = Pose2{0.0, 0.0, 0.0};
  const Vec2 c(3.0, 0.0);
  const double rho = 0.1;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k;
    const Pose2 truth{0.1 * k, 0.0, 0.0};
    log.records.push_back(OdometryPoseRecord{t, truth});
    log.records.push_back(TruthRecord{t, truth});
    if (k == 10) log.records.push_back(LandmarkRecord{t, -1, 2.0 - rho, 0.0});
  }
  SlamRunnerOptions o;
  o.odometry.variance_per_m = 0.01;
  SlamRunnerOptions as_point = o;
  o.surveyed_points.push_back({c, 1e-6 * Mat2::Identity(), rho});
  as_point.surveyed_points.push_back({c, 1e-6 * Mat2::Identity(), 0.0});
  const SlamResult round = SlamRunner(o).Run(log);
  const SlamResult point = SlamRunner(as_point).Run(log);
  EXPECT_NEAR(round.slam.back().pose.x, 1.0, 1e-6);
  EXPECT_GT(point.slam.back().pose.x, 1.0 + 0.5 * rho);
  EXPECT_EQ(round.total_updates, 1);
}

// A face seen from across a wall is not the wall's other face: a line
// landmark first seen from below (y = 1, seen from y = 0) and then a parallel
// line 0.45 m behind it seen from above (y = 1.45, from y = 2). With the
// ordinary gate the two are associated (the test shows it can fail); with
// the back-face gate they are not, while the same line y = 1 seen from
// above (a thin wall's other face) still is.
TEST(SlamRunner, LineFacesAcrossAWallAreNotAssociated) {
  auto run = [](double behind_y, double back_face_gate_chi2) {
    ExplorationLog log;
    log.header.start_in_plan = Pose2{0.0, 0.0, 0.0};
    std::vector<Pose2> poses;
    for (int k = 0; k <= 4; ++k) poses.push_back({0.5 * k, 0.0, 0.0});
    for (int k = 1; k <= 4; ++k) poses.push_back({2.0 - 0.25 * k, 0.5 * k, 0.0});
    for (int k = 0; k < 3; ++k) poses.push_back({1.0 - 0.1 * k, 2.0, 0.0});
    for (size_t k = 0; k < poses.size(); ++k) {
      const double t = static_cast<double>(k);
      log.records.push_back(OdometryPoseRecord{t, poses[k]});
      log.records.push_back(TruthRecord{t, poses[k]});
      log.records.push_back(SonarScanRecord{t, {}});
    }
    size_t scan = 0;
    FrontEnd front_end = [&](const Pose2&, const SonarScanRecord&) {
      const Pose2 x = poses[scan++];
      FeatureObservations f;
      const bool below = x.y<0.5, above = x.y> 1.9;
      if (!below && !above) return f;
      const double wall_y = below ? 1.0 : behind_y;
      LineObservation o;
      o.rho_m = std::abs(wall_y - x.y);
      o.alpha_rad = below ? M_PI / 2 : -M_PI / 2;
      o.covariance << 1.2e-3, 0.0, 0.0, 1e-4;
      o.end_a = Vec2(0.0 - x.x, wall_y - x.y);
      o.end_b = Vec2(2.0 - x.x, wall_y - x.y);
      o.num_points = 10;
      f.lines.push_back(o);
      return f;
    };
    SlamRunnerOptions options;
    options.back_face_gate_chi2 = back_face_gate_chi2;
    return SlamRunner(options).Run(log, front_end, false);
  };
  const double inf = std::numeric_limits<double>::infinity();
  // Without the rule, the face behind is taken for the first line: the
  // line or the pose is dragged by about 0.1 m or more.
  const SlamResult dragged = run(1.45, inf);
  ASSERT_FALSE(dragged.map.lines.empty());
  EXPECT_GT(std::max(std::abs(dragged.map.lines[0].end_a.y() - 1.0),
                     ComputeAte(dragged.truth, dragged.slam).max),
            0.1);
  const SlamResult r = run(1.45, SlamRunnerOptions{}.back_face_gate_chi2);
  ASSERT_FALSE(r.map.lines.empty());
  EXPECT_NEAR(r.map.lines[0].end_a.y(), 1.0, 0.02);
  EXPECT_NEAR(r.map.lines[0].end_b.y(), 1.0, 0.02);
  EXPECT_LT(ComputeAte(r.truth, r.slam).max, 0.05);
  // ... and the face behind, neither associated nor ambiguous, starts its own.
  ASSERT_EQ(r.map.lines.size(), 2u);
  EXPECT_NEAR(r.map.lines[1].end_a.y(), 1.45, 0.02);
  EXPECT_EQ(r.discarded, 0);
  // The other face of a thin wall is still the same landmark.
  EXPECT_EQ(run(1.0, SlamRunnerOptions{}.back_face_gate_chi2).map.lines.size(), 1u);
}

TEST(Ate, StatsAsEvoNamesThem) {
  const ErrorStats s = Stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_NEAR(s.mean, 2.5, 1e-15);
  EXPECT_NEAR(s.median, 2.5, 1e-15);
  EXPECT_NEAR(s.rmse, std::sqrt(7.5), 1e-15);
  EXPECT_NEAR(s.std, std::sqrt(1.25), 1e-15);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
}

}  // namespace
}  // namespace salient
