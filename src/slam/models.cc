#include "salient/slam/models.h"

#include <cassert>
#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/geometry/wheel_arc.h"

namespace salient {
Pose2 WheelIncrement(double d_left_m, double d_right_m, double wheel_base_m,
                     Mat32* J_delta_wheels) {
  const WheelArc arc = ComputeWheelArc(d_left_m, d_right_m, wheel_base_m);
  const double c = std::cos(arc.half_turn_rad), sn = std::sin(arc.half_turn_rad);
  if (J_delta_wheels) *J_delta_wheels = WheelArcJacobian(arc, c, sn);
  return {arc.chord_m * c, arc.chord_m * sn, WrapAngle(arc.turn_rad)};
}

Mat3 WheelTravelNoise(double d_left_m, double d_right_m, const OdometryNoiseOptions& o) {
  Mat32 J;
  WheelIncrement(d_left_m, d_right_m, o.wheel_base_m, &J);
  Mat2 W = Mat2::Zero();
  W(0, 0) = o.variance_per_m * std::abs(d_left_m) + o.variance_floor_m2;
  W(1, 1) = o.variance_per_m * std::abs(d_right_m) + o.variance_floor_m2;
  Mat3 Q = J * W * J.transpose();
  const double d = 0.5 * std::abs(d_left_m + d_right_m);
  Q(1, 1) += o.lateral_variance_per_m * d + o.variance_floor_m2;
  Q(2, 2) += o.rotation_variance_per_rad * std::abs(d_right_m - d_left_m) / o.wheel_base_m;
  return Q;
}

Mat3 IncrementNoise(const Pose2& delta, const OdometryNoiseOptions& o) {
  // Equivalent wheel travels of the arc that ends at `delta`: arc length from
  // the chord, sign from the forward component.
  const double chord = std::hypot(delta.x, delta.y);
  const double h = 0.5 * delta.theta;
  double s = 1.0, ds_dh = 0.0;
  Sinc(h, &s, &ds_dh);
  const double d = (delta.x < 0.0 ? -chord : chord) / s;
  const double half = 0.5 * delta.theta * o.wheel_base_m;
  return WheelTravelNoise(d - half, d + half, o);
}

Vec2 RangeBearing(const Pose2& x, const Vec2& p, Mat23* J_z_pose, Mat2* J_z_point) {
  const double dx = p.x() - x.x, dy = p.y() - x.y;
  const double q = dx * dx + dy * dy;
  const double r = std::sqrt(q);
  assert(r > 0.0);
  if (J_z_pose) {
    *J_z_pose << -dx / r, -dy / r, 0.0,  //
        dy / q, -dx / q, -1.0;
  }
  if (J_z_point) {
    *J_z_point << dx / r, dy / r,  //
        -dy / q, dx / q;
  }
  return {r, WrapAngle(std::atan2(dy, dx) - x.theta)};
}

Vec2 InverseRangeBearing(const Pose2& x, const Vec2& z, Mat23* Y_v, Mat2* Y_z) {
  const double a = z.y() + x.theta;
  const double c = std::cos(a), s = std::sin(a);
  if (Y_v) {
    *Y_v << 1.0, 0.0, -z.x() * s,  //
        0.0, 1.0, z.x() * c;
  }
  if (Y_z) {
    *Y_z << c, -z.x() * s,  //
        s, z.x() * c;
  }
  return {x.x + z.x() * c, x.y + z.x() * s};
}

Vec2 LineObservationModel(const Pose2& x, const Vec2& a, const Vec2& b, Mat23* J_z_pose,
                          Mat24* J_z_ends) {
  Mat23 Ja_pose, Jb_pose;
  Mat2 Ja_a, Jb_b;
  const Vec2 ar = InverseTransformPoint(x, a, &Ja_pose, &Ja_a);
  const Vec2 br = InverseTransformPoint(x, b, &Jb_pose, &Jb_b);
  // Line through ar, br: rho = (ar × br)/|br − ar| signed, normal n = (−u_y, u_x).
  const Vec2 d = br - ar;
  const double L2 = d.squaredNorm();
  const double L = std::sqrt(L2);
  assert(L > 0.0);
  const double cross = ar.x() * br.y() - ar.y() * br.x();
  // With n = (−d_y, d_x)/L: n·ar = (−d_y·ar_x + d_x·ar_y)/L = −cross/L.
  double rho = -cross / L;
  double sign = 1.0;
  if (rho < 0.0) {
    rho = -rho;
    sign = -1.0;
  }
  const double alpha = std::atan2(sign * d.x(), -sign * d.y());
  if (J_z_pose || J_z_ends) {
    // ∂/∂(ar, br) of rho = −sign·cross/L and alpha = atan2(sign·d_x, −sign·d_y).
    Eigen::Matrix<double, 1, 4> dcross, dL, dalpha;
    dcross << br.y(), -br.x(), -ar.y(), ar.x();
    dL << -d.x() / L, -d.y() / L, d.x() / L, d.y() / L;
    const Eigen::Matrix<double, 1, 4> drho = -sign * (dcross / L - cross / L2 * dL);
    // alpha = atan2(d_x, −d_y) (+π when sign < 0): ∂alpha/∂d = (d_y, −d_x)·(−1)/L2...
    // d/dd of atan2(Y = d_x, X = −d_y): (X·dY − Y·dX)/L2 with dY = (1,0), dX = (0,−1).
    const double dal_ddx = -d.y() / L2, dal_ddy = d.x() / L2;
    dalpha << -dal_ddx, -dal_ddy, dal_ddx, dal_ddy;
    Eigen::Matrix<double, 2, 4> J_z_r;  // wrt (ar, br)
    J_z_r.row(0) = drho;
    J_z_r.row(1) = dalpha;
    if (J_z_pose) *J_z_pose = J_z_r.leftCols<2>() * Ja_pose + J_z_r.rightCols<2>() * Jb_pose;
    if (J_z_ends) {
      J_z_ends->leftCols<2>() = J_z_r.leftCols<2>() * Ja_a;
      J_z_ends->rightCols<2>() = J_z_r.rightCols<2>() * Jb_b;
    }
  }
  return {rho, WrapAngle(alpha)};
}

Vec4 InverseLineObservation(const Pose2& x, const Vec4& z, Mat43* Y_v, Mat4* Y_z) {
  const double rho = z(0), alpha = z(1), ta = z(2), tb = z(3);
  const double c = std::cos(alpha), s = std::sin(alpha);
  const Vec2 n(c, s), u(-s, c), dn(-s, c), du(-c, -s);
  const Vec2 ar = rho * n + ta * u, br = rho * n + tb * u;
  Mat23 Ja_pose, Jb_pose;
  Mat2 Ja_p, Jb_p;
  const Vec2 a = TransformPoint(x, ar, &Ja_pose, &Ja_p);
  const Vec2 b = TransformPoint(x, br, &Jb_pose, &Jb_p);
  if (Y_v) {
    Y_v->topRows<2>() = Ja_pose;
    Y_v->bottomRows<2>() = Jb_pose;
  }
  if (Y_z) {
    Eigen::Matrix<double, 2, 4> Jar, Jbr;
    Jar.col(0) = n;
    Jar.col(1) = rho * dn + ta * du;
    Jar.col(2) = u;
    Jar.col(3).setZero();
    Jbr.col(0) = n;
    Jbr.col(1) = rho * dn + tb * du;
    Jbr.col(2).setZero();
    Jbr.col(3) = u;
    Y_z->topRows<2>() = Ja_p * Jar;
    Y_z->bottomRows<2>() = Jb_p * Jbr;
  }
  Vec4 out;
  out << a, b;
  return out;
}

double AlongLine(double alpha_rad, const Vec2& p_robot) {
  return -std::sin(alpha_rad) * p_robot.x() + std::cos(alpha_rad) * p_robot.y();
}

}  // namespace salient
