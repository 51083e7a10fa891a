#include "salient/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <variant>

#include "salient/geometry/angles.h"
#include "salient/io/error.h"
#include "salient/world/plan_io.h"
#include "salient/world/plan_validation.h"
#include "salient/world/scene.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

using testing_support::Box;

// Two rooms (8 m × 6 m, a dividing wall with a 2.5 m door), a table, a
// bookshelf and a cylinder; the route keeps ≥ 0.45 m clearance on its legs.
FloorPlan TwoRooms() {
  FloorPlan p;
  p.name = "two_rooms";
  p.walls.push_back({"outline", {{0, 0}, {8, 0}, {8, 6}, {0, 6}, {0, 0}}});
  p.walls.push_back({"divider", {{4, 0}, {4, 3.5}}});
  p.obstacles.push_back({"table", "table", Box(1.2, 1.2, 2.6, 2.2)});
  p.obstacles.push_back({"shelf", "bookshelf", Box(6.8, 4.2, 7.6, 5.6)});
  p.cylinders.push_back({"pillar", Circle{{6.0, 1.5}, 0.15}});
  p.keep_out.push_back({"rug", Box(6.0, 3.75, 6.5, 4.6)});
  p.route.speed_mps = 0.2;
  p.route.waypoints = {{0.8, 0.7}, {3.3, 0.7}, {3.3, 4.6}, {4.8, 4.6}, {4.8, 0.7},
                       {4.8, 2.2}, {7.2, 2.2}, {7.2, 3.2}, {5.5, 3.2}, {5.5, 5.2},
                       {1.0, 5.2}, {0.7, 3.0}, {0.8, 1.0}};
  return p;
}

template <typename T>
std::vector<T> Records(const ExplorationLog& log) {
  std::vector<T> out;
  for (const LogRecord& r : log.records) {
    if (const T* x = std::get_if<T>(&r)) out.push_back(*x);
  }
  return out;
}

void ExpectNoCollisionAndAllWaypoints(const FloorPlan& plan, const ExplorationLog& log,
                                      const SimulationStats& stats) {
  EXPECT_TRUE(stats.route_completed);
  ASSERT_EQ(stats.waypoint_reached_time_s.size(), plan.route.waypoints.size());
  for (size_t i = 0; i < stats.waypoint_reached_time_s.size(); ++i) {
    EXPECT_GE(stats.waypoint_reached_time_s[i], 0.0) << "waypoint " << i << " never reached";
  }
  // Collision check on the logged true path, independent of the stats.
  const Scene scene(plan);
  const double radius = plan.RobotRadius();
  double min_clearance = 1e9;
  for (const TruthRecord& t : Records<TruthRecord>(log)) {
    const Vec2 p = t.pose.translation();
    EXPECT_FALSE(scene.InsideSolid(p)) << "t " << t.t;
    min_clearance = std::min(min_clearance, scene.Clearance(p));
    // The robot disc never touches a keep-out zone.
    for (const KeepOutZone& k : plan.keep_out) {
      EXPECT_FALSE(k.polygon.Contains(p)) << k.name << " t " << t.t;
      for (const Segment& e : k.polygon.Edges()) {
        ASSERT_GE(DistanceToSegment(p, e), radius) << k.name << " t " << t.t;
      }
    }
  }
  EXPECT_GE(min_clearance, radius);
  EXPECT_NEAR(stats.min_clearance_m, min_clearance, 1e-12);
}

TEST(SimulatorTest, FollowsTheRouteWithoutCollision) {
  const FloorPlan plan = TwoRooms();
  for (const PlanProblem& p : FindPlanProblems(plan, PlanValidationOptions{})) {
    ADD_FAILURE() << "test plan invalid: " << p.key << ": " << p.message;
  }
  SimulationStats stats;
  const ExplorationLog log = Simulator(Simulator::Options{}).Run(plan, &stats);
  ExpectNoCollisionAndAllWaypoints(plan, log, stats);
}

