#include "salient/planning/observability_field.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "salient/io/error.h"
#include "salient/planning/weak_areas.h"
#include "salient/world/scene.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

FloorPlan Room(double w, double h) { return testing_support::RectangularRoom(w, h); }

ObservabilityOptions FastOptions(double res) {
  ObservabilityOptions o;
  o.resolution_m = res;
  o.padding_m = 0.2;
  return o;
}

TEST(PointRangeBearingTest, JacobiansMatchFiniteDifferences) {
  const Pose2 pose{0.3, -0.7, 2.5};
  const Vec2 p(1.9, 0.4);
  Mat23 J_pose;
  Mat2 J_l;
  const Vec2 z = PointRangeBearing(pose, p, &J_pose, &J_l);
  EXPECT_NEAR(z(0), (p - pose.translation()).norm(), 1e-12);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vec3 v = pose.vector();
    v(k) += h;
    const Vec2 zp = PointRangeBearing(Pose2::FromVector(v), p);
    v(k) -= 2 * h;
    const Vec2 zm = PointRangeBearing(Pose2::FromVector(v), p);
    EXPECT_NEAR(J_pose(0, k), (zp(0) - zm(0)) / (2 * h), 1e-7);
    EXPECT_NEAR(J_pose(1, k), AngleDiff(zp(1), zm(1)) / (2 * h), 1e-7);
  }
  for (int k = 0; k < 2; ++k) {
    Vec2 q = p;
    q(k) += h;
    const Vec2 zp = PointRangeBearing(pose, q);
    q(k) -= 2 * h;
    const Vec2 zm = PointRangeBearing(pose, q);
    EXPECT_NEAR(J_l(0, k), (zp(0) - zm(0)) / (2 * h), 1e-7);
    EXPECT_NEAR(J_l(1, k), AngleDiff(zp(1), zm(1)) / (2 * h), 1e-7);
  }
}

TEST(PointRangeBearingTest, PoseJacobianDoesNotDependOnHeading) {
  const Vec2 p(1.0, 2.0);
  Mat23 J0, J1;
  PointRangeBearing(Pose2{0.2, 0.1, 0.0}, p, &J0);
  PointRangeBearing(Pose2{0.2, 0.1, 2.9}, p, &J1);
  EXPECT_TRUE(J0.isApprox(J1, 1e-15));
}

TEST(LineRhoAlphaTest, JacobiansMatchFiniteDifferencesOnBothSides) {
  const Vec2 a(1.0, 2.0), b(3.5, 2.6);
  for (const Pose2 pose : {Pose2{0.5, 0.2, 0.4}, Pose2{2.0, 4.0, -2.0}}) {
    Mat23 J_pose;
    Mat24 J_ends;
    const Vec2 z = LineRhoAlpha(pose, a, b, &J_pose, &J_ends);
    // ρ is the distance to the infinite line, α points at the foot point.
    const Vec2 u = (b - a).normalized();
    const Vec2 w = a - pose.translation();
    const Vec2 foot = a - u * w.dot(u);
    EXPECT_NEAR(z(0), (foot - pose.translation()).norm(), 1e-12);
    const Vec2 to_foot = foot - pose.translation();
    EXPECT_NEAR(AngleDiff(z(1), std::atan2(to_foot.y(), to_foot.x()) - pose.theta), 0.0, 1e-12);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 v = pose.vector();
      v(k) += h;
      const Vec2 zp = LineRhoAlpha(Pose2::FromVector(v), a, b);
      v(k) -= 2 * h;
      const Vec2 zm = LineRhoAlpha(Pose2::FromVector(v), a, b);
      EXPECT_NEAR(J_pose(0, k), (zp(0) - zm(0)) / (2 * h), 1e-7);
      EXPECT_NEAR(J_pose(1, k), AngleDiff(zp(1), zm(1)) / (2 * h), 1e-7);
    }
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e(a.x(), a.y(), b.x(), b.y());
      e(k) += h;
      const Vec2 zp = LineRhoAlpha(pose, e.head<2>(), e.tail<2>());
      e(k) -= 2 * h;
      const Vec2 zm = LineRhoAlpha(pose, e.head<2>(), e.tail<2>());
      EXPECT_NEAR(J_ends(0, k), (zp(0) - zm(0)) / (2 * h), 1e-7);
      EXPECT_NEAR(J_ends(1, k), AngleDiff(zp(1), zm(1)) / (2 * h), 1e-7);
    }
  }
}

