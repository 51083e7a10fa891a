// Motion and observation models of the EKF-SLAM (first paper §III, second
// paper), each returning the value and optional Jacobians J_out_in.
//
// Frames: the state lives in the plan (world) frame; observations are in the
// robot frame (+x forward, +y left, angles CCW).
//
// Line features (second paper) are kept in the state by their two END POINTS
// a, b (world frame, 4 states). A line observation is the Hessian normal form
// (rho, alpha) of the fitted line in the ROBOT frame. The predicted
// observation is the normal form of the line through the end points mapped
// into the robot frame, h(x_v, a, b) = (rho, alpha) with
//   a_r = R(θ)ᵀ(a − t), b_r = R(θ)ᵀ(b − t), u = (b_r − a_r)/|b_r − a_r|,
//   n = (−u_y, u_x) flipped so that rho = n·a_r ≥ 0, alpha = atan2(n_y, n_x).
// Because the model is built from the end points in the robot frame, a
// correction of alpha turns the segment about its own points rather than
// about the world origin: there is no lever arm from the world origin to the
// segment, which is the "local effect" of the second paper's Fig. 4 (with a
// world-frame (rho, alpha) state, a small alpha correction moves a wall far
// from the origin by rho·Δα and distorts its neighbours). The direction
// along the line is unobserved by (rho, alpha); it is carried by the end
// points' own covariance and changed only by ExtendLineEndpoints.
#ifndef SALIENT_SLAM_MODELS_H_
#define SALIENT_SLAM_MODELS_H_

#include <Eigen/Core>

#include "salient/geometry/pose2.h"
#include "salient/geometry/wheel_arc.h"

namespace salient {

using Mat24 = Eigen::Matrix<double, 2, 4>;
using Mat43 = Eigen::Matrix<double, 4, 3>;
using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

// --- Motion (first paper, eq. 7) ------------------------------------------

// Returns the robot-frame pose increment after the left and right wheels
// rolled d_left_m, d_right_m on a robot with wheel base b (eq. 7 integrated
// exactly along the arc, the chord form: d = (d_l + d_r)/2, Δθ = (d_r − d_l)/b,
// (dx, dy) = d·sinc(Δθ/2)·(cos Δθ/2, sin Δθ/2); Taylor series for
// |Δθ/2| < 1e-4). The same arc (geometry/wheel_arc.h) as sim/diff_drive.h's
// IntegrateDiffDrive from the identity pose. J_delta_wheels = ∂(dx, dy,
// dθ)/∂(d_l, d_r).
Pose2 WheelIncrement(double d_left_m, double d_right_m, double wheel_base_m,
                     Mat32* J_delta_wheels = nullptr);

// Process noise from wheel travel (Pioneer-like, Chong & Kleeman): each
// wheel's travel error has variance k·|d| + floor; increments that come as
// poses (odom / dodom / vw records) are first mapped to equivalent wheel
// travels d_l,r = d ∓ Δθ·b/2 (d = arc length). An extra lateral term covers
// the slip a pose-odometry source folds in.
struct OdometryNoiseOptions {
  double variance_per_m = 2.0e-5;             // k (m²/m) per wheel
  double variance_floor_m2 = 1.0e-8;          // per wheel and per step
  double lateral_variance_per_m = 1.0e-6;     // (m²/m) along the robot's y
  double rotation_variance_per_rad = 1.0e-5;  // (rad²/rad) on dθ, wheel-base error
  double wheel_base_m = 0.33;                 // b of the mapping above
};

// Returns Q (3×3, robot frame increment) for wheel travels d_l, d_r.
Mat3 WheelTravelNoise(double d_left_m, double d_right_m, const OdometryNoiseOptions& options);
// Returns Q for a pose increment (odom pose differences, dodom, vw).
Mat3 IncrementNoise(const Pose2& delta, const OdometryNoiseOptions& options);

// --- Point features (range–bearing) ----------------------------------------

// Returns z = (range, bearing) of world point p from robot pose x.
// J_z_pose: 2×3, J_z_point: 2×2. Precondition: p ≠ robot position.
Vec2 RangeBearing(const Pose2& x, const Vec2& p, Mat23* J_z_pose = nullptr,
                  Mat2* J_z_point = nullptr);

// Eq. (8): returns the world point y(x, z) = t + r·(cos(b + θ), sin(b + θ)),
// and the eq. (10) Jacobians Y_v = ∂y/∂x_v (2×3), Y_z = ∂y/∂z (2×2).
Vec2 InverseRangeBearing(const Pose2& x, const Vec2& z, Mat23* Y_v = nullptr, Mat2* Y_z = nullptr);

// --- Line features (end points) ---------------------------------------------

// Returns (rho, alpha) in the robot frame of the line through world end
// points a, b (see the header comment). J_z_pose: 2×3, J_z_ends: 2×4 wrt
// (a.x, a.y, b.x, b.y). Precondition: a ≠ b, robot not on the line.
Vec2 LineObservationModel(const Pose2& x, const Vec2& a, const Vec2& b, Mat23* J_z_pose = nullptr,
                          Mat24* J_z_ends = nullptr);

// Returns the world end points (a.x, a.y, b.x, b.y) of a line observed as
// (rho, alpha) in the robot frame with along-line coordinates t_a, t_b
// (p = rho·n + t·u, n = (cos α, sin α), u = (−sin α, cos α)).
// Y_v = ∂/∂x_v (4×3), Y_z = ∂/∂(rho, alpha, t_a, t_b) (4×4).
Vec4 InverseLineObservation(const Pose2& x, const Vec4& z, Mat43* Y_v = nullptr,
                            Mat4* Y_z = nullptr);

// Returns the along-line coordinate t of robot-frame point p on the line
// (rho, alpha): t = u·p.
double AlongLine(double alpha_rad, const Vec2& p_robot);

}  // namespace salient

#endif  // SALIENT_SLAM_MODELS_H_
