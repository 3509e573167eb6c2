// Continuous collision: the time of impact of two shapes moving over an interval, by
// conservative advancement (Mirtich 1996), for both solvers (docs/physics.md, "Fast bodies").
#pragma once

#include <algorithm>

#include "body_math.hpp"
#include "narrow_phase.hpp"

namespace sinew {

// A shape swept over an interval: its pose moves from (x0, q0) at t = 0 to (x1, q1) at t = 1,
// the centre along the line between, the rotation at a constant rate (slerp). Static shapes
// keep one pose; a plane is dot(normal, x) = offset with its solid side below.
struct SweptShape {
  enum class Kind { sphere, capsule, box, plane } kind = Kind::sphere;
  double radius = 0.0;       // m, a sphere's or a capsule's
  double half_length = 0.0;  // m, a capsule's, along its local +x
  Vec3 half{0.0};            // m, a box's half extents
  Vec3 x0{0.0}, x1{0.0};
  Quat q0{1, 0, 0, 0}, q1{1, 0, 0, 0};
  Vec3 normal{0.0, 1.0, 0.0};  // a plane's
  double offset = 0.0;         // a plane's
  Vec3 center(double t) const { return x0 + t * (x1 - x0); }
  Quat rotation(double t) const;
  // m: the farthest any point of the shape lies from its centre (a sphere's rotation moves none)
  double reach() const;
  // m: its thinnest dimension's half (a radius, the smallest half extent; a plane is infinite)
  double thickness() const;
};

// The point of a box (centre c, rotation q) farthest along direction d; a face's middle when d
// is square to it.
Vec3 box_support(const Vec3& c, const Quat& q, const Vec3& half, const Vec3& d);

// The first touch of a and b within the interval: t in [0, 1], the unit normal there (from b
// toward a: a leaves along it), and each shape's point that touches, on its core (a sphere's
// centre, a capsule's axis, a box's surface; b's on a plane), as world points at t.
struct SweptHit {
  double t = 0.0;
  Vec3 normal{0.0, 1.0, 0.0};
  Vec3 on_a{0.0}, on_b{0.0};
  double gap = 0.0;  // m, between the surfaces at t (at most the tolerance; < 0 overlapping)
};

// The gap between the surfaces of a and b at t (a lower bound for two boxes: the largest
// separation over the 15 separating axes), with the normal and the core points of SweptHit.
SweptHit swept_gap(const SweptShape& a, const SweptShape& b, double t);

// m: a bound on how far any point of a moves relative to any of b over the interval (the
// centres' relative motion and each rotation's angle times its reach).
double sweep_bound(const SweptShape& a, const SweptShape& b);
// Whether a and b move so far relative to each other that they are swept rather than met where
// they end: more than half the thinner one's thickness.
inline bool fast_pair(const SweptShape& a, const SweptShape& b) {
  return sweep_bound(a, b) > 0.5 * std::min(a.thickness(), b.thickness());
}

// Conservative advancement: from t = 0, steps by the gap over a bound of the fastest closing
// speed (the centres' relative motion and each rotation times its reach), so that it never
// steps past a touch, until the gap is within tol (a touch, true) or t passes 1 (none, false).
// At most 48 steps; a pass still short of touching after them counts as a touch where it stands.
bool sweep(const SweptShape& a, const SweptShape& b, double tol, SweptHit& hit);

}  // namespace sinew