TEST(PoseInformationTest, OneLandmarkMatchesHandSolvedMatrix) {
  // Landmark at distance d along +x: H_p = [[-1, 0, 0], [0, -1/d, -1]],
  // H_l = [[1, 0], [0, 1/d]], S = diag(σr² + σl², σb² + σl²/d²).
  const double d = 2.0, sr = 0.05, sb = DegToRad(3.0), sl = 0.03;
  const Mat2 R = Eigen::Vector2d(sr * sr, sb * sb).asDiagonal();
  const PoseInformation J =
      PointLandmarkInformation(Vec2(1.0, 1.0), Vec2(1.0 + d, 1.0), sl * sl * Mat2::Identity(), R);
  const double s0 = sr * sr + sl * sl;
  const double s1 = sb * sb + sl * sl / (d * d);
  EXPECT_NEAR(J.xx, 1.0 / s0, 1e-9);
  EXPECT_NEAR(J.xy, 0.0, 1e-9);
  EXPECT_NEAR(J.xt, 0.0, 1e-9);
  EXPECT_NEAR(J.yy, 1.0 / (d * d * s1), 1e-9);
  EXPECT_NEAR(J.yt, 1.0 / (d * s1), 1e-6);
  EXPECT_NEAR(J.tt, 1.0 / s1, 1e-6);
  // Rank 2: rotating about the landmark, (0, d, 1)/|·|, is unobservable.
  EXPECT_NEAR((J.Matrix() * Vec3(0.0, d, -1.0)).norm(), 0.0, 1e-6);
  // J equals H_pᵀ S⁻¹ H_p built from the model Jacobians.
  Mat23 H_p;
  Mat2 H_l;
  PointRangeBearing(Pose2{1.0, 1.0, 0.3}, Vec2(1.0 + d, 1.0), &H_p, &H_l);
  const Mat2 S = R + H_l * (sl * sl * Mat2::Identity()) * H_l.transpose();
  EXPECT_TRUE(J.Matrix().isApprox(H_p.transpose() * S.inverse() * H_p, 1e-12));
}

TEST(PoseInformationTest, TwoLandmarksAddAndMakeThePoseObservable) {
  // Landmarks at (d, 0) and (0, d) from the cell, exact (P_l = 0):
  // J = diag-ish sum of two hand-solved terms.
  const double d = 1.5, sr = 0.05, sb = DegToRad(3.0);
  const Mat2 R = Eigen::Vector2d(sr * sr, sb * sb).asDiagonal();
  const PoseInformation J = PointLandmarkInformation(Vec2::Zero(), Vec2(d, 0), Mat2::Zero(), R) +
                            PointLandmarkInformation(Vec2::Zero(), Vec2(0, d), Mat2::Zero(), R);
  const double ir = 1.0 / (sr * sr), ib = 1.0 / (sb * sb);
  Mat3 expected;
  expected << ir + ib / (d * d), 0, -ib / d,  //
      0, ib / (d * d) + ir, ib / d,           //
      -ib / d, ib / d, 2 * ib;
  EXPECT_TRUE(J.Matrix().isApprox(expected, 1e-9)) << J.Matrix();
  // det by hand: (a)(a)(2ib) − a (ib/d)² − (ib/d)² a with a = ir + ib/d².
  const double a = ir + ib / (d * d);
  EXPECT_NEAR(J.Matrix().determinant() / (a * a * 2 * ib - 2 * a * ib * ib / (d * d)), 1.0, 1e-9);
  EXPECT_GT(J.Matrix().determinant(), 0.0);
}

TEST(ObservabilityCriterionTest, SlamAbleMatchesEigenvalueThreshold) {
  ObservabilityCriterion c;
  const Mat2 R = Eigen::Vector2d(0.05 * 0.05, DegToRad(3) * DegToRad(3)).asDiagonal();
  const PoseInformation one =
      PointLandmarkInformation(Vec2::Zero(), Vec2(2, 0), 1e-4 * Mat2::Identity(), R);
  EXPECT_NEAR(c.NormalizedMinEigenvalue(one), 0.0, 1e-9);
  EXPECT_FALSE(c.SlamAble(one));
  const PoseInformation two =
      one + PointLandmarkInformation(Vec2::Zero(), Vec2(0, 2), 1e-4 * Mat2::Identity(), R);
  EXPECT_GT(c.NormalizedMinEigenvalue(two), 1.0);
  EXPECT_TRUE(c.SlamAble(two));
  // Threshold sweep: SlamAble ⟺ λ_min > τ.
  const double lmin = c.NormalizedMinEigenvalue(two);
  c.min_normalized_eigenvalue = 0.99 * lmin;
  EXPECT_TRUE(c.SlamAble(two));
  c.min_normalized_eigenvalue = 1.01 * lmin;
  EXPECT_FALSE(c.SlamAble(two));
  EXPECT_NEAR(c.InformationGain(PoseInformation{}), 0.0, 1e-15);
  EXPECT_GT(c.InformationGain(two), c.InformationGain(one));
}

