// Ragdoll physics over the compiled rig: a world of rigid bodies in which a character's bones
// become capsules joined at their joints, while the muscles keep pulling toward the angles their
// clip or commands ask for (a blended ragdoll); static colliders, projectiles, gravity and a
// ground plane complete it. Two solvers (Solver); docs/physics.md says how and why.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/skeleton.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

// How physical characters are solved. articulated (the default): each character one articulated
// body in reduced coordinates, its joints exact by construction, one solve a step (the substeps
// and passes then move projectiles and animated bones alone); several times faster, and its rig
// must have one root. xpbd: each bone a rigid body, the joints held by the XPBD substeps and
// passes below; any rig, several roots too (docs/physics.md says which to pick).
enum class Solver { xpbd, articulated };

// A world's settings, fixed when it is made; SI units.
struct PhysicsSettings {
  Solver solver = Solver::articulated;
  Vec3 gravity{0.0, -9.81, 0.0};  // m/s^2
  double step = 1.0 / 240.0;      // seconds a step() advances
  int substeps = 8;               // XPBD substeps a step
  int iterations = 3;             // passes a substep: contacts, then joints (alternating order)
  // A slow character (every bone's points slower than slow_speed, an animated one's by its
  // clip, but not all slower than twice sleep_speed: near rest, every pass lets it settle and
  // sleep) starts each substep with its constraints nearly met, and takes min_iterations passes
  // a substep instead. The substeps stay as long, so slow motion changes little, though it is
  // less converged (docs/format.md, "The physics"). Awake projectiles take every pass; anything
  // woken or touched mid-step by a body with more takes as many from then on.
  // min_iterations = iterations, or slow_speed 0, takes every pass in every step.
  int min_iterations = 1;         // clamped to [1, iterations]
  double slow_speed = 0.5;        // m/s
  bool ground = true;             // a ground plane y = ground_height
  double ground_height = 0.0;     // m
  double ground_friction = 0.8;   // Coulomb coefficient
  double rolling_friction = 0.2;  // rolling resistance torque / (radius * normal force)
  bool self_collision = false;    // capsules of non-adjacent bones collide
  double density = 1000.0;        // kg/m^3 of a bone's capsule (about that of water and of the body)
  // Isometric stress of muscle (specific tension), Pa: a muscle's strongest pull is this times
  // its cross section (pi r^2). Models commonly use about 35 N/cm^2; measured values vary by
  // muscle (Buchanan 1995, Med. Eng. Phys. 17:529-536). 30 N/cm^2 here.
  double muscle_stress = 3.0e5;
  double postural_fraction = 0.5; // share of a muscle's strength that a relaxed, living muscle holds
  double drive_angle = 0.05;      // rad: joint error at which a drive pulls with its full strength
  double balance_torque = 300.0;  // N m at tone 1 turning a root toward its animated rotation
  double balance_angle = 0.6;     // rad: a root turned further from it has fallen and gives up
  // m: so has a root lower than its animated one by more (the articulated solver's balance,
  // which turns the whole body at once, would otherwise hold a falling body's root upright as
  // its legs fold; the xpbd solver's, on the root's body alone, gives way by itself)
  double balance_drop = 0.25;
  double joint_damping = 2.0;     // N m s/rad against relative hinge rotation, at any tone
  // Sleeping, as in every game engine: characters and projectiles touching each other form an
  // island, and an island whose bodies have all stayed slower than sleep_speed for sleep_time
  // (physical characters' bones, projectiles) rests exactly still until something wakes it: a
  // body that touches it, an impulse, a tone, mode or pose change.
  double sleep_speed = 0.03;      // m/s (and rad/s of spin, times 0.1 m)
  double sleep_time = 0.5;        // s
  double max_speed = 1e4;         // m/s: a faster body is a runaway, clamped and reported
  // rad/s: a faster spin is clamped (xpbd, body by body), or slows the whole articulated body's
  // motion and is reported as a runaway (articulated)
  double max_spin = 1000.0;
  // m: the articulated solver's contacts are speculative, gaps narrower than this; bone pairs
  // touching at rest to within it never collide (either solver)
  double contact_margin = 0.02;
  // Approaches slower than this do not bounce (restitution), so that resting and stacked bodies
  // stay at rest; Box2D and Jolt default to the same 1 m/s.
  double bounce_speed = 1.0;      // m/s
};

