#include "salient/world/plan_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "salient/io/error.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

using ::testing::HasSubstr;

using testing_support::Box;

// An 8 m × 3 m hall split by the wall x = 4 with a door of `door_m` centred at
// y = 1.5; the route crosses the door from (2, 1.5) to (6, 1.5).
FloorPlan TwoRooms(double door_m) {
  FloorPlan p;
  p.name = "two_rooms";
  p.source_path = "two_rooms.yaml";
  p.walls.push_back({"outline", {{0, 0}, {8, 0}, {8, 3}, {0, 3}, {0, 0}}});
  p.walls.push_back({"divider_south", {{4, 0}, {4, 1.5 - door_m / 2}}});
  p.walls.push_back({"divider_north", {{4, 1.5 + door_m / 2}, {4, 3}}});
  p.route.waypoints = {{2, 1.5}, {6, 1.5}};
  return p;
}

// A 4 m × 3 m room with nothing inside.
FloorPlan EmptyRoom() {
  FloorPlan p;
  p.name = "room";
  p.walls.push_back({"outline", {{0, 0}, {4, 0}, {4, 3}, {0, 3}, {0, 0}}});
  return p;
}

TEST(PolygonProblemTest, HandCases) {
  EXPECT_EQ(PolygonProblem(Box(0, 0, 1, 1)), "");
  Polygon tri;
  tri.vertices = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(PolygonProblem(tri), "");
  Polygon two;
  two.vertices = {{0, 0}, {1, 0}};
  EXPECT_THAT(PolygonProblem(two), HasSubstr("at least 3"));
  Polygon bow;
  bow.vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_THAT(PolygonProblem(bow), HasSubstr("simple polygon"));
  Polygon flat;
  flat.vertices = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_THAT(PolygonProblem(flat), HasSubstr("non-zero area"));
  Polygon closed;
  closed.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 0}};
  EXPECT_THAT(PolygonProblem(closed), HasSubstr("repeats"));
  Polygon nan;
  nan.vertices = {{0, 0}, {1, std::nan("")}, {1, 1}};
  EXPECT_THAT(PolygonProblem(nan), HasSubstr("finite"));
}