TEST(OperatingAreaTest, ReachableFreeSpaceWithTheRobotRadius) {
  FloorPlan plan = Room(4.0, 3.0);
  // A closed closet in the corner: free but unreachable.
  plan.walls.push_back({"closet", {{3.0, 2.0}, {4.0, 2.0}}});
  plan.walls.push_back({"closet2", {{3.0, 2.0}, {3.0, 3.0}}});
  const FieldGrid grid = PlanFieldGrid(plan, 0.05, 0.2);
  const cv::Mat area = OperatingArea(plan, grid, 0.25);
  auto in = [&](const Vec2& p) {
    int r, c;
    return grid.CellOf(p, &r, &c) && area.at<uint8_t>(r, c) != 0;
  };
  EXPECT_TRUE(in({1.0, 1.0}));
  EXPECT_TRUE(in({0.3, 1.5}));
  EXPECT_FALSE(in({0.2, 1.5}));   // within the robot radius of the wall
  EXPECT_FALSE(in({3.5, 2.5}));   // closet
  EXPECT_FALSE(in({-0.1, 1.0}));  // outside
  FloorPlan no_route = plan;
  no_route.route.waypoints.clear();
  EXPECT_THROW(OperatingArea(no_route, grid, 0.25), InputError);
}

TEST(FieldGridTest, CellCenterRoundTripsAndRowZeroIsTop) {
  FieldGrid g;
  g.origin = Vec2(-1.0, 2.0);
  g.resolution_m = 0.1;
  g.rows = 20;
  g.cols = 30;
  int r, c;
  ASSERT_TRUE(g.CellOf(Vec2(-0.95, 3.95), &r, &c));
  EXPECT_EQ(r, 0);
  EXPECT_EQ(c, 0);
  ASSERT_TRUE(g.CellOf(Vec2(1.95, 2.05), &r, &c));
  EXPECT_EQ(r, 19);
  EXPECT_EQ(c, 29);
  EXPECT_TRUE(g.CellCenter(r, c).isApprox(Vec2(1.95, 2.05)));
  EXPECT_FALSE(g.CellOf(Vec2(-1.01, 2.5), &r, &c));
}

TEST(ObservabilityFieldTest, FieldMatchesPerCellSumWithRangeAndOcclusion) {
  FloorPlan plan = Room(6.0, 4.0);
  // A partition from the floor to y = 3 at x = 3 (door at the top).
  plan.walls.push_back({"partition", {{3.0, 0.0}, {3.0, 3.0}}});
  const Scene scene(plan);
  LandmarkMap map;
  PointLandmark l1;
  l1.position = Vec2(1.5, 2.0);
  l1.covariance = 0.03 * 0.03 * Mat2::Identity();
  map.points.push_back(l1);
  PointLandmark l2 = l1;
  l2.position = Vec2(2.0, 1.0);
  map.points.push_back(l2);
  ObservabilityOptions o = FastOptions(0.1);
  o.max_range_m = 2.0;
  const ObservabilityField field(scene, map, o);
  const FieldGrid& g = field.grid();
  const Mat2 R =
      Eigen::Vector2d(o.range_sigma_m * o.range_sigma_m, o.bearing_sigma_rad * o.bearing_sigma_rad)
          .asDiagonal();
  int checked = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const int idx = g.Index(r, c);
      if (!field.InArea(idx)) continue;
      const Vec2 q = g.CellCenter(r, c);
      PoseInformation expect;
      int count = 0;
      for (const PointLandmark& l : map.points) {
        const double dist = (q - l.position).norm();
        // Cells near the range limit or the partition's shadow edge may go
        // either way (sweep discretisation): skip them.
        if (std::abs(dist - o.max_range_m) < 0.1) goto next_cell;
        const bool blocked = q.x() > 3.0;  // the partition hides x > 3 below the door
        if (blocked && q.y() > 2.6) goto next_cell;
        if (dist <= o.max_range_m && !blocked) {
          expect += PointLandmarkInformation(q, l.position, l.covariance, R);
          ++count;
        }
      }
      EXPECT_EQ(field.UsableCount(idx), count) << q.transpose();
      EXPECT_TRUE(field.Information(idx).Matrix().isApprox(expect.Matrix(), 1e-9) ||
                  (count == 0 && field.Information(idx).Matrix().norm() == 0.0));
      EXPECT_EQ(static_cast<int>(field.UsableLandmarks(idx).size()), count);
      ++checked;
    next_cell:;
    }
  }
  EXPECT_GT(checked, 800);
  // Rasters: NaN outside the area, finite inside.
  const cv::Mat ld = field.LogDetRaster();
  const cv::Mat le = field.MinEigenRaster();
  int r, c;
  ASSERT_TRUE(g.CellOf(Vec2(1.8, 1.5), &r, &c));
  EXPECT_TRUE(std::isfinite(ld.at<float>(r, c)));
  EXPECT_NEAR(le.at<float>(r, c),
              o.criterion.NormalizedMinEigenvalue(field.Information(g.Index(r, c))), 1e-4);
  ASSERT_TRUE(g.CellOf(Vec2(0.1, 0.1), &r, &c));
  EXPECT_TRUE(std::isnan(ld.at<float>(r, c)));
  EXPECT_EQ(field.UsableCountRaster().at<int>(r, c), 0);
}

