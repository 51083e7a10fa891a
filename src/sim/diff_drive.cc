#include "salient/sim/diff_drive.h"

#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/geometry/wheel_arc.h"

namespace salient {
Pose2 IntegrateDiffDrive(const Pose2& x, double d_left_m, double d_right_m, double wheel_base_m,
                         Mat3* J_x_pose, Mat32* J_x_wheels) {
  const WheelArc arc = ComputeWheelArc(d_left_m, d_right_m, wheel_base_m);
  const double chord = arc.chord_m;
  const double phi = x.theta + arc.half_turn_rad;
  const double c = std::cos(phi), sn = std::sin(phi);
  const Pose2 out{x.x + chord * c, x.y + chord * sn, WrapAngle(x.theta + arc.turn_rad)};
  if (J_x_pose) {
    *J_x_pose << 1, 0, -chord * sn,  //
        0, 1, chord * c,             //
        0, 0, 1;
  }
  if (J_x_wheels) *J_x_wheels = WheelArcJacobian(arc, c, sn);
  return out;
}

WheelTravel BodyToWheelTravel(double v_mps, double w_radps, double dt_s, double wheel_base_m) {
  const double half = 0.5 * w_radps * wheel_base_m;
  return {(v_mps - half) * dt_s, (v_mps + half) * dt_s};
}

}  // namespace salient
