// SonarModel acceptance tests (DESIGN §2): specular planes, retro-reflecting
// concave corners, diffuse convex corners and cylinders, occlusion, noise and
// artefact statistics, determinism.
#include "salient/sim/sonar_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "salient/geometry/angles.h"
#include "salient/io/error.h"
#include "salient/io/exploration_log.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

// Noise-free, artefact-free options: Measure returns the ideal echo.
SonarModel::Options Quiet() {
  SonarModel::Options o;
  o.sigma_base_m = 0.0;
  o.sigma_per_m = 0.0;
  o.quantum_m = 0.0;
  o.p_dropout = 0.0;
  o.p_multipath = 0.0;
  o.p_crosstalk = 0.0;
  return o;
}

FloorPlan WallAtX(double x) {
  FloorPlan plan;
  plan.walls.push_back({"w", {{x, -6}, {x, 6}}});
  return plan;
}

using testing_support::Box;

TEST(SonarModelTest, WallAtNormalIncidenceReturnsPerpendicularRange) {
  const Scene scene(WallAtX(3.0));
  const SonarModel model(&scene, Quiet());
  for (const double heading_deg : {0.0, 10.0, -14.0}) {  // normal inside the cone
    const std::optional<SonarEcho> echo = model.IdealEcho({0, 0.7, DegToRad(heading_deg)});
    ASSERT_TRUE(echo) << heading_deg;
    EXPECT_NEAR(echo->range_m, 3.0, 1e-12);
    EXPECT_EQ(echo->kind, SurfaceKind::kPlane);
    EXPECT_TRUE(echo->point.isApprox(Vec2(3.0, 0.7)));
  }
  Rng rng(1);
  EXPECT_NEAR(model.Measure({0, 0, 0}, rng), 3.0, 1e-12);
  // Just outside the cone (β/2 = 15°) the plane is silent.
  EXPECT_FALSE(model.IdealEcho({0, 0, DegToRad(16.0)}));
}

TEST(SonarModelTest, ObliqueWallGivesNoEchoOrLongMultipath) {
  const Scene scene(WallAtX(1.5));
  const Pose2 sensor{0, 0, DegToRad(40.0)};
  SonarModel::Options o = Quiet();
  {
    const SonarModel model(&scene, o);
    EXPECT_FALSE(model.IdealEcho(sensor));
    Rng rng(2);
    for (int i = 0; i < 200; ++i) EXPECT_EQ(model.Measure(sensor, rng), kNoEcho);
  }
  {
    o.p_multipath = 1.0;
    const SonarModel model(&scene, o);
    Rng rng(3);
    // The axis ray meets the wall at d = 1.5 / cos 40°; a later bounce reads
    // uniform in [1.5 d, max_range).
    const double lo = 1.5 * 1.5 / std::cos(DegToRad(40.0));
    double min_r = 1e9, max_r = 0.0;
    for (int i = 0; i < 500; ++i) {
      const double r = model.Measure(sensor, rng);
      ASSERT_TRUE(IsEcho(r));
      EXPECT_GE(r, lo);
      EXPECT_LT(r, o.max_range_m);
      min_r = std::min(min_r, r);
      max_r = std::max(max_r, r);
    }
    EXPECT_LT(min_r, lo + 0.1);  // spread over the whole interval
    EXPECT_GT(max_r, o.max_range_m - 0.1);
  }
}