TEST(ObservabilityFieldTest, LandmarkInsidePlanCylinderIsSeenPastIt) {
  FloorPlan plan = Room(5.0, 5.0);
  plan.cylinders.push_back({"c", {Vec2(2.5, 2.5), 0.1}});
  const Scene scene(plan);
  LandmarkMap map;
  PointLandmark l;
  l.position = Vec2(2.5, 2.5);
  l.covariance = 1e-4 * Mat2::Identity();
  map.points.push_back(l);
  const ObservabilityField field(scene, map, FastOptions(0.1));
  int r, c;
  for (const Vec2& q : {Vec2(1.0, 2.5), Vec2(4.0, 2.5), Vec2(2.5, 1.0), Vec2(3.5, 3.5)}) {
    ASSERT_TRUE(field.grid().CellOf(q, &r, &c));
    EXPECT_EQ(field.UsableCount(field.grid().Index(r, c)), 1) << q.transpose();
  }
}

TEST(ObservabilityFieldTest, LineLandmarkOnlyWhereTheFootFallsOnTheSegment) {
  FloorPlan plan = Room(6.0, 4.0);
  const Scene scene(plan);
  LandmarkMap map;
  LineLandmark line;
  line.end_a = Vec2(2.0, 0.0);  // part of the bottom wall
  line.end_b = Vec2(4.0, 0.0);
  line.covariance = 1e-4 * Eigen::Matrix4d::Identity();
  map.lines.push_back(line);
  ObservabilityOptions o = FastOptions(0.1);
  o.line_foot_margin_m = 0.1;
  const ObservabilityField field(scene, map, o);
  const FieldGrid& g = field.grid();
  int r, c;
  ASSERT_TRUE(g.CellOf(Vec2(3.0, 1.5), &r, &c));
  const PoseInformation J = field.Information(g.Index(r, c));
  EXPECT_EQ(field.UsableCount(g.Index(r, c)), 1);
  const Mat2 R = Eigen::Vector2d(o.line_rho_sigma_m * o.line_rho_sigma_m,
                                 o.line_alpha_sigma_rad * o.line_alpha_sigma_rad)
                     .asDiagonal();
  EXPECT_TRUE(J.Matrix().isApprox(
      LineLandmarkInformation(g.CellCenter(r, c), line.end_a, line.end_b, line.covariance, R)
          .Matrix(),
      1e-12));
  // Hand-solved with exact end points: H_p = [[0, 1, 0], [0, 0, -1]], so
  // J = diag(0, 1/σρ², 1/σα²): nothing along the line.
  const PoseInformation exact =
      LineLandmarkInformation(Vec2(3.0, 1.5), line.end_a, line.end_b, Eigen::Matrix4d::Zero(), R);
  Mat3 expected = Mat3::Zero();
  expected(1, 1) = 1.0 / R(0, 0);
  expected(2, 2) = 1.0 / R(1, 1);
  EXPECT_TRUE(exact.Matrix().isApprox(expected, 1e-12)) << exact.Matrix();
  EXPECT_NEAR(J.xx, 0.0, 1e-9);
  for (const Vec2& q : {Vec2(1.7, 1.5), Vec2(4.3, 1.5), Vec2(3.0, 3.5)}) {
    ASSERT_TRUE(g.CellOf(q, &r, &c));
    EXPECT_EQ(field.UsableCount(g.Index(r, c)), 0) << q.transpose();
  }
  ASSERT_TRUE(g.CellOf(Vec2(3.0, 2.9), &r, &c));  // ρ = 2.9 ≤ 3 m
  EXPECT_EQ(field.UsableCount(g.Index(r, c)), 1);
}

