// Angle helpers. All angles are radians, counter-clockwise positive.
#ifndef SALIENT_GEOMETRY_ANGLES_H_
#define SALIENT_GEOMETRY_ANGLES_H_

#include <cmath>

namespace salient {

constexpr double kPi = 3.14159265358979323846;

constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Returns `a` wrapped into [-pi, pi).
inline double WrapAngle(double a) {
  if (a >= -kPi && a < kPi) return a;  // fast path, also keeps exact values
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Returns the signed smallest difference a - b, wrapped into [-pi, pi).
inline double AngleDiff(double a, double b) { return WrapAngle(a - b); }

// sinc(h) = sin(h)/h into *s and its derivative into *ds_dh, with the Taylor
// series below |h| = 1e-4 (error ~ h^6/5040 < 1e-26). The arc of the
// differential-drive model (eq. 7) has chord length d·sinc(Δθ/2).
inline void Sinc(double h, double* s, double* ds_dh) {
  constexpr double kSmallHalfAngle = 1e-4;
  if (std::abs(h) < kSmallHalfAngle) {
    const double h2 = h * h;
    *s = 1.0 - h2 / 6.0 + h2 * h2 / 120.0;
    *ds_dh = -h / 3.0 + h * h2 / 30.0;
  } else {
    const double sh = std::sin(h), ch = std::cos(h);
    *s = sh / h;
    *ds_dh = (h * ch - sh) / (h * h);
  }
}

}  // namespace salient

#endif  // SALIENT_GEOMETRY_ANGLES_H_
