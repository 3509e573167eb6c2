// The probes of a capsule or sphere against the static world (the planes and the ground, boxes,
// spheres), chosen here once for both solvers: each hands its own callback (xpbd solves each
// candidate as it is found, the articulated solver keeps those within reach as keyed rows).
#pragma once

#include <cstddef>
#include <span>

#include <glm/geometric.hpp>

#include "articulation.hpp"
#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "sinew/physics/world.hpp"

namespace sinew {

// The static world's shapes, each list in its order (a shape's index names its contacts).
struct StaticWorld {
  std::span<const PlaneShape> planes;  // the static planes, then the ground
  std::span<const BoxShape> boxes;
  std::span<const SphereShape> spheres;
};

enum class StaticKind { plane, box, sphere };

// One probe of a body against one static shape, before any test of its depth (each solver
// takes its own: a penetration for xpbd, a gap within reach for the articulated solver).
struct StaticProbe {
  StaticKind kind;
  std::size_t shape;  // its index in its list
  int probe;          // plane: 0 the start, 1 the end; box: 0 start, 1 end, 2 the nearest point
  Vec3 on_body;       // the probe: a point of the capsule's axis, or the sphere's centre
  Vec3 normal;        // unit, from the shape toward the probe
  double distance;    // m, of the probe from the shape's surface (a sphere's: its centre)
  double shape_radius;  // m, a sphere's, 0 for a plane or a box
  Vec3 surface;       // the shape's point under the probe
  double friction;    // the contact's: Body::friction() of the shape's
};

// A body, as the probes read it (each at the moment it is called, so that a probe after a
// contact that moved the body sees it moved):
//   bool capsule() const;        else a sphere (a box's patches are xpbd's own)
//   Vec3 center() const;         m
//   Vec3 half_axis() const;      m, a capsule's, centre to end
//   bool start_covered() const;  a capsule's start lies inside its parent's end: no plane probe
//   double friction(double surface) const;  the contact's with a surface of that friction
template <class Body, class Fn>
void plane_probes(const Body& body, const PlaneShape& P, std::size_t index, Fn&& fn) {
  const double mu = body.friction(P.friction);
  auto probe = [&](int k, const Vec3& c) {
    const double d = glm::dot(P.normal, c) - P.offset;
    fn(StaticProbe{StaticKind::plane, index, k, c, P.normal, d, 0.0, c - P.normal * d, mu});
  };
  if (!body.capsule()) return probe(0, body.center());
  const Vec3 a = body.half_axis();
  if (!body.start_covered()) probe(0, body.center() - a);
  probe(1, body.center() + a);
}

// A capsule's ends and the point of its axis nearest the box; a sphere's centre.
template <class Body, class Fn>
void box_probes(const Body& body, const BoxShape& X, std::size_t index, Fn&& fn) {
  const double mu = body.friction(X.friction);
  auto probe = [&](int k, const Vec3& c) {
    const BoxHit bh = box_point(X.center, X.rotation, X.half, c);
    fn(StaticProbe{StaticKind::box, index, k, c, bh.normal, bh.distance, 0.0, bh.surface, mu});
  };
  if (!body.capsule()) return probe(0, body.center());
  const Vec3 a = body.half_axis();
  probe(0, body.center() - a);
  probe(1, body.center() + a);
  const Vec3 a2 = body.half_axis(), c = body.center();
  probe(2, segment_near_box(c - a2, c + a2, X.center, X.rotation, X.half));
}

// The point of a capsule's axis nearest the sphere's centre; a sphere's centre. None within
// kTiny of the centre (no normal there).
template <class Body, class Fn>
void sphere_probes(const Body& body, const SphereShape& S, std::size_t index, Fn&& fn) {
  Vec3 on = body.center();
  if (body.capsule()) {
    const Vec3 a = body.half_axis();
    on = segment_point(on - a, on + a, S.center);
  }
  const SphereHit sh = sphere_point(S.center, S.radius, on);
  if (!(sh.distance > kTiny)) return;
  fn(StaticProbe{StaticKind::sphere, index, 0, on, sh.normal, sh.distance, S.radius, sh.surface,
                 body.friction(S.friction)});
}

// A body's contact friction with a static surface: the geometric mean of the two (a bone's own
// is the ground's, add_bone_bodies), for both solvers.
inline double static_friction(double surface, double body) { return combined_friction(surface, body); }

// An articulation's bone as the probes read it (an articulation's state is one, all probes see
// it): the start, at its parent's end, is covered where the parent is as thick. friction: each
// bone's own (bones), or none for the surfaces' as given.
struct ArticulationProbeBody {
  const Articulation& a;
  int bone;
  std::span<const double> frictions;
  bool capsule() const { return true; }
  Vec3 center() const { return a.center(bone); }
  Vec3 half_axis() const { return a.half_axis(bone); }
  bool start_covered() const {
    const int p = a.parent(bone);
    return p >= 0 && a.radius(p) >= a.radius(bone);
  }
  double friction(double surface) const {
    return frictions.empty() ? surface : static_friction(surface, frictions[bone]);
  }
};

// Every probe of the body against the static world: the planes, the boxes, the spheres, each
// in its list's order.
template <class Body, class Fn>
void for_static_candidates(const Body& body, const StaticWorld& world, Fn&& fn) {
  for (std::size_t k = 0; k < world.planes.size(); ++k) plane_probes(body, world.planes[k], k, fn);
  for (std::size_t k = 0; k < world.boxes.size(); ++k) box_probes(body, world.boxes[k], k, fn);
  for (std::size_t k = 0; k < world.spheres.size(); ++k) sphere_probes(body, world.spheres[k], k, fn);
}

}  // namespace sinew