TEST(SonarModelTest, ThinCylinderReturnsCentreDistanceMinusRadiusInsideBeam) {
  FloorPlan plan;
  const double r = 0.1, dist = 2.0;
  const Vec2 o(0.5, -0.3);
  const double heading = DegToRad(25.0);
  for (const double bearing_deg : {-13.0, -6.0, 0.0, 4.0, 12.0, 14.9}) {
    const double b = heading + DegToRad(bearing_deg);
    plan.cylinders = {{"c", {o + dist * Vec2(std::cos(b), std::sin(b)), r}}};
    const Scene scene(plan);
    const SonarModel model(&scene, Quiet());
    const std::optional<SonarEcho> echo = model.IdealEcho({o.x(), o.y(), heading});
    ASSERT_TRUE(echo) << bearing_deg;
    EXPECT_NEAR(echo->range_m, dist - r, 1e-12) << bearing_deg;
    EXPECT_EQ(echo->kind, SurfaceKind::kCylinder);
  }
  // Centre just outside the cone (16.5°) but the circle reaches into it: the
  // nearest point in the cone is where the 15° edge ray first meets it.
  {
    const double b = heading + DegToRad(16.5);
    plan.cylinders = {{"c", {o + dist * Vec2(std::cos(b), std::sin(b)), r}}};
    const Scene scene(plan);
    const SonarModel model(&scene, Quiet());
    const std::optional<SonarEcho> echo = model.IdealEcho({o.x(), o.y(), heading});
    ASSERT_TRUE(echo);
    const double proj = dist * std::cos(DegToRad(1.5));
    const double expected = proj - std::sqrt(proj * proj - (dist * dist - r * r));
    EXPECT_NEAR(echo->range_m, expected, 1e-12);
    EXPECT_GT(echo->range_m, dist - r);
  }
  // Entirely outside the cone: 20° − asin(0.05) > 15°.
  {
    const double b = heading + DegToRad(20.0);
    plan.cylinders = {{"c", {o + dist * Vec2(std::cos(b), std::sin(b)), r}}};
    const Scene scene(plan);
    const SonarModel model(&scene, Quiet());
    EXPECT_FALSE(model.IdealEcho({o.x(), o.y(), heading}));
  }
}

TEST(SonarModelTest, ConvexCornerReflectsDiffuselyAtCornerDistance) {
  // A box turned 45°: its corner (2, 0) points at the sensor, the faces meet
  // the beam axis at 45°, so neither face is specular.
  FloorPlan plan;
  plan.obstacles.push_back({"diamond", "box", Polygon{{{2, 0}, {3, 1}, {4, 0}, {3, -1}}}});
  const Scene scene(plan);
  const SonarModel model(&scene, Quiet());
  for (const double heading_deg : {0.0, 8.0, -12.0}) {  // corner anywhere in the beam
    const std::optional<SonarEcho> echo = model.IdealEcho({0, 0, DegToRad(heading_deg)});
    ASSERT_TRUE(echo) << heading_deg;
    EXPECT_NEAR(echo->range_m, 2.0, 1e-12);
    EXPECT_EQ(echo->kind, SurfaceKind::kConvexCorner);
    EXPECT_TRUE(echo->point.isApprox(Vec2(2, 0)));
  }
  // Turned 17° the near corner leaves the beam; the side corner (3, 1), a
  // silhouette point at bearing 18.4° visible past the near face, answers.
  const std::optional<SonarEcho> side = model.IdealEcho({0, 0, DegToRad(17.0)});
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->range_m, std::sqrt(10.0), 1e-12);
  EXPECT_TRUE(side->point.isApprox(Vec2(3, 1)));
  EXPECT_EQ(side->kind, SurfaceKind::kConvexCorner);
  // The far corner (4, 0) is in the beam at heading 0 but hidden by the box.
  EXPECT_FALSE(scene.LineOfSight({0, 0}, {4, 0}));
}