// A static half-space: points x with dot(normal, x) < offset are inside.
struct PlaneShape {
  Vec3 normal{0.0, 1.0, 0.0};  // unit
  double offset = 0.0;         // m
  double friction = 0.8;
};

// A static box.
struct BoxShape {
  Vec3 center{0.0};           // m
  Quat rotation{1, 0, 0, 0};  // unit
  Vec3 half{0.5};             // half extents, m, > 0
  double friction = 0.8;
};

// A static sphere.
struct SphereShape {
  Vec3 center{0.0};  // m
  double radius = 0.5;
  double friction = 0.8;
};

// A dynamic rigid sphere or box (a projectile).
struct BodyDef {
  enum class Kind { sphere, box } kind = Kind::sphere;
  double radius = 0.1;        // m, spheres
  Vec3 half{0.1};             // half extents, m, boxes
  double mass = 1.0;          // kg, > 0
  Vec3 position{0.0};         // m
  Quat rotation{1, 0, 0, 0};  // unit
  Vec3 velocity{0.0};         // m/s
  Vec3 angular_velocity{0.0}; // rad/s
  double friction = 0.5;
  // In [0, 1]: the share of its approach speed a hit gives back (0 stops dead, 1 bounces
  // elastically). A contact takes the larger of its two bodies' (bones and static colliders: 0);
  // approaches slower than PhysicsSettings::bounce_speed do not bounce.
  double restitution = 0.0;
};

// kinematic: a character follows its driver exactly; physics: its bones are simulated.
enum class Mode { kinematic, physics };

// How a character enters the world.
struct CharacterDef {
  BodyTransform body;            // where the rest pose stands; scale > 0
  Vec3 velocity{0.0};            // m/s of every bone at the start
  Mode mode = Mode::physics;
  double tone = 1.0;             // in [0, 1]
  std::vector<double> radius;    // (bones) capsule radius, model units; <= 0 or missing: derived
};

namespace test {
struct WorldAccess;
}

// The ragdoll world: static colliders, projectiles and characters, stepped together.
class World {
 public:
  explicit World(const PhysicsSettings& settings = {});
  ~World();
  // Movable, not copyable (characters own their drivers).
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const PhysicsSettings& settings() const;  // as given

  // Static colliders; each returns its index in its own list.
  int add_plane(const PlaneShape& plane);
  int add_box(const BoxShape& box);
  int add_sphere(const SphereShape& sphere);

  // A dynamic sphere or box; returns its projectile index. The definition must lie in the ranges
  // of sinew/core/limits.hpp (size, mass, position, friction, restitution), its speed at most
  // half max_speed (limits::max_start_speed) and its spin at most max_spin, its rotation a unit
  // quaternion; others are refused.
  Result<int> add_body(const BodyDef& def);

  // A character over a rig: its bones become capsules in the rest pose moved by def.body (or the
  // pose its skeleton() holds); returns its character index.
  Result<int> add_character(std::shared_ptr<const Rig> rig, const CharacterDef& def);

  // The character's kinematic driver: its clip, commands and body transform give the pose a
  // kinematic character shows and the joint angles its muscles pull toward in physics mode.
  // Its muscles() are not kept up to date (Skeleton::set_muscle_outputs): character_state() is
  // what to draw.
  Skeleton& skeleton(int character);
  const Skeleton& skeleton(int character) const;
  // Places the character's bones at the pose its skeleton holds now, moving with its initial
  // velocity (after playing a clip from a later time, say).
  void reset_pose(int character);

  // Kinematic -> physics keeps every bone's position and velocity; physics -> kinematic puts the
  // skeleton's body transform where the root bone is and follows the clip again from there.
  void set_mode(int character, Mode mode);
  Mode mode(int character) const;
  bool asleep(int character) const;

