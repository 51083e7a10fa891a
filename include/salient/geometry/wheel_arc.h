// The circular arc a differential-drive robot follows in one step with
// constant wheel travels (first paper, eq. 7 integrated exactly), in the
// chord form shared by the simulator (sim/diff_drive.h IntegrateDiffDrive)
// and the EKF motion model (slam/models.h WheelIncrement):
//   d = (d_l + d_r)/2,  Δθ = (d_r − d_l)/b,  h = Δθ/2,  chord = d·sinc(h),
// and the robot moves by `chord` along the direction φ = θ + h (θ the heading
// at the start of the step); sinc is evaluated by its Taylor series for
// |h| < 1e-4 (geometry/angles.h Sinc, the straight-line branch).
#ifndef SALIENT_GEOMETRY_WHEEL_ARC_H_
#define SALIENT_GEOMETRY_WHEEL_ARC_H_

#include <Eigen/Core>

namespace salient {

using Mat32 = Eigen::Matrix<double, 3, 2>;

struct WheelArc {
  double chord_m = 0.0;        // d·sinc(h)
  double half_turn_rad = 0.0;  // h = Δθ/2
  double turn_rad = 0.0;       // Δθ (not wrapped)
  double dchord_dleft = 0.0;   // ∂chord/∂d_l
  double dchord_dright = 0.0;  // ∂chord/∂d_r
  double dh_dleft = 0.0;       // ∂h/∂d_l = −1/(2b)
  double dh_dright = 0.0;      // ∂h/∂d_r = +1/(2b)
};

// Returns the arc of wheel travels `d_left_m`, `d_right_m` (ground travel,
// negative = backwards) for wheel contact points `wheel_base_m` apart (> 0).
WheelArc ComputeWheelArc(double d_left_m, double d_right_m, double wheel_base_m);

// Returns ∂(chord·cos φ, chord·sin φ, Δθ)/∂(d_l, d_r) for a chord direction
// φ = φ0 + h with φ0 independent of the wheels, given cos φ and sin φ.
Mat32 WheelArcJacobian(const WheelArc& arc, double cos_phi, double sin_phi);

}  // namespace salient

#endif  // SALIENT_GEOMETRY_WHEEL_ARC_H_
