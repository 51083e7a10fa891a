// Differential-drive kinematics (first paper, eq. 7) integrated exactly over
// one step: with wheel travels held constant during ΔT the robot moves on a
// circular arc. Shared by the simulator (truth and odometry) and the EKF
// prediction.
#ifndef SALIENT_SIM_DIFF_DRIVE_H_
#define SALIENT_SIM_DIFF_DRIVE_H_

#include <Eigen/Core>

#include "salient/geometry/pose2.h"
#include "salient/geometry/wheel_arc.h"

namespace salient {

// Returns the pose after the left and right wheels have rolled `d_left_m` and
// `d_right_m` (ground travel, r·ω·ΔT in eq. 7; negative = backwards) on a
// robot whose wheel contact points are `wheel_base_m` (b) apart, starting
// from `x` (world frame, theta wrapped on output).
//
// Eq. (7) is the first-order (Euler) form: d = (d_r + d_l)/2 along θ and
// Δθ = (d_r − d_l)/b. Here the chord of the arc is used instead,
//   x' = x + d·sinc(Δθ/2)·cos(θ + Δθ/2),  y' = y + d·sinc(Δθ/2)·sin(θ + Δθ/2),
//   θ' = θ + Δθ,
// which is exact for constant wheel speeds and equals eq. (7) to first order;
// sinc is evaluated by its Taylor series for |Δθ/2| < 1e-4 (straight-line
// branch). J_x_pose = ∂x'/∂(x, y, θ); J_x_wheels = ∂x'/∂(d_left, d_right).
Pose2 IntegrateDiffDrive(const Pose2& x, double d_left_m, double d_right_m, double wheel_base_m,
                         Mat3* J_x_pose = nullptr, Mat32* J_x_wheels = nullptr);

// Wheel ground travels of a robot that moves with body speeds (v, ω) for dt
// seconds: d_left = (v − ω·b/2)·dt, d_right = (v + ω·b/2)·dt.
struct WheelTravel {
  double left_m = 0.0;
  double right_m = 0.0;
};
WheelTravel BodyToWheelTravel(double v_mps, double w_radps, double dt_s, double wheel_base_m);

}  // namespace salient

#endif  // SALIENT_SIM_DIFF_DRIVE_H_