  // Moves tone toward value (in [0, 1]) linearly over seconds (0: at once).
  Status set_tone(int character, double value, double seconds = 0.0);
  double tone(int character) const;

  // How physical the subtree of bone is: 1 simulated, 0 animated (kinematic, follows the clip),
  // between: pulled toward the animation with a stiffness that falls as weight rises.
  Status set_chain_weight(int character, int bone, double weight);

  // An impulse (N s, of length at most limits::kMaxImpulse) at a world point on a bone (within
  // +-limits::kMaxPosition), taking effect at once. Bones that are animated
  // (kinematic mode or chain weight 0) are not moved by it.
  Status apply_impulse(int character, int bone, const Vec3& point, const Vec3& impulse);
  // The inverse inertia K (m/s per N s, symmetric, positive semidefinite) that a world point on
  // a bone (within +-limits::kMaxPosition) sees now: apply_impulse() there with an impulse j
  // changes the point's velocity by K j. Through the whole body, as its solver couples it (the
  // articulated solver: J M^-1 J^T from the joint-space inertia, prescribed degrees of freedom
  // held; xpbd: the bone's own rigid body, I/m - [r]x I^-1 [r]x, r from its centre); zero for an
  // animated bone. Fails on a character, bone or point out of range.
  Result<glm::dmat3> point_inverse_mass(int character, int bone, const Vec3& point);
  // kg: the effective mass of that point along a direction (non-zero), 1 / (d^T K d) for d the
  // unit direction; infinite for an animated bone.
  Result<double> effective_mass(int character, int bone, const Vec3& point, const Vec3& direction);

  // One fixed step of settings().step seconds. Returns an error naming the body when a step ran
  // away (a non-finite or faster-than-max_speed velocity); the state stays finite (the body is
  // stopped or its speed clamped).
  Status step();
  double time() const;  // s, counted in steps
  // The body that the last step's runaway guard reported (the error step() returned): its
  // character and bone, or its projectile; all -1 after a step with none.
  struct Runaway {
    int character = -1, bone = -1, projectile = -1;
  };
  Runaway last_runaway() const;

  int character_count() const;   // characters added
  int projectile_count() const;  // projectiles added

  // The character's pose as a State (positions in model units of a body transform with no
  // translation or rotation and the character's scale: see character_body()), with flexion
  // measured from the bodies and activations from the driver.
  const State& character_state(int character) const;
  BodyTransform character_body(int character) const;
  // World-space bones, capsule radii (world units) and per-bone velocities.
  std::span<const BoneSegment> bones(int character) const;
  double bone_radius(int character, int bone) const;
  double bone_mass(int character, int bone) const;
  Vec3 bone_velocity(int character, int bone) const;
  Vec3 bone_angular_velocity(int character, int bone) const;
  Vec3 bone_center(int character, int bone) const;
  Quat bone_rotation(int character, int bone) const;  // world rotation from the rest pose

  // A projectile as it is now.
  struct ProjectileView {
    BodyDef::Kind kind;
    double radius;
    Vec3 half;
    double mass;
    Vec3 position, velocity, angular_velocity;
    Quat rotation;
    bool asleep = false;
    double restitution = 0.0;
  };
  ProjectileView projectile(int index) const;

  // The static colliders, as added.
  std::span<const PlaneShape> planes() const;
  std::span<const BoxShape> boxes() const;
  std::span<const SphereShape> spheres() const;

  // FNV-1a (64-bit) over the raw bytes of the whole dynamic state, in a fixed order: the step
  // count (int64), then per body in the order added (a character's bones in rig order, a
  // projectile) position, rotation (w x y z), velocity and angular velocity as IEEE doubles,
  // then each character's tone, then per group in the order added (a character, a projectile)
  // its sleep: asleep (one byte, 0 or 1), the seconds it has been still (double) and its
  // sleeping island (int32, -1 awake); little-endian as the machine stores them.
  std::uint64_t state_hash() const;

 private:
  friend struct test::WorldAccess;  // the physics tests' view of the state (tests/physics)
  struct Impl;  // src/physics/world_impl.hpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew
