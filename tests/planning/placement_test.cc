#include "salient/planning/placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "salient/io/error.h"
#include "salient/planning/verification.h"
#include "salient/sim/random.h"
#include "salient/world/plan_validation.h"
#include "salient/world/scene.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

FloorPlan Room(double w, double h) { return testing_support::RectangularRoom(w, h, 1.0); }

PointLandmark Point(const Vec2& p, double sigma = 0.02) {
  PointLandmark l;
  l.position = p;
  l.covariance = sigma * sigma * Mat2::Identity();
  return l;
}

ObservabilityOptions FieldOptions(double res, double max_range) {
  ObservabilityOptions o;
  o.resolution_m = res;
  o.padding_m = 0.2;
  o.max_range_m = max_range;
  return o;
}

double MinLegDistance(const FloorPlan& plan, const Vec2& q) {
  double d = 1e9;
  const auto& w = plan.route.waypoints;
  for (size_t i = 0; i + 1 < w.size(); ++i) d = std::min(d, DistanceToSegment(q, {w[i], w[i + 1]}));
  return d;
}

TEST(PlacementTest, RejectsRadiusOutsideFpaCircleRange) {
  const FloorPlan plan = Room(3, 3);
  const Scene scene(plan);
  const ObservabilityField field(scene, LandmarkMap{}, FieldOptions(0.1, 2.0));
  PlacementOptions o;
  o.cylinder_radius_m = 0.3;  // = p_max: outside the open interval
  EXPECT_THROW(PlacementOptimizer(scene, field, o), InputError);
  o.cylinder_radius_m = 0.03;
  EXPECT_THROW(PlacementOptimizer(scene, field, o), InputError);
  o.cylinder_radius_m = 0.1;
  EXPECT_NO_THROW(PlacementOptimizer(scene, field, o));
}

TEST(PlacementTest, CandidatesRespectClearanceKeepOutSpacingAndRoute) {
  FloorPlan plan = Room(5, 4);
  Obstacle table;
  table.name = "table";
  table.polygon.vertices = {{2.0, 2.0}, {3.0, 2.0}, {3.0, 2.8}, {2.0, 2.8}};
  plan.obstacles.push_back(table);
  KeepOutZone stove;
  stove.name = "stove";
  stove.polygon.vertices = {{4.0, 0.0}, {5.0, 0.0}, {5.0, 1.0}, {4.0, 1.0}};
  plan.keep_out.push_back(stove);
  plan.route.waypoints = {{0.6, 0.6}, {3.5, 0.6}, {3.5, 3.4}};
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point({2.0, 2.0}));  // a table corner
  const ObservabilityField field(scene, map, FieldOptions(0.1, 3.0));
  PlacementOptions o;
  o.candidate_stride_m = 0.2;
  o.candidate_visibility_rays = 180;
  const PlacementOptimizer opt(scene, field, o);
  ASSERT_GT(opt.candidates().size(), 50u);
  const double block = o.cylinder_radius_m + plan.RobotRadius();
  for (const PlacementCandidate& c : opt.candidates()) {
    const Vec2 q = c.position;
    EXPECT_GE(scene.Clearance(q), o.cylinder_radius_m + o.clearance_gap_m) << q.transpose();
    EXPECT_FALSE(scene.InsideSolid(q));
    EXPECT_FALSE(stove.polygon.Contains(q));
    for (const Segment& e : stove.polygon.Edges()) {
      EXPECT_GE(DistanceToSegment(q, e), o.cylinder_radius_m + o.clearance_gap_m);
    }
    EXPECT_GE((q - Vec2(2.0, 2.0)).norm(), o.min_spacing_m);
    EXPECT_GE(MinLegDistance(plan, q), block);
    EXPECT_GT(q.x(), 0.0);  // inside the building
    EXPECT_LT(q.x(), 5.0);
    EXPECT_GT(q.y(), 0.0);
    EXPECT_LT(q.y(), 4.0);
  }
  // The chosen placement keeps the route drivable and connected.
  const PlacementResult r = opt.Optimize(4);
  ASSERT_EQ(r.positions.size(), 4u);
  EXPECT_EQ(opt.CheckSet(r.candidates), "");
  std::vector<Circle> placed;
  for (const Vec2& p : r.positions) placed.push_back({p, o.cylinder_radius_m});
  const FloorPlan with = WithCylinders(plan, placed);
  ASSERT_EQ(with.cylinders.size(), 4u);
  EXPECT_TRUE(FindPlanProblems(with, PlanValidationOptions{}).empty());
  for (size_t i = 0; i < r.positions.size(); ++i) {
    for (size_t j = i + 1; j < r.positions.size(); ++j) {
      EXPECT_GE((r.positions[i] - r.positions[j]).norm(), o.min_spacing_m);
    }
  }
}

