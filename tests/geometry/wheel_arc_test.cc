#include "salient/geometry/wheel_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace salient {
namespace {

// (chord·cos φ, chord·sin φ, Δθ) with φ = φ0 + h, the quantity whose
// Jacobian WheelArcJacobian returns.
Eigen::Vector3d Displacement(double dl, double dr, double b, double phi0) {
  const WheelArc a = ComputeWheelArc(dl, dr, b);
  const double phi = phi0 + a.half_turn_rad;
  return {a.chord_m * std::cos(phi), a.chord_m * std::sin(phi), a.turn_rad};
}

TEST(WheelArcTest, HandSolvedQuarterCircle) {
  // Right wheel rolls a quarter of a circle of radius 1.25 m, left of 0.75 m
  // (b = 0.5 m, centre radius 1 m): Δθ = π/2, chord = √2·1 m at 45°.
  const double b = 0.5;
  const WheelArc a = ComputeWheelArc(0.75 * M_PI / 2, 1.25 * M_PI / 2, b);
  EXPECT_NEAR(a.turn_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(a.half_turn_rad, M_PI / 4, 1e-12);
  EXPECT_NEAR(a.chord_m, std::sqrt(2.0), 1e-12);
}

TEST(WheelArcTest, StraightLineBranch) {
  const WheelArc a = ComputeWheelArc(0.3, 0.3, 0.33);
  EXPECT_EQ(a.turn_rad, 0.0);
  EXPECT_DOUBLE_EQ(a.chord_m, 0.3);
}

TEST(WheelArcTest, JacobianMatchesFiniteDifferences) {
  const double b = 0.33, eps = 1e-7;
  const double cases[][3] = {{0.10, 0.12, 0.3},
                             {0.2, -0.2, -2.0},
                             {0.05, 0.05 + 1e-6, 1.0},
                             {-0.1, -0.13, 3.1},
                             {0.0, 0.0, 0.0}};
  for (const auto& c : cases) {
    const double dl = c[0], dr = c[1], phi0 = c[2];
    const WheelArc a = ComputeWheelArc(dl, dr, b);
    const double phi = phi0 + a.half_turn_rad;
    const Mat32 J = WheelArcJacobian(a, std::cos(phi), std::sin(phi));
    Mat32 N;
    N.col(0) =
        (Displacement(dl + eps, dr, b, phi0) - Displacement(dl - eps, dr, b, phi0)) / (2 * eps);
    N.col(1) =
        (Displacement(dl, dr + eps, b, phi0) - Displacement(dl, dr - eps, b, phi0)) / (2 * eps);
    EXPECT_LT((J - N).cwiseAbs().maxCoeff(), 1e-7) << "dl " << dl << " dr " << dr << "\n"
                                                   << J << "\nvs\n"
                                                   << N;
  }
}

}  // namespace
}  // namespace salient
