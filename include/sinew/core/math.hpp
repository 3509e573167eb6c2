// Geometry of the paper's solver: the law of cosines, its inverse, and rotations.
#pragma once

#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sinew {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;  // glm stores (x, y, z, w); construct as Quat(w, x, y, z)

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Length of the side opposite the angle theta (radians) between sides a and b (law of cosines).
double side_by_angle(double a, double b, double theta);

// The angle (radians, in [0, pi]) opposite side c in a triangle of sides a, b, c: the paper's
// angleBySides. Computed with half-angle factors so it is exact near 0 and pi, where acos is
// ill-conditioned; lengths that cannot form a triangle give the nearest limit (0 or pi).
double angle_by_sides(double a, double b, double c);

// The paper's closed-form rotation of point p by angle t (radians) about the axis (u, v, w)
// through the origin, kept as written (Rodrigues' formula expanded); the axis need not be unit.
Vec3 rotate_about_axis(const Vec3& p, const Vec3& axis, double t);

// Rotation by angle (radians) about a unit axis, right-handed.
Quat axis_angle(const Vec3& unit_axis, double angle);

// The shortest-arc rotation taking unit vector from onto unit vector to. Antiparallel vectors
// turn by pi about an axis perpendicular to from (deterministic choice).
Quat shortest_arc(const Vec3& from, const Vec3& to);

// v scaled to unit length, or nullopt when v is zero or not finite. Exact for any magnitude:
// it divides by the largest component first, so neither 1e200 nor 1e-200 overflows.
std::optional<Vec3> safe_normalize(const Vec3& v);

// The rotation vector (unit axis times angle, the angle in [0, pi]) of a unit quaternion.
Vec3 rotation_vector(const Quat& q);

// A unit vector perpendicular to v (v need not be unit, must be nonzero).
Vec3 any_perpendicular(const Vec3& v);

}  // namespace sinew