// Two rooms joined by a door in a partition at x = 3; the route stays in the
// left room, the right room is part of the operating area through the door.
FloorPlan TwoRooms(double door_lo, double door_hi) {
  FloorPlan plan = Room(6, 3);
  plan.walls.push_back({"partition_a", {{3.0, 0.0}, {3.0, door_lo}}});
  plan.walls.push_back({"partition_b", {{3.0, door_hi}, {3.0, 3.0}}});
  return plan;
}

TEST(PlacementTest, CylinderThatWouldCloseTheDoorIsRejected) {
  // A 1.1 m door leaves a 0.6 m band for the robot centre; a cylinder blocks
  // robot centres within 0.35 m of it: near the door's middle it cuts the
  // right room off, near its jambs it leaves a passage. The oracle is the
  // world's own DriveabilityGrid on the plan with the cylinder added.
  const FloorPlan plan = TwoRooms(1.0, 2.1);
  const Scene scene(plan);
  const ObservabilityField field(scene, LandmarkMap{}, FieldOptions(0.05, 2.0));
  PlacementOptions o;
  o.candidate_stride_m = 0.1;
  o.candidate_visibility_rays = 64;  // visibility plays no part here
  const PlacementOptimizer opt(scene, field, o);
  ASSERT_FALSE(opt.candidates().empty());
  auto right_room_reachable = [&](const Vec2& q) {
    const FloorPlan with = WithCylinders(plan, {{q, o.cylinder_radius_m}});
    const FieldGrid g = PlanFieldGrid(with, 0.05, 0.2);
    const cv::Mat area = OperatingArea(with, g, with.RobotRadius());
    int r, c;
    return g.CellOf(Vec2(4.5, 1.5), &r, &c) && area.at<uint8_t>(r, c) != 0;
  };
  // The candidate lattice (pitch 0.1 m) through one candidate.
  const Vec2 any = opt.candidates().front().position;
  const double x0 = any.x() - 0.1 * std::round((any.x() - 2.95) / 0.1);
  const double y0 = any.y() - 0.1 * std::round((any.y() - 1.0) / 0.1);
  int accepted = 0, rejected = 0;
  for (double x = x0; x <= 3.1; x += 0.1) {
    for (double y = y0; y < 2.1; y += 0.1) {
      const Vec2 q(x, y);
      if (scene.Clearance(q) < o.cylinder_radius_m + o.clearance_gap_m) continue;
      bool is_candidate = false;
      for (const PlacementCandidate& c : opt.candidates()) {
        if ((c.position - q).norm() < 1e-6) is_candidate = true;
      }
      EXPECT_EQ(is_candidate, right_room_reachable(q)) << q.transpose();
      (is_candidate ? accepted : rejected) += 1;
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
  // A 2 m door leaves 1.5 m: a cylinder in its middle is fine.
  const FloorPlan wide = TwoRooms(0.5, 2.5);
  const Scene wide_scene(wide);
  const ObservabilityField wide_field(wide_scene, LandmarkMap{}, FieldOptions(0.05, 2.0));
  const PlacementOptimizer wide_opt(wide_scene, wide_field, o);
  int middle = 0;
  for (const PlacementCandidate& c : wide_opt.candidates()) {
    if ((c.position - Vec2(3.0, 1.5)).norm() < 0.1) ++middle;
  }
  EXPECT_GT(middle, 0);
}

struct Instance {
  FloorPlan plan;
  LandmarkMap map;
};

// A 3 m × 3 m room, sometimes with a box, and 1–3 random wall landmarks.
Instance RandomInstance(uint64_t seed) {
  Rng rng(seed);
  Instance in;
  in.plan = Room(3.0, 3.0);
  in.plan.route.waypoints = {{0.5, 0.5}, {0.7, 0.5}};
  if (rng.Bernoulli(0.5)) {
    const Vec2 c(rng.Uniform(1.4, 2.2), rng.Uniform(1.4, 2.2));
    Obstacle box;
    box.name = "box";
    box.polygon.vertices = {c + Vec2(-0.2, -0.2), c + Vec2(0.2, -0.2), c + Vec2(0.2, 0.2),
                            c + Vec2(-0.2, 0.2)};
    in.plan.obstacles.push_back(box);
  }
  const int n = 1 + static_cast<int>(rng.Uniform() * 3.0);
  for (int i = 0; i < n; ++i) {
    const double t = rng.Uniform(0.0, 3.0);
    const int side = static_cast<int>(rng.Uniform() * 4.0);
    const Vec2 p = side == 0   ? Vec2(t, 0.0)
                   : side == 1 ? Vec2(3.0, t)
                   : side == 2 ? Vec2(t, 3.0)
                               : Vec2(0.0, t);
    in.map.points.push_back(Point(p, 0.03));
  }
  return in;
}

TEST(PlacementTest, GreedyWithSwapsIsWithinTwoPercentOfExhaustive) {
  PlacementOptions o;
  o.candidate_stride_m = 0.4;
  o.min_spacing_m = 0.8;
  int interesting = 0;
  double worst_ratio = 1.0;
  for (uint64_t seed = 1; seed <= 24; ++seed) {
    const Instance in = RandomInstance(seed);
    const Scene scene(in.plan);
    const ObservabilityField field(scene, in.map, FieldOptions(0.1, 1.8));
    const PlacementOptimizer opt(scene, field, o);
    ASSERT_GE(opt.candidates().size(), 6u) << "seed " << seed;
    if (opt.Baseline().slam_able_fraction < 0.9) ++interesting;
    for (int k = 1; k <= 3; ++k) {
      const PlacementResult greedy = opt.Optimize(k);
      const PlacementResult best = opt.Exhaustive(k);
      EXPECT_EQ(opt.CheckSet(greedy.candidates), "");
      EXPECT_EQ(opt.CheckSet(best.candidates), "");
      EXPECT_LE(best.candidates.size(), static_cast<size_t>(k));
      // The oracle is never beaten...
      EXPECT_GE(best.after.slam_able_cells, greedy.after.slam_able_cells)
          << "seed " << seed << " k " << k;
      if (best.after.slam_able_cells == greedy.after.slam_able_cells) {
        EXPECT_GE(best.after.total_information, greedy.after.total_information - 1e-9)
            << "seed " << seed << " k " << k;
      }
      // ...and greedy + swaps comes within 2 % of it.
      EXPECT_GE(greedy.after.slam_able_fraction, 0.98 * best.after.slam_able_fraction)
          << "seed " << seed << " k " << k;
      EXPECT_FALSE(greedy.after < greedy.before);
      if (best.after.slam_able_fraction > 0.0) {
        worst_ratio =
            std::min(worst_ratio, greedy.after.slam_able_fraction / best.after.slam_able_fraction);
      }
    }
  }
  EXPECT_GE(interesting, 20);
  RecordProperty("worst_ratio", std::to_string(worst_ratio));
}

TEST(PlacementTest, DeterministicAndSeededBaselines) {
  const Instance in = RandomInstance(7);
  const Scene scene(in.plan);
  const ObservabilityField field(scene, in.map, FieldOptions(0.1, 1.8));
  PlacementOptions o;
  o.candidate_stride_m = 0.2;
  o.min_spacing_m = 0.8;
  const PlacementOptimizer a(scene, field, o);
  const PlacementOptimizer b(scene, field, o);
  const PlacementResult ra = a.Optimize(3);
  const PlacementResult rb = b.Optimize(3);
  EXPECT_EQ(ra.candidates, rb.candidates);
  EXPECT_EQ(ra.after.slam_able_cells, rb.after.slam_able_cells);
  EXPECT_EQ(ra.after.total_information, rb.after.total_information);
  const PlacementResult x1 = a.RandomPlacement(3, 42);
  const PlacementResult x2 = a.RandomPlacement(3, 42);
  EXPECT_EQ(x1.candidates, x2.candidates);
  EXPECT_EQ(a.CheckSet(x1.candidates), "");
  bool differs = false;
  for (uint64_t s = 43; s < 53 && !differs; ++s) {
    differs = a.RandomPlacement(3, s).candidates != x1.candidates;
  }
  EXPECT_TRUE(differs);
  // Greedy beats (or ties) the random baseline.
  EXPECT_FALSE(ra.after < x1.after);
}

TEST(PlacementTest, WeakAreaCentroidBaselineSnapsToValidCandidates) {
  const FloorPlan plan = Room(8.0, 2.0);
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point({3.5, 0.0}));
  map.points.push_back(Point({4.5, 2.0}));
  const ObservabilityField field(scene, map, FieldOptions(0.1, 2.0));
  const WeakAreaMap weak = FindWeakAreas(field);
  ASSERT_GE(weak.areas.size(), 1u);
  PlacementOptions o;
  const PlacementOptimizer opt(scene, field, o);
  const PlacementResult r = opt.WeakAreaCentroids(weak.areas);
  EXPECT_EQ(r.method, "weak_area_centroids");
  ASSERT_GE(r.positions.size(), 1u);
  EXPECT_LE(r.positions.size(), weak.areas.size());
  EXPECT_EQ(opt.CheckSet(r.candidates), "");
  // The snapped cylinder is the valid candidate nearest the first centroid.
  double nearest = 1e9;
  for (const PlacementCandidate& c : opt.candidates()) {
    nearest = std::min(nearest, (c.position - weak.areas[0].centroid).norm());
  }
  EXPECT_NEAR((r.positions[0] - weak.areas[0].centroid).norm(), nearest, 1e-12);
  EXPECT_EQ(opt.WeakAreaCentroids(weak.areas, 1).positions.size(), 1u);
}

TEST(PlacementTest, TargetFractionFindsTheSmallestK) {
  const FloorPlan plan = Room(8.0, 3.0);
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point({4.0, 0.0}));
  const ObservabilityField field(scene, map, FieldOptions(0.1, 2.5));
  PlacementOptions o;
  o.candidate_stride_m = 0.3;
  const PlacementOptimizer opt(scene, field, o);
  ASSERT_LT(opt.Baseline().slam_able_fraction, 0.2);
  const double target = 0.8;
  const PlacementResult r = opt.OptimizeForFraction(target);
  ASSERT_TRUE(r.target_reached);
  const int k = static_cast<int>(r.candidates.size());
  EXPECT_GE(r.after.slam_able_fraction, target);
  ASSERT_GE(k, 2);
  EXPECT_LT(opt.Optimize(k - 1).after.slam_able_fraction, target);
  EXPECT_EQ(opt.CheckSet(r.candidates), "");
  // An unreachable target reports failure with the largest placement tried.
  PlacementOptions small = o;
  small.max_k = 1;
  const PlacementOptimizer one(scene, field, small);
  EXPECT_FALSE(one.OptimizeForFraction(0.99).target_reached);
}