TEST(RouteLengthTest, SumsLegs) {
  Route r;
  r.waypoints = {{0, 0}, {3, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(RouteLength(r), 9.0);
  EXPECT_DOUBLE_EQ(RouteLength(Route{}), 0.0);
}

TEST(LegClearanceTest, HandSolvedCases) {
  FloorPlan p = TwoRooms(0.9);
  p.cylinders.push_back({"c", {Vec2(2.0, 2.0), 0.3}});
  p.obstacles.push_back({"box", "table", Box(5.5, 2.0, 6.5, 2.6)});
  std::string what;
  // Leg y = 1 from x 1 to 3: walls 1.0 away (y = 0, x = 0), cylinder 1.0 - 0.3 = 0.7.
  EXPECT_NEAR(LegClearance(p, {1, 1}, {3, 1}, &what), 0.7, 1e-12);
  EXPECT_EQ(what, "cylinder 'c'");
  // Through the door at y = 1.5: jambs at (4, 1.05) and (4, 1.95).
  EXPECT_NEAR(LegClearance(p, {3, 1.5}, {6, 1.5}, &what), 0.45, 1e-12);
  EXPECT_THAT(what, HasSubstr("wall 'divider_"));
  // Crossing the divider wall.
  EXPECT_EQ(LegClearance(p, {2, 0.5}, {6, 0.5}, &what), 0.0);
  EXPECT_EQ(what, "wall 'divider_south'");
  // A point leg at (5, 1.5): the box corner (5.5, 2.0) is 0.5·√2 away.
  EXPECT_NEAR(LegClearance(p, {5.0, 1.5}, {5.0, 1.5}, &what), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(what, "obstacle 'box'");
  // A leg starting inside the box.
  EXPECT_EQ(LegClearance(p, {6.0, 2.3}, {6.0, 1.5}, &what), 0.0);
  EXPECT_EQ(what, "obstacle 'box'");
}

TEST(PlanValidationTest, DoorOf09mIsAccepted) {
  const FloorPlan p = TwoRooms(0.9);
  EXPECT_TRUE(FindPlanProblems(p, {}).empty());
  EXPECT_NO_THROW(ValidatePlan(p, {}));
}

TEST(PlanValidationTest, DoorOfExactlyTheRobotDiameterIsAccepted) {
  EXPECT_TRUE(FindPlanProblems(TwoRooms(0.5), {}).empty());
}

TEST(PlanValidationTest, LegThroughNarrowDoorIsRejected) {
  const FloorPlan p = TwoRooms(0.45);
  const std::vector<PlanProblem> problems = FindPlanProblems(p, {});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "route.waypoints[1]");
  EXPECT_EQ(problems[0].waypoint, 1);
  EXPECT_THAT(problems[0].message, HasSubstr("leg 0->1 [2.000, 1.500] -> [6.000, 1.500] is not "
                                             "drivable: passes 0.225 m from wall 'divider_"));
  EXPECT_THAT(problems[0].message, HasSubstr("< required 0.250 m"));
  try {
    ValidatePlan(p, {}, {12, 13});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 13);
    EXPECT_THAT(e.what(), ::testing::StartsWith("two_rooms.yaml:13: route.waypoints[1]: leg 0->1"));
  }
}

TEST(PlanValidationTest, NarrowDoorDisconnectsTheGrid) {
  PlanValidationOptions o;
  o.check_legs = false;
  const std::vector<PlanProblem> problems = FindPlanProblems(TwoRooms(0.45), o);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].waypoint, 1);
  EXPECT_THAT(problems[0].message, HasSubstr("not reachable from waypoint 0"));
  EXPECT_TRUE(FindPlanProblems(TwoRooms(0.9), o).empty());
}

TEST(PlanValidationTest, RadiusOverrideAndMarginTightenTheCheck) {
  FloorPlan p = TwoRooms(0.9);
  p.overrides.robot_radius_m = 0.5;
  EXPECT_FALSE(FindPlanProblems(p, {}).empty());
  PlanValidationOptions o;
  o.robot_radius_m = 0.25;  // the option beats the plan's override
  EXPECT_TRUE(FindPlanProblems(p, o).empty());
  o.extra_margin_m = 0.3;
  ASSERT_FALSE(FindPlanProblems(p, o).empty());
  EXPECT_THAT(FindPlanProblems(p, o)[0].message, HasSubstr("required 0.550 m"));
}

TEST(PlanValidationTest, WaypointInAWallIsRejectedWithItsIndex) {
  FloorPlan p = TwoRooms(0.9);
  p.route.waypoints = {{2, 1.5}, {4.0, 0.5}, {6, 1.5}};
  const std::vector<PlanProblem> problems = FindPlanProblems(p, {});
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].key, "route.waypoints[1]");
  EXPECT_EQ(problems[0].waypoint, 1);
  EXPECT_THAT(problems[0].message, HasSubstr("inside or on wall 'divider_south'"));
}

TEST(PlanValidationTest, WaypointTooCloseOrInsideObstacleIsRejected) {
  FloorPlan p = TwoRooms(0.9);
  p.obstacles.push_back({"crate", "box", Box(1.0, 1.0, 1.6, 1.6)});
  p.route.waypoints = {{2, 1.5}, {1.3, 1.3}, {6, 1.5}};
  std::vector<PlanProblem> problems = FindPlanProblems(p, {});
  ASSERT_FALSE(problems.empty());
  EXPECT_THAT(problems[0].message, HasSubstr("inside or on obstacle 'crate'"));
  p.route.waypoints = {{2, 1.5}, {6, 0.2}};
  problems = FindPlanProblems(p, {});
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].waypoint, 1);
  EXPECT_THAT(problems[0].message, HasSubstr("clearance 0.200 m to wall 'outline'"));
}