TEST(SonarModelTest, ConcaveRoomCornerRetroReflectsWithObliqueWalls) {
  FloorPlan plan;
  plan.walls.push_back({"room", {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}}});
  const Scene scene(plan);
  const SonarModel model(&scene, Quiet());
  // Both walls at 45° to the axis: no specular echo, but the corner in the
  // beam retro-reflects from its vertex.
  for (const double offset_deg : {0.0, 10.0, -13.0}) {
    const std::optional<SonarEcho> echo = model.IdealEcho({1, 1, DegToRad(-135.0 + offset_deg)});
    ASSERT_TRUE(echo) << offset_deg;
    EXPECT_NEAR(echo->range_m, std::sqrt(2.0), 1e-12);
    EXPECT_EQ(echo->kind, SurfaceKind::kConcaveCorner);
  }
  // Seen from outside the room the same vertex is a convex corner.
  const std::optional<SonarEcho> outside = model.IdealEcho({-1, -1, DegToRad(45.0)});
  ASSERT_TRUE(outside);
  EXPECT_NEAR(outside->range_m, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(outside->kind, SurfaceKind::kConvexCorner);
  // Nearer specular walls win over the corner: heading along −x, wall x = 0 at
  // normal incidence (1 m) before the corner at √2 m (bearing 45°: outside).
  const std::optional<SonarEcho> wall = model.IdealEcho({1, 1, kPi});
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->range_m, 1.0, 1e-12);
  EXPECT_EQ(wall->kind, SurfaceKind::kPlane);
}

TEST(SonarModelTest, OccludedCylinderIsNotSeen) {
  FloorPlan plan;
  plan.cylinders.push_back({"c", {{3, 0}, 0.1}});
  {
    const Scene scene(plan);
    const SonarModel model(&scene, Quiet());
    const std::optional<SonarEcho> echo = model.IdealEcho({0, 0, 0});
    ASSERT_TRUE(echo);
    EXPECT_NEAR(echo->range_m, 2.9, 1e-12);
  }
  // A box in front: its face answers, the cylinder behind it does not.
  {
    FloorPlan boxed = plan;
    boxed.obstacles.push_back({"box", "wardrobe", Box(1.5, -0.6, 2.0, 0.6)});
    const Scene scene(boxed);
    const SonarModel model(&scene, Quiet());
    const std::optional<SonarEcho> echo = model.IdealEcho({0, 0, 0});
    ASSERT_TRUE(echo);
    EXPECT_NEAR(echo->range_m, 1.5, 1e-12);
    EXPECT_EQ(echo->kind, SurfaceKind::kPlane);
  }
  // An oblique wall across the whole beam (normal at −40°, ends outside the
  // cone) echoes nothing itself and hides the cylinder: no echo at all.
  {
    FloorPlan walled = plan;
    const Vec2 mid(1.5, 0), dir(std::cos(DegToRad(50.0)), std::sin(DegToRad(50.0)));
    walled.walls.push_back({"oblique", {mid - 3 * dir, mid + 3 * dir}});
    const Scene scene(walled);
    const SonarModel model(&scene, Quiet());
    EXPECT_FALSE(model.IdealEcho({0, 0, 0}));
  }
}

TEST(SonarModelTest, NoiseStatistics) {
  const Scene scene(WallAtX(2.0));
  SonarModel::Options o = Quiet();
  o.sigma_base_m = 0.01;
  o.sigma_per_m = 0.01;
  o.quantum_m = 0.001;
  const SonarModel model(&scene, o);
  Rng rng(42);
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = model.Measure({0, 0, 0}, rng);
    ASSERT_TRUE(IsEcho(r));
    EXPECT_NEAR(r / o.quantum_m, std::round(r / o.quantum_m), 1e-6);  // quantised
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  const double sigma = 0.01 + 0.01 * 2.0;
  EXPECT_NEAR(mean, 2.0, 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 0.03 * sigma);
}

TEST(SonarModelTest, DropoutAndCrosstalkRates) {
  const Scene scene(WallAtX(2.0));
  SonarModel::Options o = Quiet();
  o.p_dropout = 0.1;
  o.p_crosstalk = 0.2;
  const SonarModel model(&scene, o);
  Rng rng(5);
  const int n = 20000;
  int dropped = 0, short_reads = 0;
  for (int i = 0; i < n; ++i) {
    const double r = model.Measure({0, 0, 0}, rng);
    if (!IsEcho(r)) {
      ++dropped;
    } else if (r < 1.9) {
      ++short_reads;
      EXPECT_GE(r, o.min_range_m);
      EXPECT_LT(r, o.crosstalk_max_m);
    } else {
      EXPECT_NEAR(r, 2.0, 1e-12);
    }
  }
  // Crosstalk first (0.2), dropout of the remaining real echoes (0.8 · 0.1).
  EXPECT_NEAR(short_reads / double(n), 0.2, 0.015);
  EXPECT_NEAR(dropped / double(n), 0.08, 0.01);
}

