// The solvers' small quaternion and vector helpers, inline for the hot loops.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "sinew/core/math.hpp"

namespace sinew {

constexpr double kTiny = 1e-12;

// An angle measured from the middle of its range, so that the far side of the range is where it
// wraps: mid + (angle - mid) into [-pi, pi].
inline double about_mid(double angle, double mid) {
  double d = angle - mid;  // (std::remainder is slower; one wrap is usual)
  while (d > kPi) d -= 2.0 * kPi;
  while (d < -kPi) d += 2.0 * kPi;
  return mid + d;
}

inline Vec3 rotvec(const Quat& dq) {  // small rotation vector of a unit quaternion
  const Vec3 v(dq.x, dq.y, dq.z);
  return dq.w < 0.0 ? -2.0 * v : 2.0 * v;
}

// The rotation vector dw that turn() took to get from q0 to q1 = dq q0: dq is (1, dw/2)
// normalised, so dw = 2 v / w. Inverting turn exactly, a free body's spin survives the substep's
// integrate-then-derive cycle (2 v alone, the sine of the half angle, loses (w h)^2 / 8 of it
// each substep: 0.6 % in 2 s at 7 rad/s).
inline Vec3 turn_rate(const Quat& dq) {
  const Vec3 v(dq.x, dq.y, dq.z);
  const double c = std::abs(dq.w);
  // Past cos(half angle) 0.9, a turn of 0.97 rad or more in one substep (a snap to an
  // animation, or a fast spin at a coarse substep), the true angle instead: 2 v / w grows without
  // bound toward a half turn.
  if (c >= 0.9) return (2.0 / dq.w) * v;
  const double s = glm::length(v);
  if (s <= kTiny) return Vec3(0.0);
  const double angle = 2.0 * std::atan2(s, c);
  return (dq.w < 0.0 ? -angle : angle) / s * v;
}

inline void turn(Quat& q, const Vec3& dw) {  // q advanced by the small rotation dw, renormalised
  // q + (0, dw/2) q, written out: the solver's most frequent operation.
  const double hx = 0.5 * dw.x, hy = 0.5 * dw.y, hz = 0.5 * dw.z;
  const double w = q.w - hx * q.x - hy * q.y - hz * q.z;
  const double x = q.x + hx * q.w + hy * q.z - hz * q.y;
  const double y = q.y + hy * q.w + hz * q.x - hx * q.z;
  const double z = q.z + hz * q.w + hx * q.y - hy * q.x;
  const double n2 = w * w + x * x + y * y + z * z;
  double inv;
  if (std::abs(n2 - 1.0) < 1e-4) {
    // A small turn leaves |q|^2 near 1: one Newton step of 1/sqrt from 1 is then exact to
    // (3/8)(n2 - 1)^2 < 4e-9, without the square root and division.
    inv = 1.5 - 0.5 * n2;
  } else if (n2 > 0.0) {
    inv = 1.0 / std::sqrt(n2);
  } else {  // as glm::normalize: a degenerate quaternion becomes the identity
    q = Quat(1, 0, 0, 0);
    return;
  }
  q = Quat(w * inv, x * inv, y * inv, z * inv);
}


inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Two surfaces' Coulomb coefficients combined for their contact (the geometric mean).
inline double combined_friction(double a, double b) { return std::sqrt(a * b); }

}  // namespace sinew
