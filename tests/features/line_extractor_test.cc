#include "salient/features/line_extractor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/sensors/sonar_ring.h"
#include "salient/sim/random.h"
#include "synthetic.h"

namespace salient {
namespace {

TEST(LineExtractorTest, FitLineHandSolved) {
  // The line y = 2 (normal +y, ρ = 2) and the line x = −1 (normal −x, ρ = 1).
  const LineFit a = FitLine({{-1.0, 2.0}, {0.5, 2.0}, {3.0, 2.0}, {1.0, 2.0}}, 0.01);
  EXPECT_NEAR(a.rho_m, 2.0, 1e-12);
  EXPECT_NEAR(AngleDiff(a.alpha_rad, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(std::min((a.end_a - Vec2(-1, 2)).norm(), (a.end_b - Vec2(-1, 2)).norm()), 0.0, 1e-12);
  EXPECT_NEAR((a.end_a - a.end_b).norm(), 4.0, 1e-12);
  EXPECT_NEAR(a.rms_m, 0.0, 1e-12);
  const LineFit b = FitLine({{-1.0, 0.0}, {-1.0, 1.0}, {-1.0, 3.0}}, 0.01);
  EXPECT_NEAR(b.rho_m, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(AngleDiff(b.alpha_rad, kPi)), 0.0, 1e-12);
  // Off-line points project onto the line for the end points (Table 2 (c)).
  const LineFit c = FitLine({{0.0, 0.1}, {1.0, -0.1}, {2.0, 0.1}, {3.0, -0.1}}, 0.01);
  EXPECT_NEAR(std::abs(c.end_a.dot(Vec2(std::cos(c.alpha_rad), std::sin(c.alpha_rad))) - c.rho_m),
              0.0, 1e-12);
}

// The (ρ, α) covariance of FitLine matches the spread of fits over noisy
// point sets (Monte Carlo, 2000 trials, within 15 %).
TEST(LineExtractorTest, FitLineCovarianceMatchesMonteCarlo) {
  Rng rng(11);
  const double alpha = DegToRad(70), rho = 2.5, sigma = 0.02;
  const Vec2 n(std::cos(alpha), std::sin(alpha)), t(-n.y(), n.x());
  constexpr int kTrials = 2000;
  std::vector<Eigen::Vector2d> samples;
  Mat2 predicted = Mat2::Zero();
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 15; ++i)
      pts.push_back(rho * n + (0.5 + 0.2 * i) * t + rng.Normal(0, sigma) * n);
    const LineFit f = FitLine(pts, 1e-6);
    samples.emplace_back(f.rho_m - rho, AngleDiff(f.alpha_rad, alpha));
    predicted += f.covariance / kTrials;
  }
  Mat2 empirical = Mat2::Zero();
  for (const auto& s : samples) empirical += s * s.transpose() / kTrials;
  EXPECT_NEAR(empirical(0, 0) / predicted(0, 0), 1.0, 0.15);
  EXPECT_NEAR(empirical(1, 1) / predicted(1, 1), 1.0, 0.15);
  const double corr_e = empirical(0, 1) / std::sqrt(empirical(0, 0) * empirical(1, 1));
  const double corr_p = predicted(0, 1) / std::sqrt(predicted(0, 0) * predicted(1, 1));
  EXPECT_NEAR(corr_e, corr_p, 0.1);
  EXPECT_GT(std::abs(corr_p), 0.5);  // the centroid is off the origin: ρ and α correlate
}

TEST(LineExtractorTest, FindsWallPassedAlongAndIgnoresCorners) {
  const SonarRing ring = SonarRing::Pioneer3DX();
  Rng rng(5);
  synth::World world;
  world.walls.push_back({{-1.0, 1.5}, {6.0, 1.5}});  // left wall, y = 1.5
  world.points.push_back({2.0, -1.2});               // a corner on the right
  const std::vector<Pose2> poses = synth::Line({0.0, 0.0}, {4.0, 0.0}, 21);
  const std::vector<Footprint> fp = synth::Window(world, ring, poses, &rng, 0.01, 0.01);
  const std::vector<LineFit> lines = ExtractLines(fp, std::vector<bool>(fp.size(), true), {});
  ASSERT_EQ(lines.size(), 1u);
  const LineFit& l = lines[0];
  // 3σ of this geometry (42 readings, σ ≈ 2.4 cm, 4 m long): ρ 2.3 cm, α 0.55°.
  EXPECT_NEAR(l.rho_m, 1.5, 0.023);
  EXPECT_NEAR(AngleDiff(l.alpha_rad, kPi / 2), 0.0, DegToRad(0.55));
  EXPECT_LT(std::abs(l.rho_m - 1.5), 3.0 * std::sqrt(l.covariance(0, 0)));
  EXPECT_GT((l.end_b - l.end_a).norm(), 3.5);  // the side sonars saw the wall all the way
  EXPECT_GE(l.support.size(), 30u);
  // Unusable readings are ignored.
  EXPECT_TRUE(ExtractLines(fp, std::vector<bool>(fp.size(), false), {}).empty());
}

// One LineExtractor reused over windows of different extents (its
// accumulator grows and must be left all zero) returns exactly what a fresh
// ExtractLines returns for each window, in particular after a window whose
// lines were taken.
TEST(LineExtractorTest, ReusedExtractorEqualsFreshOne) {
  const SonarRing ring = SonarRing::Pioneer3DX();
  Rng rng(8);
  LineExtractor reused(LineExtractorOptions{});
  int total_lines = 0;
  for (int w = 0; w < 40; ++w) {
    synth::World world;
    const double side = rng.Uniform(0.6, 2.5);
    world.walls.push_back({{-2.0, side}, {8.0, side}});
    if (rng.Bernoulli(0.5)) world.walls.push_back({{-2.0, -side}, {8.0, -side}});
    if (rng.Bernoulli(0.5)) world.points.push_back({rng.Uniform(0, 3), rng.Uniform(-1, 1)});
    const Vec2 start(rng.Uniform(-3, 3), 0.0);
    const std::vector<Pose2> poses =
        synth::Line(start, start + Vec2(rng.Uniform(1.0, 4.0), 0.0), 8 + w % 15);
    const std::vector<Footprint> fp = synth::Window(world, ring, poses, &rng, 0.01, 0.01);
    std::vector<bool> usable(fp.size(), true);
    for (size_t i = 0; i < usable.size(); ++i) usable[i] = !rng.Bernoulli(0.1);
    const std::vector<LineFit> a = ExtractLines(fp, usable, {});
    const std::vector<LineFit> b = reused.Extract(fp, usable);
    ASSERT_EQ(a.size(), b.size()) << "window " << w;
    for (size_t l = 0; l < a.size(); ++l) {
      EXPECT_EQ(a[l].support, b[l].support);
      EXPECT_EQ(a[l].rho_m, b[l].rho_m);
      EXPECT_EQ(a[l].alpha_rad, b[l].alpha_rad);
      EXPECT_EQ(a[l].end_a, b[l].end_a);
      EXPECT_EQ(a[l].end_b, b[l].end_b);
    }
    total_lines += static_cast<int>(a.size());
  }
  EXPECT_GT(total_lines, 40);
}

}  // namespace
}  // namespace salient
