#include "swept.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "sinew/core/diagnostics.hpp"

namespace sinew {
namespace {

using Kind = SweptShape::Kind;

struct Pose {
  Vec3 c;
  Quat q;
  Vec3 a0, a1;  // the core segment (a sphere's: its centre twice)
};

Pose pose_at(const SweptShape& s, double t) {
  Pose p{s.center(t), s.rotation(t), {}, {}};
  const Vec3 axis = s.kind == Kind::capsule ? p.q * Vec3(s.half_length, 0.0, 0.0) : Vec3(0.0);
  p.a0 = p.c - axis, p.a1 = p.c + axis;
  return p;
}

SweptHit against_plane(const SweptShape& a, const Pose& pa, const SweptShape& b) {
  SweptHit h;
  h.normal = b.normal;
  Vec3 p;
  double r = 0.0;
  if (a.kind == Kind::box) {
    p = box_support(pa.c, pa.q, a.half, -b.normal);
  } else {
    const double d0 = glm::dot(b.normal, pa.a0), d1 = glm::dot(b.normal, pa.a1);
    p = d0 < d1 - 1e-12 ? pa.a0 : (d1 < d0 - 1e-12 ? pa.a1 : 0.5 * (pa.a0 + pa.a1));
    r = a.radius;
  }
  const double d = glm::dot(b.normal, p) - b.offset;
  h.on_a = p;
  h.on_b = p - b.normal * d;
  h.gap = d - r;
  return h;
}

// A round shape (sphere, capsule) a against a box b.
SweptHit round_box(const SweptShape& a, const Pose& pa, const SweptShape& b, const Pose& pb) {
  SweptHit h;
  const Vec3 on = a.kind == Kind::capsule ? segment_near_box(pa.a0, pa.a1, pb.c, pb.q, b.half) : pa.c;
  const BoxHit bh = box_point(pb.c, pb.q, b.half, on);
  h.normal = bh.normal;
  h.on_a = on;
  h.on_b = bh.surface;
  h.gap = bh.distance - a.radius;
  return h;
}

// Two boxes: the largest separation over the 15 axes of the separating-axis test, a lower
// bound on their distance that is exactly <= 0 when they overlap.
SweptHit box_box_gap(const SweptShape& a, const Pose& pa, const SweptShape& b, const Pose& pb) {
  const glm::dmat3 Ra = glm::mat3_cast(pa.q), Rb = glm::mat3_cast(pb.q);
  const Vec3 d = pa.c - pb.c;
  auto extent = [](const glm::dmat3& R, const Vec3& h, const Vec3& L) {
    return h.x * std::abs(glm::dot(R[0], L)) + h.y * std::abs(glm::dot(R[1], L)) + h.z * std::abs(glm::dot(R[2], L));
  };
  double best = -1e300;
  Vec3 axis(0.0, 1.0, 0.0);
  auto test = [&](Vec3 L) {
    const double len = glm::length(L);
    if (len < 1e-9) return;
    L /= len;
    const double s = std::abs(glm::dot(d, L)) - extent(Ra, a.half, L) - extent(Rb, b.half, L);
    if (s > best) best = s, axis = glm::dot(d, L) < 0.0 ? -L : L;
  };
  for (int i = 0; i < 3; ++i) test(Ra[i]), test(Rb[i]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) test(glm::cross(Ra[i], Rb[j]));
  }
  SweptHit h;
  h.normal = axis;
  h.on_a = box_support(pa.c, pa.q, a.half, -axis);
  h.on_b = box_support(pb.c, pb.q, b.half, axis);
  h.gap = best;
  return h;
}

double turn_angle(const Quat& q0, const Quat& q1) {
  const double c = std::abs(glm::dot(q0, q1));
  return 2.0 * std::acos(std::min(c, 1.0));
}

}  // namespace

Vec3 box_support(const Vec3& c, const Quat& q, const Vec3& half, const Vec3& d) {
  const Vec3 l = glm::conjugate(q) * d;
  // (-1, 0 or 1 a component: 0 within 1e-9, so that a face square to d gives its middle)
  auto s = [](double x) { return x > 1e-9 ? 1.0 : (x < -1e-9 ? -1.0 : 0.0); };
  return c + q * (Vec3(s(l.x), s(l.y), s(l.z)) * half);
}

Quat SweptShape::rotation(double t) const {
  if (q0 == q1) return q0;
  return glm::normalize(glm::slerp(q0, q1, t));
}

double SweptShape::reach() const {
  switch (kind) {
    case Kind::sphere: return 0.0;
    case Kind::capsule: return half_length;
    case Kind::box: return glm::length(half);
    case Kind::plane: return 0.0;
  }
  return 0.0;
}

double SweptShape::thickness() const {
  switch (kind) {
    case Kind::sphere:
    case Kind::capsule: return radius;
    case Kind::box: return std::min({half.x, half.y, half.z});
    case Kind::plane: return 1e300;
  }
  return 0.0;
}

SweptHit swept_gap(const SweptShape& a, const SweptShape& b, double t) {
  SINEW_ASSERT(a.kind != Kind::plane);
  const Pose pa = pose_at(a, t);
  if (b.kind == Kind::plane) return against_plane(a, pa, b);
  const Pose pb = pose_at(b, t);
  if (a.kind == Kind::box && b.kind == Kind::box) return box_box_gap(a, pa, b, pb);
  if (b.kind == Kind::box) return round_box(a, pa, b, pb);
  if (a.kind == Kind::box) {
    SweptHit h = round_box(b, pb, a, pa);
    std::swap(h.on_a, h.on_b);
    h.normal = -h.normal;
    return h;
  }
  SweptHit h;
  segments_closest(pa.a0, pa.a1, pb.a0, pb.a1, h.on_a, h.on_b);
  const Vec3 d = h.on_a - h.on_b;
  const double len = glm::length(d);
  // (Cores that meet have no direction between them: the centres' then, else up.)
  const Vec3 dc = pa.c - pb.c;
  h.normal = len > kTiny ? d / len : (glm::length(dc) > kTiny ? glm::normalize(dc) : Vec3(0.0, 1.0, 0.0));
  h.gap = len - a.radius - b.radius;
  return h;
}

double sweep_bound(const SweptShape& a, const SweptShape& b) {
  return glm::length((a.x1 - a.x0) - (b.x1 - b.x0)) + turn_angle(a.q0, a.q1) * a.reach() +
         turn_angle(b.q0, b.q1) * b.reach();
}

bool sweep(const SweptShape& a, const SweptShape& b, double tol, SweptHit& hit) {
  const double bound = sweep_bound(a, b);
  double t = 0.0;
  for (int k = 0; k < 48; ++k) {
    hit = swept_gap(a, b, t);
    hit.t = t;
    if (!(hit.gap > tol)) return true;  // (a NaN gap counts as a touch: no step past it)
    if (!(bound > kTiny)) return false;
    t += hit.gap / bound;
    if (t > 1.0) return false;
  }
  hit = swept_gap(a, b, t);
  hit.t = t;
  return true;
}

}  // namespace sinew