TEST(SimulatorTest, LogLayoutRatesAndHeader) {
  const FloorPlan plan = TwoRooms();
  SimulationStats stats;
  const ExplorationLog log = Simulator(Simulator::Options{}).Run(plan, &stats);
  const Pose2 start = RouteFollower::StartPose(plan.route);
  ASSERT_TRUE(log.header.start_in_plan.has_value());
  EXPECT_EQ(log.header.start_in_plan->x, start.x);
  EXPECT_EQ(log.header.start_in_plan->theta, start.theta);
  EXPECT_EQ(log.header.ring.size(), 16);
  EXPECT_EQ(log.header.ring.NumActive(), 12);

  const auto odom = Records<OdometryPoseRecord>(log);
  const auto truth = Records<TruthRecord>(log);
  const auto sonar = Records<SonarScanRecord>(log);
  ASSERT_GT(odom.size(), 100u);
  ASSERT_EQ(odom.size(), truth.size());
  EXPECT_EQ(odom[0].t, 0.0);
  EXPECT_EQ(odom[0].pose.x, 0.0);
  EXPECT_EQ(odom[0].pose.theta, 0.0);
  EXPECT_EQ(truth[0].pose.x, start.x);
  // 10 Hz odometry and truth, 1 Hz sonar (the final sample may be off-grid).
  for (size_t i = 1; i + 1 < odom.size(); ++i) {
    EXPECT_NEAR(odom[i].t - odom[i - 1].t, 0.1, 1e-9);
    EXPECT_EQ(odom[i].t, truth[i].t);
  }
  for (size_t i = 1; i < sonar.size(); ++i) EXPECT_NEAR(sonar[i].t - sonar[i - 1].t, 1.0, 1e-9);
  EXPECT_NEAR(static_cast<double>(sonar.size()), std::floor(stats.duration_s) + 1, 0.5);
  // All 16 sonars declared; the 4 inactive ones never echo; the active ones do.
  int echoes = 0;
  for (const SonarScanRecord& s : sonar) {
    ASSERT_EQ(s.ranges_m.size(), 16u);
    for (int id : {3, 4, 11, 12}) EXPECT_EQ(s.ranges_m[id], kNoEcho);
    for (double r : s.ranges_m) {
      if (IsEcho(r)) {
        ++echoes;
        EXPECT_LE(r, log.header.ring.max_range_m);
      }
    }
  }
  EXPECT_EQ(echoes, stats.num_echoes);
  EXPECT_GT(echoes, static_cast<int>(sonar.size()) * 3);
  // Records are in time order.
  for (size_t i = 1; i < log.records.size(); ++i) {
    EXPECT_LE(RecordTime(log.records[i - 1]), RecordTime(log.records[i]));
  }
}

TEST(SimulatorTest, PerfectOdometryMapsOntoTheTruth) {
  // With zero odometry error, start_in_plan ∘ odom is the true pose: checks
  // the frames of both records.
  Simulator::Options o;
  o.odom_error_scale = 0.0;
  const ExplorationLog log = Simulator(o).Run(TwoRooms());
  const auto odom = Records<OdometryPoseRecord>(log);
  const auto truth = Records<TruthRecord>(log);
  for (size_t i = 0; i < odom.size(); ++i) {
    const Pose2 p = Compose(*log.header.start_in_plan, odom[i].pose);
    ASSERT_NEAR(p.x, truth[i].pose.x, 1e-9);
    ASSERT_NEAR(p.y, truth[i].pose.y, 1e-9);
    ASSERT_NEAR(AngleDiff(p.theta, truth[i].pose.theta), 0.0, 1e-9);
  }
}

TEST(SimulatorTest, OdometryDriftsWithErrors) {
  SimulationStats stats;
  Simulator::Options o;
  o.odom_error_scale = 3.0;
  Simulator(o).Run(TwoRooms(), &stats);
  // ~60 m of path: a few centimetres at least, far less than the room.
  EXPECT_GT(stats.odom_endpoint_error_m, 0.02);
  EXPECT_LT(stats.odom_endpoint_error_m, 2.0);
}

