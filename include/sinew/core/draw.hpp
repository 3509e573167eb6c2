// What to draw for one character, renderer-neutral: the core's hand-off to a renderer, which
// draws it into a context the application made (the core knows no GL). Also the camera that
// frames it.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

// An axis-aligned box, empty until something is added.
struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x); }
  void add(const Vec3& p);
  void add(const Bounds& b);
  Vec3 center() const { return 0.5 * (lo + hi); }
  double radius() const;  // half the diagonal: the box's bounding sphere
};

// The tight box around an ellipsoid (exact for any rotation).
Bounds ellipsoid_bounds(const Ellipsoid& e);

struct DrawMuscle {
  Ellipsoid shape;          // world space
  double activation = 0.0;  // in [0, 1]: colours it from relaxed to contracted
  int muscle = -1;          // index in the rig
};

// A line between two world-space points: a bone, or a tendon from origin to insertion.
struct DrawSegment {
  Vec3 a{0.0};
  Vec3 b{0.0};
  int index = -1;  // bone or tendon index in the rig
};

struct DrawList {
  std::vector<DrawMuscle> muscles;   // (muscles)
  std::vector<DrawSegment> bones;    // (bones) start to end
  std::vector<Vec3> joints;          // (bones with a parent) where each joins its parent
  std::vector<DrawSegment> tendons;  // (tendons) origin to insertion
  Bounds bounds;                     // of all of the above, ellipsoids by their exact extent
};

// Fills out for one character; reuses out's storage, so a list kept across frames allocates
// only on the first.
void build_draw_list(const Rig& rig, const State& state, const BodyTransform& body, DrawList& out);

// A camera orbiting a target: yaw about +y (0 looks from +z, the front of the bundled
// characters), pitch above the horizon, both in degrees.
struct OrbitCamera {
  Vec3 target{0.0};         // world units
  double yaw = 35.0;        // degrees; the default is a three-quarter view
  double pitch = 15.0;      // degrees, in (-90, 90)
  double distance = 3.0;    // world units from the target
  double fov_y = 40.0;      // degrees, vertical field of view

  Vec3 eye() const;

  // A ray from origin along direction (unit length).
  struct Ray {
    Vec3 origin{0.0};
    Vec3 direction{0.0, 0.0, -1.0};
  };
  // The ray from the eye through image point (x, y), both in [-1, 1] from the left and bottom
  // edges to the right and top (normalised device coordinates), at aspect = width / height.
  // Matches a view of lookAt(eye, target, +y) and perspective(fov_y), as the renderer draws.
  Ray ray(double x, double y, double aspect) const;
};

// How far along ray (in units of its direction) it first meets the ellipsoid's surface, or
// nullopt when it misses or the ellipsoid is behind; 0 when the origin is inside.
std::optional<double> intersect(const OrbitCamera::Ray& ray, const Ellipsoid& e);

// The muscle (its index in the rig) the ray meets first, or -1 when it meets none.
int pick_muscle(const DrawList& list, const OrbitCamera::Ray& ray);

// The camera that frames bounds at the given yaw and pitch: it looks at the centre from far
// enough that the bounding sphere fits both fields of view at aspect (width / height).
OrbitCamera frame(const Bounds& bounds, double aspect, double yaw = 35.0, double pitch = 15.0,
                  double fov_y = 40.0);

}  // namespace sinew
