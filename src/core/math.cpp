#include "sinew/core/math.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace sinew {

double side_by_angle(double a, double b, double theta) {
  // a^2 + b^2 - 2ab cos(theta) = (a - b)^2 + 4ab sin^2(theta / 2): no cancellation near 0.
  const double s = std::sin(theta * 0.5);
  return std::sqrt((a - b) * (a - b) + 4.0 * a * b * s * s);
}

double angle_by_sides(double a, double b, double c) {
  // 1 - cos = (c - a + b)(c + a - b) / 2ab and 1 + cos = (a + b - c)(a + b + c) / 2ab, so
  // tan(theta / 2) = sqrt of their ratio. Clamping the factors at zero is the clamp acos needs.
  const double lo = std::max(0.0, (c - a + b) * (c + a - b));
  const double hi = std::max(0.0, (a + b - c) * (a + b + c));
  return 2.0 * std::atan2(std::sqrt(lo), std::sqrt(hi));
}

Vec3 rotate_about_axis(const Vec3& p, const Vec3& axis, double t) {
  const double x = p.x, y = p.y, z = p.z;
  const double u = axis.x, v = axis.y, w = axis.z;
  const double n2 = u * u + v * v + w * w;
  const double n = std::sqrt(n2);
  const double c = std::cos(t), s = std::sin(t);
  const double dot = u * x + v * y + w * z;
  return {(u * dot + (x * (v * v + w * w) - u * (v * y + w * z)) * c + n * (-w * y + v * z) * s) / n2,
          (v * dot + (y * (u * u + w * w) - v * (u * x + w * z)) * c + n * (w * x - u * z) * s) / n2,
          (w * dot + (z * (u * u + v * v) - w * (u * x + v * y)) * c + n * (-v * x + u * y) * s) / n2};
}

Quat axis_angle(const Vec3& unit_axis, double angle) {
  const double h = angle * 0.5;
  const double s = std::sin(h);
  return Quat(std::cos(h), unit_axis.x * s, unit_axis.y * s, unit_axis.z * s);
}

std::optional<Vec3> safe_normalize(const Vec3& v) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) return std::nullopt;
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0.0) return std::nullopt;
  const Vec3 w = v / m;  // largest component is now +-1
  return w / glm::length(w);
}

Vec3 rotation_vector(const Quat& q) {
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s == 0.0) return Vec3(0.0);
  // q and -q are one rotation: the shorter way round.
  const double angle = 2.0 * std::atan2(s, std::abs(q.w));
  return (q.w < 0.0 ? -angle : angle) / s * v;
}

Vec3 any_perpendicular(const Vec3& v) {
  // Cross with the coordinate axis least aligned with v.
  const Vec3 a = std::abs(v.x) <= std::abs(v.y) && std::abs(v.x) <= std::abs(v.z) ? Vec3(1, 0, 0)
                 : std::abs(v.y) <= std::abs(v.z)                                 ? Vec3(0, 1, 0)
                                                                                  : Vec3(0, 0, 1);
  return glm::normalize(glm::cross(v, a));
}

Quat shortest_arc(const Vec3& from, const Vec3& to) {
  const double d = glm::dot(from, to);
  if (d < -1.0 + 1e-12) {
    const Vec3 axis = any_perpendicular(from);
    return Quat(0.0, axis.x, axis.y, axis.z);
  }
  // Half-way quaternion: (1 + d, from x to), normalised.
  const Vec3 c = glm::cross(from, to);
  return glm::normalize(Quat(1.0 + d, c.x, c.y, c.z));
}

}  // namespace sinew