TEST(ObservabilityFieldTest, PlanLandmarksAreConvexCornersAndCylinders) {
  FloorPlan plan = Room(6.0, 4.0);
  Obstacle box;
  box.name = "table";
  box.polygon.vertices = {{2, 1}, {3, 1}, {3, 2}, {2, 2}};
  plan.obstacles.push_back(box);
  plan.cylinders.push_back({"c", {Vec2(4.5, 3.0), 0.1}});
  const Scene scene(plan);
  const LandmarkMap map = PlanLandmarks(scene, 0.03);
  // 4 table corners, the outline's 4 outer corners (convex seen from
  // outside, no cell inside sees them) and the cylinder.
  ASSERT_EQ(map.points.size(), 9u);
  EXPECT_TRUE(map.points.back().position.isApprox(Vec2(4.5, 3.0)));
  EXPECT_NEAR(map.points[0].covariance(0, 0), 9e-4, 1e-12);
}

// Three well-spread landmarks make the whole room SLAM-able by prediction;
// a run along y = 2 with σ_xy = 0.3 m (outside the 0.1 m reference) makes the
// cells within run_radius_m of its path weak, and only there; a surveyed
// landmark close by repairs them when one update of P_run with it passes the
// criterion, which is checked against the hand-formed sum.
TEST(ObservabilityFieldTest, RunTestMarksCellsNearAnUncertainPath) {
  const FloorPlan plan = Room(6.0, 4.0);
  const Scene scene(plan);
  LandmarkMap map;
  for (const Vec2& p : {Vec2(1.0, 1.0), Vec2(5.0, 1.2), Vec2(3.0, 3.4)}) {
    PointLandmark l;
    l.position = p;
    l.covariance = 0.02 * 0.02 * Mat2::Identity();
    map.points.push_back(l);
  }
  ObservabilityOptions o = FastOptions(0.1);
  o.max_range_m = 8.0;
  o.run_radius_m = 0.3;
  const Mat3 P_run = Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.03 * 0.03).asDiagonal();
  std::vector<RunPoseSample> run;
  for (double x = 1.0; x <= 5.0 + 1e-9; x += 0.5) run.push_back({Pose2{x, 2.0, 0.0}, P_run});

  const ObservabilityField predicted(scene, map, o);
  const ObservabilityField with_run(scene, map, o, run);
  const FieldGrid& g = with_run.grid();
  int near = 0, far = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const int idx = g.Index(r, c);
      if (!with_run.InArea(idx)) continue;
      const Vec2 q = g.CellCenter(r, c);
      ASSERT_TRUE(predicted.SlamAble(idx)) << q.transpose();
      EXPECT_FALSE(predicted.RunNear(idx));
      const double d = q.x() < 1.0   ? (q - Vec2(1.0, 2.0)).norm()
                       : q.x() > 5.0 ? (q - Vec2(5.0, 2.0)).norm()
                                     : std::abs(q.y() - 2.0);
      if (std::abs(d - o.run_radius_m) < 0.06) continue;  // the band's edge
      if (d < o.run_radius_m) {
        ++near;
        EXPECT_TRUE(with_run.RunNear(idx));
        EXPECT_TRUE(with_run.RunWeak(idx)) << q.transpose();
        EXPECT_FALSE(with_run.SlamAble(idx));
        EXPECT_TRUE(with_run.RunInformation(idx).Matrix().isApprox(P_run.inverse(), 1e-9));
        EXPECT_EQ(WeakReasonOf(with_run, idx), WeakReason::kRunUncertain);
      } else {
        ++far;
        EXPECT_FALSE(with_run.RunNear(idx));
        EXPECT_TRUE(with_run.SlamAble(idx)) << q.transpose();
      }
    }
  }
  EXPECT_GT(near, 150);
  EXPECT_GT(far, 1000);
  const WeakAreaMap weak = FindWeakAreas(with_run);
  ASSERT_EQ(weak.areas.size(), 1u);
  EXPECT_EQ(weak.areas[0].reason, WeakReason::kRunUncertain);
  EXPECT_NEAR(weak.areas[0].centroid.y(), 2.0, 0.05);

  // A surveyed landmark at (3, 2.5): cells near it pass, as the sum says.
  LandmarkMap surveyed = map;
  PointLandmark cyl;
  cyl.position = Vec2(3.0, 2.5);
  cyl.covariance = 0.02 * 0.02 * Mat2::Identity();
  cyl.surveyed = true;
  surveyed.points.push_back(cyl);
  const ObservabilityField repaired(scene, surveyed, o, run);
  const Mat2 R =
      Eigen::Vector2d(o.range_sigma_m * o.range_sigma_m, o.bearing_sigma_rad * o.bearing_sigma_rad)
          .asDiagonal();
  int fixed = 0, still_weak = 0;
  for (double x = 1.05; x < 5.0; x += 0.1) {
    int r, c;
    ASSERT_TRUE(g.CellOf(Vec2(x, 2.05), &r, &c));
    const int idx = g.Index(r, c);
    const Vec2 q = g.CellCenter(r, c);
    const PoseInformation J_cyl = PointLandmarkInformation(q, cyl.position, cyl.covariance, R);
    EXPECT_TRUE(repaired.SurveyedInformation(idx).Matrix().isApprox(J_cyl.Matrix(), 1e-9));
    const bool expect_able =
        o.criterion.SlamAble(PoseInformation::FromMatrix(P_run.inverse()) + J_cyl);
    EXPECT_EQ(repaired.SlamAble(idx), expect_able) << q.transpose();
    (expect_able ? fixed : still_weak)++;
  }
  EXPECT_GT(fixed, 3);       // the landmark helps near it ...
  EXPECT_GT(still_weak, 3);  // ... but not 2 m away
}

