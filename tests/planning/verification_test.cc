#include "salient/planning/verification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "salient/io/error.h"
#include "salient/world/plan_io.h"

namespace salient {
namespace {

SlamResult Synthetic() {
  SlamResult r;
  // det P_vv piecewise constant: 1 on [0, 10), 3 on [10, 20], sampled at 0, 10, 20.
  for (double t : {0.0, 10.0, 20.0}) {
    SlamStep s;
    s.t = t;
    s.det_Pvv = t < 10.0 ? 1.0 : 3.0;
    s.nees = t < 10.0 ? 2.0 : 4.0;
    r.steps.push_back(s);
    r.truth.push_back({t, {t, 0.0, 0.0}});
    r.slam.push_back({t, {t, t < 10.0 ? 0.0 : 0.3, 0.0}});
  }
  return r;
}

TEST(VerificationTest, MetricsHandSolved) {
  const RunMetrics m = MetricsOf(Synthetic(), 5.0, 1.0);
  EXPECT_DOUBLE_EQ(m.mean_det, 2.0);              // (1·10 + 3·10) / 20
  EXPECT_DOUBLE_EQ(m.mean_det_second_half, 3.0);  // [10, 20]
  EXPECT_NEAR(m.ate_rmse_m, std::sqrt((0.09 + 0.09) / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.max_error_m, 0.3);
  EXPECT_NEAR(m.mean_nees, 10.0 / 3.0, 1e-12);
  EXPECT_FALSE(m.diverged);
  EXPECT_EQ(m.det_curve, (std::vector<double>{1.0, 1.0, 3.0, 3.0, 3.0}));
  EXPECT_TRUE(MetricsOf(Synthetic(), 5.0, 0.1).diverged);
}

TEST(VerificationTest, WithCylindersNamesThem) {
  FloorPlan plan;
  const FloorPlan with = WithCylinders(plan, {{{1.0, 2.0}, 0.1}, {{3.0, 4.0}, 0.1}});
  ASSERT_EQ(with.cylinders.size(), 2u);
  EXPECT_EQ(with.cylinders[1].name, "cyl-2");
  EXPECT_DOUBLE_EQ(with.cylinders[1].circle.center.y(), 4.0);
}

// The home plan's route passes (5.0, 3.3) on leg 39 -> 40 and keeps about
// 0.55 m from (4.6, 3.7); the outline wall runs along y = 0.
TEST(VerificationTest, ValidateCylindersRejectsWhatCannotStand) {
  const FloorPlan home = LoadPlanYaml(std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml");
  EXPECT_NO_THROW(ValidateCylinders(home, {{{4.6, 3.7}, 0.1}, {{8.9, 6.2}, 0.1}}, "p.yaml"));
  auto message = [&](const std::vector<Circle>& cylinders) -> std::string {
    try {
      ValidateCylinders(home, cylinders, "p.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string blocks = message({{{4.6, 3.7}, 0.1}, {{5.0, 3.3}, 0.1}});
  EXPECT_NE(blocks.find("p.yaml"), std::string::npos) << blocks;
  EXPECT_NE(blocks.find("route"), std::string::npos) << blocks;
  EXPECT_NE(blocks.find("cylinders[1]"), std::string::npos) << blocks;
  const std::string in_wall = message({{{4.6, 3.7}, 0.1}, {{3.0, 0.05}, 0.1}});
  EXPECT_NE(in_wall.find("cylinders[1]"), std::string::npos) << in_wall;
  EXPECT_NE(in_wall.find("overlaps"), std::string::npos) << in_wall;
  const std::string stacked = message({{{4.6, 3.7}, 0.1}, {{4.65, 3.7}, 0.1}});
  EXPECT_NE(stacked.find("overlaps cylinders[0]"), std::string::npos) << stacked;
}

// Surveyed cylinders along the home route's first 150 s (the kitchen's
// south side, where the run drifts): paired with the same noise, every seed's
// time-averaged det P_vv drops, and the result does not depend on the thread
// count. A per-seed arm needs a placement for every seed.
TEST(VerificationTest, SurveyedCylindersCutTheRunsUncertaintyPerSeed) {
  const FloorPlan home = LoadPlanYaml(std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml");
  const std::vector<Circle> cylinders = {{{6.0, 2.4}, 0.1}, {{8.3, 4.0}, 0.1}};
  ValidateCylinders(home, cylinders, "test");
  VerificationOptions o;
  o.num_seeds = 2;
  o.simulator.duration_s = 150.0;
  o.surveyed_cylinder_sigma_m = 0.02;
  o.threads = 1;
  const VerificationResult one = Verify(home, {{"none", {}}, {"cylinders", cylinders}}, o);
  o.threads = 2;
  const VerificationResult two = Verify(home, {{"none", {}}, {"cylinders", cylinders}}, o);
  for (int s = 0; s < 2; ++s) {
    EXPECT_LT(one.arms[1].runs[s].mean_det, 0.5 * one.arms[0].runs[s].mean_det) << s;
    EXPECT_EQ(one.arms[1].runs[s].mean_det, two.arms[1].runs[s].mean_det);
  }
  VerificationArm short_arm{"random", {}};
  short_arm.cylinders_per_seed = {cylinders};
  EXPECT_THROW(Verify(home, {{"none", {}}, short_arm}, o), InputError);
}

}  // namespace
}  // namespace salient
