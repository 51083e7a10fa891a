#include "salient/geometry/wheel_arc.h"

#include <cassert>

#include "salient/geometry/angles.h"

namespace salient {

WheelArc ComputeWheelArc(double d_left_m, double d_right_m, double wheel_base_m) {
  assert(wheel_base_m > 0.0);
  WheelArc a;
  const double d = 0.5 * (d_left_m + d_right_m);
  a.turn_rad = (d_right_m - d_left_m) / wheel_base_m;
  a.half_turn_rad = 0.5 * a.turn_rad;
  double s = 1.0, ds_dh = 0.0;
  Sinc(a.half_turn_rad, &s, &ds_dh);
  a.chord_m = d * s;
  // ∂d/∂d_l = ∂d/∂d_r = 1/2; ∂h/∂d_l = −1/(2b), ∂h/∂d_r = +1/(2b).
  a.dh_dleft = -0.5 / wheel_base_m;
  a.dh_dright = 0.5 / wheel_base_m;
  a.dchord_dleft = 0.5 * s + d * ds_dh * a.dh_dleft;
  a.dchord_dright = 0.5 * s + d * ds_dh * a.dh_dright;
  return a;
}

Mat32 WheelArcJacobian(const WheelArc& a, double cos_phi, double sin_phi) {
  const double c = cos_phi, sn = sin_phi, chord = a.chord_m;
  Mat32 J;
  J << a.dchord_dleft * c - chord * sn * a.dh_dleft, a.dchord_dright * c - chord * sn * a.dh_dright,
      a.dchord_dleft * sn + chord * c * a.dh_dleft, a.dchord_dright * sn + chord * c * a.dh_dright,
      2.0 * a.dh_dleft, 2.0 * a.dh_dright;
  return J;
}

}  // namespace salient