TEST(SimulatorTest, SameSeedSameBytesDifferentSeedDifferentBytes) {
  Simulator::Options o;
  o.seed = 42;
  const std::string a = FormatExplorationLog(Simulator(o).Run(TwoRooms()));
  const std::string b = FormatExplorationLog(Simulator(o).Run(TwoRooms()));
  EXPECT_EQ(a, b);
  o.seed = 43;
  const std::string c = FormatExplorationLog(Simulator(o).Run(TwoRooms()));
  EXPECT_NE(a, c);
}

TEST(SimulatorTest, AddingACylinderKeepsTruthAndOdometryNoise) {
  // Paired seeds: a cylinder off the route changes sonar only.
  FloorPlan with = TwoRooms();
  with.cylinders.push_back({"added", Circle{{2.0, 3.5}, 0.1}});
  Simulator::Options o;
  o.seed = 9;
  const ExplorationLog a = Simulator(o).Run(TwoRooms());
  const ExplorationLog b = Simulator(o).Run(with);
  const auto oa = Records<OdometryPoseRecord>(a), ob = Records<OdometryPoseRecord>(b);
  const auto ta = Records<TruthRecord>(a), tb = Records<TruthRecord>(b);
  ASSERT_EQ(oa.size(), ob.size());
  for (size_t i = 0; i < oa.size(); ++i) {
    ASSERT_EQ(oa[i].pose.x, ob[i].pose.x);
    ASSERT_EQ(oa[i].pose.theta, ob[i].pose.theta);
    ASSERT_EQ(ta[i].pose.y, tb[i].pose.y);
  }
  const auto sa = Records<SonarScanRecord>(a), sb = Records<SonarScanRecord>(b);
  ASSERT_EQ(sa.size(), sb.size());
  int changed_scans = 0, same_scans = 0;
  for (size_t i = 0; i < sa.size(); ++i) {
    (sa[i].ranges_m == sb[i].ranges_m ? same_scans : changed_scans)++;
  }
  EXPECT_GT(changed_scans, 0);  // the cylinder is seen
  EXPECT_GT(same_scans, 0);     // scans that cannot see it keep their noise
}

TEST(SimulatorTest, OverridesDurationActiveSonarsAndNoise) {
  Simulator::Options o;
  o.duration_s = 30.0;
  o.active_sonars = std::vector<int>{0, 7};
  o.sonar_noise_scale = 0.0;
  SimulationStats stats;
  const ExplorationLog log = Simulator(o).Run(TwoRooms(), &stats);
  EXPECT_NEAR(stats.duration_s, 30.0, 1e-9);
  EXPECT_FALSE(stats.route_completed);
  EXPECT_EQ(log.header.ring.NumActive(), 2);
  EXPECT_EQ(log.header.ring.range_sigma_base_m, 0.0);
  for (const SonarScanRecord& s : Records<SonarScanRecord>(log)) {
    for (int id = 0; id < 16; ++id) {
      if (id != 0 && id != 7) {
        EXPECT_EQ(s.ranges_m[id], kNoEcho);
      }
    }
  }
  o.active_sonars = std::vector<int>{16};
  EXPECT_THROW(Simulator(o).Run(TwoRooms()), InputError);
}

TEST(SimulatorTest, HomeRunReachesEveryWaypointWithoutCollision) {
  const std::string path = std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const FloorPlan plan = LoadPlanYaml(path);
  Simulator::Options o;
  o.seed = 1;
  SimulationStats stats;
  const ExplorationLog log = Simulator(o).Run(plan, &stats);
  ExpectNoCollisionAndAllWaypoints(plan, log, stats);
  // The paper's exploration took 25 min; the odometry drifts visibly (Fig. 10)
  // but stays inside the home.
  EXPECT_GT(stats.duration_s, 15 * 60.0);
  EXPECT_LT(stats.duration_s, 35 * 60.0);
  EXPECT_GT(stats.odom_endpoint_error_m, 0.2);
  EXPECT_LT(stats.odom_endpoint_error_m, 3.0);
}

}  // namespace
}  // namespace salient