// The room is SLAM-able by prediction everywhere; the run was uncertain only
// along its west half (x < 3). The optimizer's objective equals a field
// recomputed with the chosen cylinder as a surveyed landmark, and the one
// cylinder it places repairs run-weak cells, so it stands in the west.
TEST(PlacementTest, RunWeakCellsDrawTheCylinderAndMatchTheRecomputedField) {
  const FloorPlan plan = Room(8.0, 3.0);
  const Scene scene(plan);
  LandmarkMap map;
  for (const Vec2& p : {Vec2(1.0, 0.6), Vec2(4.0, 2.4), Vec2(7.0, 0.6)})
    map.points.push_back(Point(p));
  ObservabilityOptions fo = FieldOptions(0.1, 8.0);
  fo.run_radius_m = 0.4;
  std::vector<RunPoseSample> run;
  for (double x = 0.5; x <= 7.5 + 1e-9; x += 0.25) {
    const double s = x < 3.0 ? 0.3 : 0.01;
    run.push_back({Pose2{x, 1.5, 0.0}, Eigen::Vector3d(s * s, s * s, 0.03 * 0.03).asDiagonal()});
  }
  const ObservabilityField field(scene, map, fo, run);
  PlacementOptions o;
  o.candidate_stride_m = 0.3;
  o.min_spacing_m = 0.5;
  const PlacementOptimizer opt(scene, field, o);
  const PlacementResult r = opt.Optimize(1);
  ASSERT_EQ(r.positions.size(), 1u);
  EXPECT_GT(r.after.slam_able_cells, r.before.slam_able_cells);
  EXPECT_LT(r.positions[0].x(), 3.5);
  LandmarkMap with = map;
  PointLandmark cyl = Point(r.positions[0], o.prior_sigma_m);
  cyl.surveyed = true;
  with.points.push_back(cyl);
  const ObservabilityField after(scene, with, field.grid(), field.operating_area(), fo, run);
  EXPECT_NEAR(after.SlamAbleFraction(), r.after.slam_able_fraction, 1e-12);
  EXPECT_NEAR(field.SlamAbleFraction(), r.before.slam_able_fraction, 1e-12);

  // Unknown cylinders cannot repair where the run was blind: every cell is
  // SLAM-able by prediction, so no placement gains a cell.
  PlacementOptions unknown = o;
  unknown.surveyed_cylinders = false;
  const PlacementOptimizer blind(scene, field, unknown);
  const PlacementResult u = blind.Optimize(1);
  EXPECT_EQ(u.after.slam_able_cells, u.before.slam_able_cells);
  EXPECT_EQ(blind.Evaluate(r.candidates).slam_able_cells, r.before.slam_able_cells);
}

}  // namespace
}  // namespace salient
