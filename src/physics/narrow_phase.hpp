// The shapes' contact geometry, shared by both solvers: segments (capsule axes), boxes, spheres.
#pragma once

#include <algorithm>

#include <glm/geometric.hpp>

#include "body_math.hpp"

namespace sinew {

// Closest point to p on segment a-b, as the fraction along it.
inline double segment_param(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double dd = glm::dot(d, d);
  return dd > kTiny ? std::clamp(glm::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
}

// The point of segment a-b closest to p.
inline Vec3 segment_point(const Vec3& a, const Vec3& b, const Vec3& p) {
  return a + segment_param(a, b, p) * (b - a);
}

// Closest points of segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
void segments_closest(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, Vec3& c1,
                      Vec3& c2);

// A point against a box: the nearest surface point, the outward normal there and the signed
// distance (negative inside).
struct BoxHit {
  Vec3 surface, normal;
  double distance;
};
BoxHit box_point(const Vec3& center, const Quat& rot, const Vec3& half, const Vec3& p);

// A point against a sphere: the unit normal from the centre toward the point, the surface point
// under it, and its distance from the centre (no normal when it is within kTiny of the centre).
struct SphereHit {
  Vec3 normal, surface;
  double distance;
};
inline SphereHit sphere_point(const Vec3& center, double radius, const Vec3& p) {
  const Vec3 d = p - center;
  const double len = glm::length(d);
  const Vec3 n = d / len;
  return {n, center + n * radius, len};
}

// The point of segment a-b nearest a box, by alternating projections (they converge for two
// convex sets); a few rounds suffice for contact.
Vec3 segment_near_box(const Vec3& a, const Vec3& b, const Vec3& center, const Quat& rot,
                      const Vec3& half);

// Two boxes that touch: the contact normal (unit, from a toward b) and up to eight points, each
// a point of b's that lies inside a, the matching point on a's surface and the depth.
struct BoxBoxHit {
  Vec3 normal{0.0};
  int count = 0;
  Vec3 on_b[8], on_a[8];
  double depth[8];
};

// The separating-axis test over the 15 axes of two boxes (3 + 3 face normals and the 9 cross
// products of their edges; Gottschalk et al. 1996, "OBBTree"). The axis of least overlap names
// the contact: a face of one box, whose neighbour's nearest face is clipped to it (as the
// reference and incident faces of Box2D's and ODE's box solvers), or a pair of edges, whose
// closest points touch. Face axes win near-ties (within 5 % and 0.1 mm), so that resting boxes
// keep one reference face from step to step.
bool box_box(const Vec3& ca, const Quat& qa, const Vec3& ha, const Vec3& cb, const Quat& qb,
             const Vec3& hb, BoxBoxHit& hit);

}  // namespace sinew