TEST(PlanValidationTest, KeepOutZonesBlockTheRobotDisc) {
  FloorPlan p = TwoRooms(0.9);
  // Zone 0.3 m below the route: fine for r = 0.25.
  p.keep_out.push_back({"rug", Box(5.0, 0.5, 6.0, 1.2)});
  EXPECT_TRUE(FindPlanProblems(p, {}).empty());
  // Zone 0.2 m below the route: the disc would touch it.
  p.keep_out[0].polygon = Box(5.0, 0.5, 6.0, 1.3);
  std::vector<PlanProblem> problems = FindPlanProblems(p, {});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_THAT(problems[0].message, HasSubstr("touches keep-out zone 'rug'"));
  // Waypoint inside a zone.
  p.keep_out[0].polygon = Box(5.5, 1.0, 6.5, 2.0);
  problems = FindPlanProblems(p, {});
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].key, "route.waypoints[1]");
  EXPECT_THAT(problems[0].message, HasSubstr("is not drivable: the robot disc touches"));
}

TEST(PlanValidationTest, ShapeProblemsAreReported) {
  FloorPlan p = TwoRooms(0.9);
  Obstacle o;
  o.name = "flat";
  o.polygon.vertices = {{1, 1}, {2, 1}};
  p.obstacles.push_back(o);
  p.cylinders.push_back({"c", {Vec2(1, 2), 0.0}});
  p.route.speed_mps = -1.0;
  const std::vector<PlanProblem> problems = FindPlanProblems(p, {});
  std::vector<std::string> keys;
  for (const PlanProblem& q : problems) keys.push_back(q.key);
  EXPECT_THAT(keys,
              ::testing::ElementsAre("obstacles[0].polygon", "cylinders[0].radius", "route.speed"));
  EXPECT_EQ(FindPlanProblems(FloorPlan{}, {})[0].key, "walls");
}

TEST(PlanValidationTest, RouteCheckCanBeSkipped) {
  FloorPlan p = TwoRooms(0.45);
  PlanValidationOptions o;
  o.check_route = false;
  EXPECT_TRUE(FindPlanProblems(p, o).empty());
}

TEST(DriveabilityGridTest, FrameAndCellIndexing) {
  const DriveabilityGrid g(EmptyRoom());
  EXPECT_EQ(g.resolution_m(), 0.05);
  EXPECT_EQ(g.robot_radius_m(), 0.25);
  EXPECT_NEAR((g.origin() - Vec2(-0.5, -0.5)).norm(), 0.0, 1e-12);
  EXPECT_GE(g.cols() * g.resolution_m(), 5.0 - 1e-9);
  EXPECT_GE(g.rows() * g.resolution_m(), 4.0 - 1e-9);
  EXPECT_NEAR((g.CellCenter(0, 0) - Vec2(-0.475, -0.475)).norm(), 0.0, 1e-12);
  int r0, c0, r1, c1;
  ASSERT_TRUE(g.CellOf({1.0, 1.0}, &r0, &c0));
  ASSERT_TRUE(g.CellOf({1.0, 2.0}, &r1, &c1));
  EXPECT_EQ(c0, c1);
  EXPECT_EQ(r1 - r0, 20);  // rows grow with +y
  int r, c;
  ASSERT_TRUE(g.CellOf(g.CellCenter(37, 55), &r, &c));
  EXPECT_EQ(r, 37);
  EXPECT_EQ(c, 55);
  EXPECT_FALSE(g.CellOf({-1.0, 1.0}, &r, &c));
  EXPECT_EQ(g.clearance().type(), CV_32F);
  EXPECT_EQ(g.drivable().rows, g.rows());
}