TEST(TrajectoryRasterTest, MaxAndMeanAlongThePath) {
  FieldGrid g;
  g.origin = Vec2::Zero();
  g.resolution_m = 0.1;
  g.rows = 10;
  g.cols = 10;
  std::vector<std::pair<Pose2, double>> samples = {
      {Pose2{0.05, 0.05, 0}, 1.0}, {Pose2{0.95, 0.05, 0}, 3.0}, {Pose2{0.05, 0.05, 0}, 5.0}};
  const cv::Mat mx = RasterizeTrajectoryValues(g, samples);
  TrajectoryRasterOptions mean_opt;
  mean_opt.reduce = TrajectoryRasterOptions::Reduce::kMean;
  const cv::Mat mean = RasterizeTrajectoryValues(g, samples, mean_opt);
  int r, c;
  ASSERT_TRUE(g.CellOf(Vec2(0.05, 0.05), &r, &c));
  EXPECT_EQ(r, 9);
  EXPECT_FLOAT_EQ(mx.at<float>(r, c), 5.0f);  // start (1) and return end (5)
  // The mean is over the path's steps: the outward start (1) and the return's
  // last steps (≈ 5).
  EXPECT_GT(mean.at<float>(r, c), 1.5f);
  EXPECT_LT(mean.at<float>(r, c), 4.5f);
  ASSERT_TRUE(g.CellOf(Vec2(0.95, 0.05), &r, &c));
  EXPECT_FLOAT_EQ(mx.at<float>(r, c), 3.0f);
  EXPECT_NEAR(mean.at<float>(r, c), 3.0f, 0.1f);
  EXPECT_TRUE(std::isnan(mx.at<float>(0, 0)));  // never visited
  // Midpoint (0.5 m): outward value 2, return value 4.
  ASSERT_TRUE(g.CellOf(Vec2(0.5, 0.05), &r, &c));
  EXPECT_NEAR(mx.at<float>(r, c), 4.0, 0.25);
  Trajectory traj = {{0.0, Pose2{0.05, 0.05, 0}}, {1.0, Pose2{0.95, 0.05, 0}}};
  EXPECT_THROW(RasterizeTrajectoryValues(g, traj, {1.0}), InputError);
  TrajectoryRasterOptions splat;
  splat.splat_radius_m = 0.15;
  const cv::Mat wide = RasterizeTrajectoryValues(g, traj, {1.0, 1.0}, splat);
  ASSERT_TRUE(g.CellOf(Vec2(0.45, 0.15), &r, &c));
  EXPECT_FLOAT_EQ(wide.at<float>(r, c), 1.0f);
  ASSERT_TRUE(g.CellOf(Vec2(0.45, 0.35), &r, &c));
  EXPECT_TRUE(std::isnan(wide.at<float>(r, c)));
}

}  // namespace
}  // namespace salient
