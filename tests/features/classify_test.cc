#include "salient/features/classify.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/sim/random.h"

namespace salient {
namespace {

CircleHypothesis MakeCircle(const Vec2& c, double r, int first, int second, int support,
                            CircleCloud* cloud, int confirmer) {
  CircleHypothesis q;
  q.center = c;
  q.radius_m = r;
  q.first = first;
  q.second = second;
  q.segment = 0;
  q.support = support;
  q.confirm_begin = static_cast<int>(cloud->confirmers.size());
  for (int k = 0; k < support; ++k) cloud->confirmers.push_back(confirmer + k);
  return q;
}

TEST(ClassifyTest, LargestCircleGroupsTheCentresInsideIt) {
  CircleCloud cloud;
  // Group A: seed R = 0.3 at the origin, three circles inside it.
  cloud.circles.push_back(MakeCircle({0.0, 0.0}, 0.30, 0, 1, 2, &cloud, 10));
  cloud.circles.push_back(MakeCircle({0.1, 0.0}, 0.10, 0, 2, 1, &cloud, 12));
  cloud.circles.push_back(MakeCircle({0.0, 0.2}, 0.05, 1, 2, 3, &cloud, 13));
  cloud.circles.push_back(MakeCircle({-0.2, -0.1}, 0.08, 3, 4, 2, &cloud, 16));
  // Far away: a small group with Σ support 2 (dropped).
  cloud.circles.push_back(MakeCircle({5.0, 5.0}, 0.2, 5, 6, 2, &cloud, 20));
  // Outside the seed circle (0.35 from its centre): its own group.
  cloud.circles.push_back(MakeCircle({0.35, 0.0}, 0.04, 7, 8, 1, &cloud, 30));
  ClassifyOptions o;
  o.min_circles = 5;
  o.min_readings = 3;
  o.sigma_floor_m = 0.01;
  const std::vector<SalientGroup> groups = ClassifyCircles(cloud, o);
  ASSERT_EQ(groups.size(), 1u);
  const SalientGroup& g = groups[0];
  EXPECT_EQ(g.num_circles, 8);
  EXPECT_EQ(g.circle_ids, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(g.seed_radius_m, 0.30);
  // Support-weighted centroid: (2·(0,0) + 1·(0.1,0) + 3·(0,0.2) + 2·(−0.2,−0.1)) / 8.
  const Vec2 expect((0.1 - 0.4) / 8.0, (0.6 - 0.2) / 8.0);
  EXPECT_NEAR((g.centroid - expect).norm(), 0.0, 1e-12);
  // Readings: firsts/seconds {0,1,2,3,4} and confirmers {10,11,12,13,14,15,16,17}.
  EXPECT_EQ(g.readings.size(), 13u);
  Mat2 scatter = Mat2::Zero();
  const std::vector<std::pair<Vec2, int>> members = {
      {{0.0, 0.0}, 2}, {{0.1, 0.0}, 1}, {{0.0, 0.2}, 3}, {{-0.2, -0.1}, 2}};
  for (const auto& [c, w] : members) scatter += w * (c - expect) * (c - expect).transpose();
  const Mat2 cov = scatter / 8.0 / 13.0 + 1e-4 * Mat2::Identity();
  EXPECT_NEAR((g.covariance - cov).norm(), 0.0, 1e-12);
  // N_min applies: raise it above 8 and nothing survives.
  o.min_circles = 9;
  EXPECT_TRUE(ClassifyCircles(cloud, o).empty());
}

Footprint Seeing(const Vec2& o, const Vec2& target, double object_radius, Rng* rng,
                 double sigma_m = 0.0) {
  Footprint f;
  f.origin = o;
  f.range_m = (target - o).norm() - object_radius;
  if (rng) f.range_m += rng->Normal(0.0, sigma_m);
  const Vec2 v = target - o;
  f.axis_rad = std::atan2(v.y(), v.x()) + (rng ? rng->Uniform(-0.2, 0.2) : 0.1);
  return f;
}

// With 5 mm range noise, 20 views over 100° tell a 12 cm cylinder from a
// corner (the χ² test picks the radius); with the Polaroid's 1 cm + 1 % they
// often cannot, and the point model is kept (see RefineGroup).
TEST(ClassifyTest, RefinementRecoversCornerVertexAndCylinderCentre) {
  Rng rng(3);
  RefineOptions o;
  o.range_sigma_base_m = 0.005;
  o.range_sigma_per_m = 0.0;
  for (double radius : {0.0, 0.12}) {
    const Vec2 target(2.0, 1.5);
    std::vector<Footprint> fp;
    SalientGroup g;
    // Views from a 100° arc of directions, 1–2 m away.
    for (int k = 0; k < 20; ++k) {
      const double a = DegToRad(-140 + 5 * k);
      const double d = 1.0 + 0.05 * k;
      fp.push_back(Seeing(target + (d + radius) * Vec2(std::cos(a), std::sin(a)), target, radius,
                          &rng, 0.005));
      g.readings.push_back(k);
    }
    g.centroid = target + Vec2(0.1, 0.1);  // a biased start, as the centroid is
    g.seed_radius_m = 0.2;
    const std::optional<RefinedPoint> r = RefineGroup(g, fp, o);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR((r->point - target).norm(), 0.0, 0.01) << "radius " << radius;
    EXPECT_NEAR(r->radius_m, radius, 0.01);
    EXPECT_GE(r->inliers.size(), 18u);
    EXPECT_GT(r->covariance.determinant(), 0.0);
  }
}

TEST(ClassifyTest, RefinementRejectsOutliersAndFailsOnTooFewReadings) {
  const Vec2 target(0.0, 3.0);
  std::vector<Footprint> fp;
  SalientGroup g;
  for (int k = 0; k < 8; ++k) {
    fp.push_back(Seeing({-0.8 + 0.2 * k, 0.0}, target, 0.0, nullptr));
    g.readings.push_back(k);
  }
  fp[3].range_m -= 0.4;  // crosstalk
  g.centroid = target;
  g.seed_radius_m = 0.1;
  RefineOptions o;
  // At 3 m over a 1.4 m baseline the exact point ranges are also fitted by a
  // wall line within σ (ambiguous); this test is about outliers only.
  o.reject_planar = false;
  const auto r = RefineGroup(g, fp, o);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(std::count(r->inliers.begin(), r->inliers.end(), 3), 0);
  EXPECT_NEAR((r->point - target).norm(), 0.0, 0.01);
  g.readings.resize(5);
  EXPECT_FALSE(RefineGroup(g, fp, o).has_value());
}

// Readings repeated at one place are one piece of evidence: eight exact
// readings of a point from four places (two each, 1 cm apart) are not
// enough for min_inlier_places = 6; from eight places they are.
TEST(ClassifyTest, RefinementCountsDistinctSensorPlaces) {
  const Vec2 target(0.0, 3.0);
  RefineOptions o;
  o.reject_planar = false;
  for (const double spread : {0.01, 0.2}) {
    std::vector<Footprint> fp;
    SalientGroup g;
    for (int k = 0; k < 8; ++k) {
      const double x = -0.8 + 0.4 * (k / 2) + (k % 2) * spread;
      fp.push_back(Seeing({x, 0.0}, target, 0.0, nullptr));
      g.readings.push_back(k);
    }
    g.centroid = target;
    g.seed_radius_m = 0.1;
    const auto r = RefineGroup(g, fp, o);
    EXPECT_EQ(r.has_value(), spread > o.min_place_separation_m) << "spread " << spread;
  }
}

}  // namespace
}  // namespace salient