TEST(DriveabilityGridTest, ClearanceMatchesDistanceToWalls) {
  const DriveabilityGrid g(EmptyRoom());
  double worst_exact = 0.0, worst_far = 0.0;
  int far_cells = 0;
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) {
      const Vec2 p = g.CellCenter(r, c);
      if (p.x() <= 0 || p.x() >= 4 || p.y() <= 0 || p.y() >= 3) continue;
      const double truth = std::min({p.x(), 4 - p.x(), p.y(), 3 - p.y()});
      const double err = std::abs(g.ClearanceAt(p) - truth);
      if (truth <= 1.0) {
        worst_exact = std::max(worst_exact, err);
      } else {
        worst_far = std::max(worst_far, err);
        ++far_cells;
      }
      EXPECT_EQ(g.Drivable(p), truth >= 0.25) << p.transpose();
    }
  }
  EXPECT_LT(worst_exact, 1e-5);  // float storage
  EXPECT_GT(far_cells, 100);
  EXPECT_LE(worst_far, 0.05);  // distance-transform region: within one cell
  EXPECT_EQ(g.ClearanceAt({10.0, 10.0}), 0.0);
  EXPECT_FALSE(g.Drivable({10.0, 10.0}));
  EXPECT_EQ(g.ComponentAt({10.0, 10.0}), 0);
}

TEST(DriveabilityGridTest, SolidsCylindersAndKeepOut) {
  FloorPlan p = EmptyRoom();
  p.obstacles.push_back({"table", "table", Box(1.0, 1.0, 2.0, 1.5)});
  p.cylinders.push_back({"c", {Vec2(3.0, 2.0), 0.2}});
  p.keep_out.push_back({"rug", Box(0.6, 2.2, 1.0, 2.6)});
  const DriveabilityGrid g(p);
  EXPECT_EQ(g.ClearanceAt({1.5, 1.25}), 0.0);
  EXPECT_FALSE(g.Drivable({1.5, 1.25}));
  EXPECT_EQ(g.ClearanceAt({3.0, 2.0}), 0.0);
  const Vec2 q = g.CellCenter(0, 0) + Vec2(3.8, 2.5);  // a cell centre right of the cylinder
  EXPECT_NEAR(g.ClearanceAt(q), std::min((q - Vec2(3, 2)).norm() - 0.2, 4.0 - q.x()), 1e-5);
  EXPECT_TRUE(g.InKeepOut({0.8, 2.4}));
  EXPECT_TRUE(g.InKeepOut({1.2, 2.4}));   // within 0.25 of the zone
  EXPECT_FALSE(g.InKeepOut({1.4, 2.4}));  // 0.4 away
  EXPECT_FALSE(g.Drivable({1.2, 2.4}));
  EXPECT_TRUE(g.Drivable({1.4, 2.4}));
}

TEST(DriveabilityGridTest, ComponentsFollowDoors) {
  const DriveabilityGrid open(TwoRooms(0.9));
  EXPECT_GT(open.ComponentAt({2, 1.5}), 0);
  EXPECT_EQ(open.ComponentAt({2, 1.5}), open.ComponentAt({6, 1.5}));
  // Outside the outline is free space too, but not reachable.
  EXPECT_TRUE(open.Drivable({-0.3, 1.5}));
  EXPECT_NE(open.ComponentNear({-0.3, 1.5}), open.ComponentAt({2, 1.5}));
  // Drivable area of both rooms: 2 × (4 − 0.5) × (3 − 0.5) plus the doorway (≈ 0.3 m²).
  EXPECT_GT(open.ComponentAreaM2({2, 1.5}), 17.5);
  EXPECT_LT(open.ComponentAreaM2({2, 1.5}), 18.1);

  const DriveabilityGrid closed(TwoRooms(0.45));
  EXPECT_GT(closed.ComponentAt({2, 1.5}), 0);
  EXPECT_GT(closed.ComponentAt({6, 1.5}), 0);
  EXPECT_NE(closed.ComponentAt({2, 1.5}), closed.ComponentAt({6, 1.5}));
  EXPECT_NEAR(closed.ComponentAreaM2({2, 1.5}), 8.75, 0.3);
}

}  // namespace
}  // namespace salient
