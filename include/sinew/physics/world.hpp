// Ragdoll physics over the compiled rig: a world of rigid bodies in which a character's bones
// become capsules joined at their joints, each tendon's joint a hinge about its carried axis
// within its limits, while the muscles keep pulling toward the angles their clip or commands ask
// for (a blended ragdoll). Static colliders, projectiles, gravity and a ground plane complete it.
//
// The default solver is extended position-based dynamics for rigid bodies (Müller et al. 2020,
// "Detailed Rigid Body Simulation with Extended Position Based Dynamics"): substeps of a few
// constraint passes each, one pass for a slow character. Rigid bodies rather than Jakobsen's
// particles because a bone with an orientation makes a hinge axis, an angle limit and a weld one
// small angular constraint each, and bone lengths are exact by construction instead of relaxed
// toward. The other solver (Solver::articulated) steps each character as one articulated body in
// reduced coordinates (src/physics/articulation.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>

#include "articulation.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/skeleton.hpp"
#include "sinew/core/solver.hpp"

namespace sinew {

// How physical characters are solved. xpbd: each bone a rigid body, the joints held by the
// XPBD substeps and passes below. articulated: each character one articulated body in reduced
// coordinates (src/physics/articulation.hpp), its joints exact by construction, one solve a step (the
// substeps and passes then move projectiles and animated bones alone); several times faster
// (docs/format.md, "The physics").
enum class Solver { xpbd, articulated };

struct PhysicsSettings {
  Solver solver = Solver::xpbd;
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
  double max_speed = 100.0;       // m/s: a faster body is a runaway, clamped and reported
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

struct BoxShape {
  Vec3 center{0.0};           // m
  Quat rotation{1, 0, 0, 0};  // unit
  Vec3 half{0.5};             // half extents, m, > 0
  double friction = 0.8;
};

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

enum class Mode { kinematic, physics };

struct CharacterDef {
  BodyTransform body;            // where the rest pose stands; scale > 0
  Vec3 velocity{0.0};            // m/s of every bone at the start
  Mode mode = Mode::physics;
  double tone = 1.0;             // in [0, 1]
  std::vector<double> radius;    // (bones) capsule radius, model units; <= 0 or missing: derived
};

class World {
 public:
  explicit World(const PhysicsSettings& settings = {});

  const PhysicsSettings& settings() const { return settings_; }

  // Static colliders; each returns its index in its own list.
  int add_plane(const PlaneShape& plane);
  int add_box(const BoxShape& box);
  int add_sphere(const SphereShape& sphere);

  // A dynamic sphere or box; returns its projectile index. The definition must be valid
  // (positive sizes and mass, finite values, unit rotation).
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

  // An impulse (N s) at a world point on a bone, taking effect at once. Bones that are animated
  // (kinematic mode or chain weight 0) are not moved by it.
  Status apply_impulse(int character, int bone, const Vec3& point, const Vec3& impulse);

  // One fixed step of settings().step seconds. Returns an error naming the body when a step ran
  // away (a non-finite or faster-than-max_speed velocity); the state stays finite (the body is
  // stopped or its speed clamped).
  Status step();
  double time() const { return static_cast<double>(steps_) * settings_.step; }  // s, by steps
  // Passes a substep that the last substep of the last step took: settings().iterations, or
  // min_iterations (clamped) for a slow character. The first is the most of any body (0 before
  // any step, or with no bodies); the second a character's own (a touch or a wake raises it
  // mid-step; 0 before any step, and iterations for a character added since the last).
  int last_passes() const { return passes_; }
  int last_passes(int character) const;

  int character_count() const { return static_cast<int>(chars_.size()); }
  int projectile_count() const { return static_cast<int>(proj_.size()); }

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

  std::span<const PlaneShape> planes() const { return planes_; }
  std::span<const BoxShape> boxes() const { return boxes_; }
  std::span<const SphereShape> spheres() const { return spheres_; }

  // Linear momentum (kg m/s) and kinetic energy (J) of every dynamic body.
  Vec3 momentum() const;
  double kinetic_energy() const;