TEST(SonarModelTest, RangeLimits) {
  SonarModel::Options o = Quiet();
  o.sigma_base_m = 0.02;
  {
    const Scene scene(WallAtX(4.33));  // 5 mm inside the firmware limit
    const SonarModel model(&scene, o);
    Rng rng(9);
    int echoes = 0, none = 0;
    for (int i = 0; i < 1000; ++i) {
      const double r = model.Measure({0, 0, 0}, rng);
      if (IsEcho(r)) {
        ++echoes;
        EXPECT_LE(r, o.max_range_m);
      } else {
        ++none;
      }
    }
    EXPECT_GT(echoes, 200);
    EXPECT_GT(none, 200);
  }
  {
    const Scene scene(WallAtX(5.0));  // beyond range
    const SonarModel model(&scene, o);
    EXPECT_FALSE(model.IdealEcho({0, 0, 0}));
  }
  {
    const Scene scene(WallAtX(0.03));  // inside the blanking distance
    const SonarModel model(&scene, Quiet());
    Rng rng(10);
    EXPECT_DOUBLE_EQ(model.Measure({0, 0, 0}, rng), o.min_range_m);
  }
}

TEST(SonarModelTest, SameSeedSameSequenceAndAlignedStreams) {
  FloorPlan plan;
  plan.walls.push_back({"room", {{0, 0}, {6, 0}, {6, 5}, {0, 5}, {0, 0}}});
  plan.obstacles.push_back({"box", "table", Box(2, 2, 3, 3)});
  FloorPlan with_cylinder = plan;
  with_cylinder.cylinders.push_back({"c", {{4.5, 1.5}, 0.1}});
  const Scene scene(plan), scene_c(with_cylinder);
  SonarModel::Options o;  // all artefacts on
  o.p_crosstalk = 0.05;
  o.p_multipath = 0.3;
  const SonarModel model(&scene, o), model_c(&scene_c, o);
  std::vector<Pose2> poses;
  for (int i = 0; i < 300; ++i) poses.push_back({1.0 + 0.015 * i, 1.0 + 0.01 * i, 0.37 * i});
  auto run = [&](const SonarModel& m, uint64_t seed, Rng* tail) {
    Rng rng(seed);
    std::vector<double> out;
    for (const Pose2& p : poses) out.push_back(m.Measure(p, rng));
    if (tail) *tail = rng;
    return out;
  };
  EXPECT_EQ(run(model, 123, nullptr), run(model, 123, nullptr));
  EXPECT_NE(run(model, 123, nullptr), run(model, 124, nullptr));
  // Different worlds, same seed: the streams stay aligned (paired seeds).
  Rng a(0), b(0);
  const std::vector<double> ra = run(model, 77, &a), rb = run(model_c, 77, &b);
  EXPECT_NE(ra, rb);
  EXPECT_EQ(a.Next(), b.Next());
}

TEST(SonarModelTest, RejectsInconsistentOptions) {
  const Scene scene(WallAtX(2.0));
  SonarModel::Options o;
  o.beam_width_rad = 0.0;
  EXPECT_THROW((SonarModel{&scene, o}), InputError);
  o = SonarModel::Options{};
  o.min_range_m = 5.0;
  EXPECT_THROW((SonarModel{&scene, o}), InputError);
  o = SonarModel::Options{};
  o.p_dropout = 1.5;
  EXPECT_THROW((SonarModel{&scene, o}), InputError);
}

}  // namespace
}  // namespace salient
