#include "salient/sim/diff_drive.h"

#include <cassert>
#include <cmath>

#include "salient/geometry/angles.h"

namespace salient {
Pose2 IntegrateDiffDrive(const Pose2& x, double d_left_m, double d_right_m, double wheel_base_m,
                         Mat3* J_x_pose, Mat32* J_x_wheels) {
  assert(wheel_base_m > 0.0);
  const double d = 0.5 * (d_left_m + d_right_m);
  const double dtheta = (d_right_m - d_left_m) / wheel_base_m;
  const double h = 0.5 * dtheta;
  double s = 1.0, ds_dh = 0.0;
  Sinc(h, &s, &ds_dh);
  const double chord = d * s;
  const double phi = x.theta + h;
  const double c = std::cos(phi), sn = std::sin(phi);
  const Pose2 out{x.x + chord * c, x.y + chord * sn, WrapAngle(x.theta + dtheta)};
  if (J_x_pose) {
    *J_x_pose << 1, 0, -chord * sn,  //
        0, 1, chord * c,             //
        0, 0, 1;
  }
  if (J_x_wheels) {
    // ∂d/∂d_l = ∂d/∂d_r = 1/2; ∂h/∂d_l = −1/(2b), ∂h/∂d_r = +1/(2b).
    const double dh_dl = -0.5 / wheel_base_m, dh_dr = 0.5 / wheel_base_m;
    const double dchord_dl = 0.5 * s + d * ds_dh * dh_dl;
    const double dchord_dr = 0.5 * s + d * ds_dh * dh_dr;
    *J_x_wheels << dchord_dl * c - chord * sn * dh_dl, dchord_dr * c - chord * sn * dh_dr,  //
        dchord_dl * sn + chord * c * dh_dl, dchord_dr * sn + chord * c * dh_dr,             //
        -1.0 / wheel_base_m, 1.0 / wheel_base_m;
  }
  return out;
}

WheelTravel BodyToWheelTravel(double v_mps, double w_radps, double dt_s, double wheel_base_m) {
  const double half = 0.5 * w_radps * wheel_base_m;
  return {(v_mps - half) * dt_s, (v_mps + half) * dt_s};
}

}  // namespace salient