  // FNV-1a (64-bit) over the raw bytes of the whole dynamic state, in a fixed order: the step
  // count (int64), then per body in the order added (a character's bones in rig order, a
  // projectile) position, rotation (w x y z), velocity and angular velocity as IEEE doubles,
  // then each character's tone, then per group in the order added (a character, a projectile)
  // its sleep: asleep (one byte, 0 or 1), the seconds it has been still (double) and its
  // sleeping island (int32, -1 awake); little-endian as the machine stores them.
  std::uint64_t state_hash() const;

 private:
  // Rigid bodies in one flat list: every character's bones (a contiguous range), then
  // projectiles. The local frame of a bone's capsule has +x along the bone.
  struct Bodies {
    std::vector<Vec3> x, v, w, x_prev;     // center m, velocity m/s, angular velocity rad/s
    std::vector<Quat> q, q_prev;           // world rotation of the local frame
    std::vector<double> inv_mass;          // 1/kg, 0 while animated
    std::vector<double> mass;              // kg
    std::vector<Vec3> inv_inertia;         // local diagonal, 1/(kg m^2)
    std::vector<glm::dmat3> inv_inertia_world;  // at the substep's start, 0 while animated
    std::vector<int> shape;                // 0 capsule, 1 sphere, 2 box
    std::vector<double> radius;            // m
    std::vector<double> half_length;       // m, capsules: half the bone length
    std::vector<Vec3> half;                // m, boxes
    std::vector<double> friction;
    std::vector<double> restitution;       // 0 for bones
    std::vector<double> blend;             // chain weight, 1 for projectiles
    std::vector<Vec3> target_x, target_x0; // animated pose at the step's end and start
    std::vector<Quat> target_q, target_q0;
    std::vector<char> articulated;         // moved by its character's articulation, not substeps
  };
  struct Character {
    std::unique_ptr<Skeleton> driver;
    int first = 0;                      // first body
    Mode mode = Mode::physics;
    double scale = 1.0;
    Vec3 velocity{0.0};                 // body transform velocity while kinematic
    double tone = 1.0, tone_target = 1.0, tone_rate = 0.0;
    std::vector<Vec3> ref;              // (tendons) a unit vector normal to the rest axis
    std::vector<double> mid;            // (tendons) middle of the flexion range, rad
    // (tendons) the hinge axis and ref in the local frames of the tendon's bones (start: the
    // parent, end: the child), so that the solver turns each by one body rotation
    std::vector<Vec3> axis_start, axis_end, ref_start, ref_end;
    std::vector<Quat> weld;             // (bones) parent-local to bone-local frame at rest
    // (tendons) cos and sin of mid, and the cosine of half the range less 1e-6 rad (-2 for a
    // range of 2 pi or more, which nothing leaves)
    std::vector<double> cos_mid, sin_mid, cos_inside;
    std::vector<double> muscle_torque;  // (muscles) full-activation torque, N m
    std::vector<double> drive_flex, drive_ext;  // (tendons) this step's strongest pull, N m
    std::vector<unsigned char> no_collide;  // (bones x bones) pairs that never collide
    std::vector<double> weight;         // (bones) chain weight
    bool asleep = false, wake = false;  // wake: a request, served at the next step's start
    double still_for = 0.0;             // s that every bone has been slower than sleep_speed
    State state;                        // outputs
    std::vector<BoneSegment> segments;  // (bones) world
    // The driver's pose_version() that the bodies' targets were last set from (~0: none).
    std::uint64_t posed = ~std::uint64_t{0};
    // The articulated solver's (else null), and its step's drives, contacts and free bodies
    // (projectiles, kinematic characters' bones and other articulated characters' bones:
    // free_of their body indices, free_predicted the velocities they were given).
    std::unique_ptr<Articulation> art;
    std::vector<JointDrive> drives;
    std::vector<ArticulationContact> contacts;
    std::vector<FreeBody> free;
    std::vector<int> free_of;
    std::vector<Vec3> free_predicted;
    std::vector<double> flexion_before;  // (tendons) at the step's start, for a runaway
    std::vector<double> rates;           // (tendons) scratch
    bool stepped = false;                // its articulation has stepped in this world step
    int box = -1;                        // its entry in reach_ this step (-1: none)
  };

