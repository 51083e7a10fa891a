#include "salient/features/circling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/sensors/sonar_ring.h"
#include "salient/sim/random.h"
#include "synthetic.h"

namespace salient {
namespace {

double Bearing(const Vec2& from, const Vec2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

// Footprint seeing cylinder (c, r) exactly; `seg_hit` >= 0 places the beam so
// that segment `seg_hit` of the φ1 grid points exactly at the centre.
Footprint SeeCylinder(const Vec2& o, const Vec2& c, double r, double axis_offset) {
  Footprint f;
  f.origin = o;
  f.range_m = (c - o).norm() - r;
  f.axis_rad = Bearing(o, c) + axis_offset;
  return f;
}

TEST(CirclingTest, NumSegmentsIsBetaOverDeltaPlusOne) {
  EXPECT_EQ(NumSegments(DegToRad(30), DegToRad(10)), 4);
  EXPECT_EQ(NumSegments(DegToRad(30), DegToRad(7)), 5);
}

TEST(CirclingTest, ThreeFootprintsOnCylinderGiveItsCircle) {
  const Vec2 c(2.0, 1.0);
  const double r = 0.1;
  CirclingOptions o;
  // Segment 1 of footprint 0: φ = axis − 15° + 10° = bearing when axis = bearing + 5°.
  std::vector<Footprint> fp = {SeeCylinder({0.0, 0.0}, c, r, DegToRad(5)),
                               SeeCylinder({0.3, -0.2}, c, r, DegToRad(-4)),
                               SeeCylinder({0.7, -0.1}, c, r, DegToRad(8))};
  for (const CircleCloud& cloud : {CirclingReference(fp, o), CirclingFast(o).Run(fp)}) {
    bool found = false;
    for (const CircleHypothesis& q : cloud.circles) {
      if (q.first == 0 && q.second == 1 && q.segment == 1) {
        found = true;
        EXPECT_NEAR(q.radius_m, r, 1e-3);
        EXPECT_NEAR((q.center - c).norm(), 0.0, 1e-3);
        EXPECT_EQ(q.support, 1);
        EXPECT_EQ(cloud.confirmers[q.confirm_begin], 2);
      }
    }
    EXPECT_TRUE(found);
  }
}

TEST(CirclingTest, ThirdFootprintMustBeTangentAndSeeTheCentre) {
  const Vec2 c(2.0, 1.0);
  const double r = 0.1;
  CirclingOptions o;
  std::vector<Footprint> fp = {SeeCylinder({0.0, 0.0}, c, r, DegToRad(5)),
                               SeeCylinder({0.3, -0.2}, c, r, DegToRad(-4)),
                               SeeCylinder({0.7, -0.1}, c, r, DegToRad(8))};
  std::vector<Footprint> gap = fp;
  gap[2].range_m += 0.025;  // tangency gap > σ
  std::vector<Footprint> looks_away = fp;
  looks_away[2].axis_rad += DegToRad(30);  // centre outside beam 3
  std::vector<Footprint> same_place = fp;
  same_place[2].origin = fp[0].origin + Vec2(0.01, 0.0);  // no parallax with o1
  same_place[2].range_m = (c - same_place[2].origin).norm() - r;
  for (const auto* w : {&gap, &looks_away, &same_place}) {
    for (const CircleCloud& cloud : {CirclingReference(*w, o), CirclingFast(o).Run(*w)}) {
      for (const CircleHypothesis& q : cloud.circles) {
        EXPECT_FALSE(q.first == 0 && q.second == 1 && q.segment == 1);
      }
    }
  }
  std::vector<Footprint> far = fp;
  far[1].range_m = o.r_max_m + 0.1;  // (d): out of the accepted range
  EXPECT_TRUE(CirclingReference(far, o).circles.empty());
  EXPECT_TRUE(CirclingFast(o).Run(far).circles.empty());
}

// Random windows over random corner/cylinder/wall worlds: both
// implementations must return the same circles, confirmers and order, on
// every instruction-set path the CPU offers (SSE2, AVX, AVX-512).
class CirclingSimdTest : public ::testing::TestWithParam<CirclingSimd> {};

// One random window over a random corner/cylinder/wall world: 8–12 scans
// of the Pioneer ring along a straight path, 1 cm range noise, 3 % crosstalk.
std::vector<Footprint> RandomWindow(const SonarRing& ring, Rng* rng) {
  synth::World world;
  const Vec2 start(rng->Uniform(-1, 1), rng->Uniform(-1, 1));
  const double heading = rng->Uniform(-kPi, kPi);
  const Vec2 dir(std::cos(heading), std::sin(heading));
  const Vec2 left(-dir.y(), dir.x());
  const int num_points = 1 + static_cast<int>(rng->Uniform(0, 3));
  for (int i = 0; i < num_points; ++i) {
    world.points.push_back(start + rng->Uniform(0, 2) * dir +
                           rng->Uniform(0.5, 2.0) * (rng->Bernoulli(0.5) ? 1 : -1) * left);
  }
  if (rng->Bernoulli(0.6)) {
    world.cylinders.push_back(
        {start + rng->Uniform(0, 2) * dir + rng->Uniform(-2, 2) * left, rng->Uniform(0.04, 0.25)});
  }
  const double side = rng->Uniform(0.8, 2.5);
  world.walls.push_back({start - 2.0 * dir + side * left, start + 4.0 * dir + side * left});
  if (rng->Bernoulli(0.5)) {
    world.walls.push_back({start - 2.0 * dir - side * left, start + 4.0 * dir - side * left});
  }
  const int scans = 8 + static_cast<int>(rng->Uniform(0, 5));
  std::vector<Pose2> poses = synth::Line(start, start + 0.2 * (scans - 1) * dir, scans);
  for (Pose2& p : poses) p.theta += rng->Uniform(-0.05, 0.05);
  std::vector<Footprint> fp = synth::Window(world, ring, poses, rng, 0.01, 0.01);
  for (Footprint& f : fp) {
    if (rng->Bernoulli(0.03)) f.range_m = rng->Uniform(0.1, 4.0);  // crosstalk
  }
  return fp;
}

// Expects the same circles (pair, segment, support, confirmers) in the same
// order, with centre coordinates and radii within `tolerance` (0: the same
// doubles).
void ExpectSameCircles(const CircleCloud& want, const CircleCloud& got, double tolerance,
                       int window) {
  ASSERT_EQ(want.circles.size(), got.circles.size()) << "window " << window;
  EXPECT_EQ(want.confirmers, got.confirmers) << "window " << window;
  for (size_t c = 0; c < want.circles.size(); ++c) {
    const CircleHypothesis& a = want.circles[c];
    const CircleHypothesis& b = got.circles[c];
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
    EXPECT_EQ(a.segment, b.segment);
    EXPECT_EQ(a.support, b.support);
    EXPECT_EQ(a.confirm_begin, b.confirm_begin);
    EXPECT_NEAR(a.radius_m, b.radius_m, tolerance) << "window " << window << " circle " << c;
    EXPECT_NEAR(a.center.x(), b.center.x(), tolerance) << "window " << window << " circle " << c;
    EXPECT_NEAR(a.center.y(), b.center.y(), tolerance) << "window " << window << " circle " << c;
  }
}

// Checks CirclingFast (capped at `simd`) against the reference on
// `num_windows` random windows; returns false when the CPU lacks `simd`.
bool CheckRandomWindows(const CirclingOptions& o, CirclingSimd simd, int num_windows,
                        int* total_circles, int* windows_with_circles) {
  const SonarRing ring = SonarRing::Pioneer3DX();
  CirclingFast fast(o, simd);
  if (fast.simd() != simd) return false;
  Rng rng(2026);
  for (int w = 0; w < num_windows; ++w) {
    const std::vector<Footprint> fp = RandomWindow(ring, &rng);
    const CircleCloud ref = CirclingReference(fp, o);
    ExpectSameCircles(ref, fast.Run(fp), 1e-9, w);
    *total_circles += static_cast<int>(ref.circles.size());
    *windows_with_circles += ref.circles.empty() ? 0 : 1;
  }
  return true;
}

TEST_P(CirclingSimdTest, FastEqualsReferenceOnRandomWindows) {
  constexpr int kWindows = 220;
  int total_circles = 0, windows_with_circles = 0;
  if (!CheckRandomWindows(CirclingOptions{}, GetParam(), kWindows, &total_circles,
                          &windows_with_circles)) {
    GTEST_SKIP() << "this CPU lacks the instruction set";
  }
  // The comparison must not be vacuous.
  EXPECT_GT(windows_with_circles, kWindows / 2);
  EXPECT_GT(total_circles, 5 * kWindows);
}

// δ = 7°: five φ1 segments per 30° beam, where the vectorised paths for at
// most four segments give way to the general loops.
TEST_P(CirclingSimdTest, FastEqualsReferenceWithFiveSegments) {
  CirclingOptions o;
  o.delta_rad = DegToRad(7);
  ASSERT_EQ(NumSegments(SonarRing::Pioneer3DX().beam_width_rad, o.delta_rad), 5);
  constexpr int kWindows = 60;
  int total_circles = 0, windows_with_circles = 0;
  if (!CheckRandomWindows(o, GetParam(), kWindows, &total_circles, &windows_with_circles)) {
    GTEST_SKIP() << "this CPU lacks the instruction set";
  }
  EXPECT_GT(windows_with_circles, kWindows / 2);
  EXPECT_GT(total_circles, 5 * kWindows);
}

// Every SIMD level returns the same bytes as the SSE2 level (the vector
// exact tests repeat ProcessPair's double operations without contraction).
TEST(CirclingTest, SimdLevelsAgreeToTheBit) {
  const SonarRing ring = SonarRing::Pioneer3DX();
  CirclingFast sse2(CirclingOptions{}, CirclingSimd::kSse2);
  std::vector<CirclingFast> others;
  for (CirclingSimd level : {CirclingSimd::kAvx, CirclingSimd::kAvx512}) {
    CirclingFast f(CirclingOptions{}, level);
    if (f.simd() == level) others.push_back(std::move(f));
  }
  if (others.empty()) GTEST_SKIP() << "this CPU has SSE2 only";
  Rng rng(77);
  int circles = 0;
  for (int w = 0; w < 120; ++w) {
    const std::vector<Footprint> fp = RandomWindow(ring, &rng);
    const CircleCloud base = sse2.Run(fp);
    circles += static_cast<int>(base.circles.size());
    for (CirclingFast& f : others) {
      ExpectSameCircles(base, f.Run(fp), /*tolerance=*/0.0, w);
    }
  }
  EXPECT_GT(circles, 500);
}

INSTANTIATE_TEST_SUITE_P(Levels, CirclingSimdTest,
                         ::testing::Values(CirclingSimd::kSse2, CirclingSimd::kAvx,
                                           CirclingSimd::kAvx512));

}  // namespace
}  // namespace salient