  int add_raw_body();
  void add_group(int first, int count);
  // Narrow phase of two bodies: whether they touch, and unless solve is false, their contact
  // solved.
  bool pair_contact(int i, int j, bool solve = true);
  void set_targets(int c, bool start_too);
  void refresh_inverse_mass(int c);
  void write_outputs(int c);
  // The articulated solver: its state from the character's bodies (a pose, a mode or sleep
  // change), its step, and the bodies from it.
  void to_articulation(int c);
  bool articulation_step(int c, double h);  // false: the step was undone (it ran away)
  void from_articulation(int c);
  void articulation_contacts(int c, double h);
  // Character c's candidate contacts with the static world (the ground, planes, boxes, spheres),
  // appended to out with keys below static_keys(its bones); all_planes_ set by step().
  void static_contacts(int c, double h, std::vector<ArticulationContact>& out);
  // (bones) static_contacts()' reach of each bone of the character it last ran for: that
  // character's articulation_contacts() reads it before the next call (for a character it
  // touches) overwrites it.
  std::vector<double> slack_;
  std::uint64_t static_keys(int bones) const;
  // A bound on the speed of any point of body i's capsule: its centre's, and its spin's at the
  // capsule's far end.
  double fastest_point_speed(int i) const;
  std::vector<ArticulationContact> support_;  // scratch
  std::vector<char> near_;                    // scratch, (bones)
  void prescribe_animated(int c);  // chains of weight 0 follow the clip
  // The index in character c's step of body j as a free body (a projectile, an animated bone
  // of a kinematic character, or another articulated character's bone), added if new.
  int free_body(int c, int j, double h);
  FreeBody free_body_now(int j, double h) const;  // body j as a free body, as it is now
  std::vector<PlaneShape> all_planes_;  // planes_ and the ground, for a step
  std::vector<int> kinematic_;          // the characters in kinematic mode, for a step
  std::vector<int> others_;             // the characters whose bones a character's step meets
  // Each articulated character's bones' box at the step's start, and the reach of their speeds
  // over the step, in character order: one small array that a crowd's pair tests scan.
  struct CharacterBox {
    Vec3 lo, hi;
    int character;
  };
  std::vector<CharacterBox> reach_;
  std::vector<Articulation::BoneImpulse> bone_impulses_;  // scratch
  void substep(double h, double alpha);
  void gyroscopic(int body, double h);  // a box's spin over a substep, free of torques
  // Whether group g is slow this step (PhysicsSettings::slow_speed), from its bodies at its start.
  bool slow_group(int g, double dt) const;
  void solve_character(int c, double h, bool springs, bool backward);
  void solve_contacts(int pass);  // the contacts of the groups that take this pass
  void damp(double h);
  void contact_velocities(double h);
  Vec3 point_velocity(int b, const Vec3& r) const;
  void velocity_impulse(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& impulse);
  Vec3 inv_inertia_times(int b, const Vec3& v) const;
  void refresh_inertia(int b);
  double generalized_inv_mass(int b, const Vec3& r, const Vec3& n) const;
  double angular_inv_mass(int b, const Vec3& n) const;
  // Moves point r2 of body b2 by corr (and r1 of b1 by -corr, by their shares), compliance
  // alpha (already divided by h^2); b1 may be -1 for the static world. Returns the multiplier.
  double positional(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& corr, double alpha,
                    double max_lambda = -1.0);
  // Turns body b2 by the rotation vector corr relative to b1 (b1 turns back by its share).
  double angular(int b1, int b2, const Vec3& corr, double alpha, double max_lambda = -1.0);
  void contact(int b, const Vec3& point, const Vec3& normal, double depth, double friction,
               int other, const Vec3& other_point);
  // The normal speed (>= 0) a contact of b with other leaves by restitution (BodyDef).
  double bounce(int b, const Vec3& rb, int other, const Vec3& ro, const Vec3& n) const;
  // A patch of count <= 8 points with one normal (a box's face or corners on a box or a plane),
  // solved together from one state with each point taking its share, so that a symmetric hit
  // stays symmetric.
  void contact_patch(int b, int other, const Vec3& normal, int count, const Vec3* on_b,
                     const Vec3* on_other, const double* depth, double friction);
  double flexion(int c, int t) const;
  // Whether an articulated character's root body has fallen: turned balance_angle or more from
  // its animated rotation, or more than balance_drop lower than its animated centre.
  bool fallen(int root_body) const;
  // Whether tendon t's flexion lies surely (by more than 1e-6 rad) inside its limits, without
  // the arc tangent: a pass with no drive to apply needs no angle then.
  bool surely_within_limits(int c, int t) const;
  Vec3 bone_axis_world(int b) const;  // unit +x of the local frame

  PhysicsSettings settings_;
  std::vector<PlaneShape> planes_;
  std::vector<BoxShape> boxes_;
  std::vector<SphereShape> spheres_;
  Bodies b_;
  std::vector<Character> chars_;
  std::vector<int> owner_;   // (bodies) character, or -1 for a projectile
  std::vector<int> bone_;    // (bodies) bone index, or projectile index
  std::vector<int> proj_;    // (projectiles) body index
  // (projectiles) sleeping, as characters do, and seconds spent slower than sleep_speed
  std::vector<char> proj_asleep_;
  std::vector<double> proj_still_;
  bool sleeping(int body) const {
    return owner_[body] >= 0 ? chars_[owner_[body]].asleep : proj_asleep_[bone_[body]] != 0;
  }
  // Sleeping islands: the island each sleeping group (a character, or a projectile) fell asleep
  // with (-1 awake); a union-find forest of the groups that touched this step, and scratch.
  std::vector<int> group_of_;  // (bodies) group
  std::vector<int> sleep_island_, island_root_;
  std::vector<char> island_ready_;
  int island_find(int group);
  void island_unite(int a, int b);
  // Slower than factor x sleep_speed (and its spin, times 0.1 m).
  bool slow(int body, double factor = 1.0) const;
  void set_group_asleep(int group, bool asleep);
  // Wakes at once (mid-step too: a hit on a sleeper is solved with it moving) the island that
  // body's group sleeps in; nothing if it is awake.
  void wake_island(int body);
  void fall_asleep();  // the step's end: islands that have all been still long enough sleep
  // Contacts of the current substep, for the velocity pass; cleared, never shrunk, and reserved
  // for 8 a body and pass (add_group), so that a step allocates only past that.
  struct Contact {
    int body, other;         // other: -1 for the static world
    Vec3 rb, ro, normal;     // offsets from the centres, unit normal toward body
    double lambda;           // normal position multiplier of the solve, kg m
    double friction;
    double bounce;           // normal speed the velocity pass leaves, m/s (>= 0: separating)
    int patch;               // points of its patch from this one on (1: a single point)
  };
  void patch_velocities(const Contact* patch, int count, double h);
  std::vector<Contact> contacts_;
  // Broad phase, refreshed each substep: bounding boxes of bodies and of groups (a character's
  // bones, or one projectile), m.
  std::vector<Vec3> body_lo_, body_hi_;             // (bodies)
  std::vector<int> group_first_, group_count_;      // (groups)
  std::vector<Vec3> group_lo_, group_hi_;           // (groups)
  // (groups) passes a substep this step, raised mid-step for a group woken or touched by one
  // with more; passes_ is their largest.
  std::vector<int> group_passes_;
  int passes_ = 0;
  bool stepping_ = false;  // inside step()'s substeps
  long long steps_ = 0;  // steps taken: time is counted, not summed, so it does not drift
  int runaway_body_ = -1;
};

}  // namespace sinew
