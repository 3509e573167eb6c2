// World's private state and the stages of its step, one file a stage: world.cpp (the API and
// step()), character.cpp (drivers, targets, outputs and the policies both solvers share),
// broad_phase.cpp, narrow_phase.cpp, islands.cpp, xpbd_solver.cpp, xpbd_contacts.cpp,
// articulated.cpp and articulated_contacts.cpp (the articulated solver's world side).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "articulation.hpp"
#include "ball_joint.hpp"
#include "body_math.hpp"
#include "swept.hpp"
#include "sinew/physics/world.hpp"

namespace sinew {

// Body shapes (Bodies::shape).
constexpr int kCapsule = 0, kSphere = 1, kBox = 2;

// N m/rad at weight 1/2: a partly animated chain (weight w) is pulled toward its clip with
// (1 - w) / w times this, whatever its muscles (the xpbd solver as the compliance w / (1 - w) /
// this).
constexpr double kAnimatedStiffness = 1e4;
constexpr double kAnimatedCompliance = 1.0 / kAnimatedStiffness;  // rad/(N m) (exactly 1e-4)
// s: a drive's own damping is its stiffness times this, so that the muscles damp as well as pull.
constexpr double kDriveDampingTime = 0.05;
// The capsules' solid-cylinder inertia is doubled for xpbd: slightly slower spins for a joint
// solve that converges under impacts (measured: hinges and limits within 1 degree in a 20 m/s
// wall slam at the default 8 x 3 passes). The articulation needs no such help.
constexpr double kXpbdInertiaFactor = 2.0;

struct World::Impl {
  explicit Impl(const PhysicsSettings& settings);

  // Rigid bodies in one flat list: every character's bones (a contiguous range), then
  // projectiles. The local frame of a bone's capsule has +x along the bone.
  struct Bodies {
    std::vector<Vec3> x, v, w, x_prev;     // center m, velocity m/s, angular velocity rad/s
    std::vector<Quat> q, q_prev;           // world rotation of the local frame
    std::vector<double> inv_mass;          // 1/kg, 0 while animated
    std::vector<double> mass;              // kg
    std::vector<Vec3> inv_inertia;         // local diagonal, 1/(kg m^2)
    std::vector<glm::dmat3> inv_inertia_world;  // at the substep's start, 0 while animated
    std::vector<int> shape;                // kCapsule, kSphere, kBox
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
    // The kinematic driver; its body transform's scale is the character's (bodies are built at it).
    std::unique_ptr<Skeleton> driver;
    int first = 0;                      // first body
    Mode mode = Mode::physics;
    Vec3 velocity{0.0};                 // body transform velocity while kinematic
    double tone = 1.0, tone_target = 1.0, tone_rate = 0.0;
    std::vector<Vec3> ref;              // (tendons) a unit vector normal to the rest axis
    std::vector<double> mid;            // (tendons) middle of the flexion range, rad
    // (tendons) the hinge axis and ref in the local frames of the tendon's bones (start: the
    // parent, end: the child), so that the solver turns each by one body rotation
    std::vector<Vec3> axis_start, axis_end, ref_start, ref_end;
    std::vector<Quat> weld;             // (bones) parent-local to bone-local frame at rest
    // Joints of two or three degrees of freedom (ball_joint.hpp), each bone's entry in balls
    // (-1: a rigid joint, a hinge or a root) and each tendon's slot in its joint (-1: a hinge)
    std::vector<BallJoint> balls;
    std::vector<int> ball_of, slot_of;
    // (tendons) cos and sin of mid, and the cosine of half the range less 1e-6 rad (-2 for a
    // range of 2 pi or more, which nothing leaves)
    std::vector<double> cos_mid, sin_mid, cos_inside;
    std::vector<double> muscle_torque;  // (muscles) full-activation torque, N m
    std::vector<double> drive_flex, drive_ext;  // (tendons) this step's strongest pull, N m
    // Bone pairs (lower index in the high 32 bits), sorted, that never collide besides those
    // joined or siblings at one joint: the pairs within contact_margin of touching at rest.
    std::vector<std::uint64_t> no_collide;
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
    std::vector<double> velocities;      // (the articulation's dofs) scratch
    bool stepped = false;                // its articulation has stepped in this world step
    int box = -1;                        // its entry in reach_ this step (-1: none)
  };

  // world.cpp: the API's work.
  int add_raw_body();
  void add_group(int first, int count);
  Result<int> add_body(const BodyDef& def);
  Result<int> add_character(std::shared_ptr<const Rig> rig, const CharacterDef& def);
  void reset_pose(int c);
  void set_mode(int c, Mode mode);
  Status set_tone(int c, double value, double seconds);
  Status set_chain_weight(int c, int bone, double weight);
  Status apply_impulse(int c, int bone, const Vec3& point, const Vec3& impulse);
  Result<glm::dmat3> point_inverse_mass(int c, int bone, const Vec3& point);
  // The step's planes: planes_, then the ground.
  void collect_planes();
  std::uint64_t state_hash() const;
  // The runaway guard's bounds, for both solvers (what each does past one differs: xpbd clamps
  // the body, the articulated solver slows its whole character): a body's position and
  // velocities finite, its speed within max_speed, its spin within max_spin.
  enum class Runaway { non_finite, speed, spin };
  struct Overspeed {
    bool speed = false, spin = false;              // past max_speed, past max_spin
    double speed_factor = 1.0, spin_factor = 1.0;  // what brings each back within
  };
  static bool finite_motion(const Vec3& x, const Vec3& v, const Vec3& w) {
    return finite(x) && finite(v) && finite(w);
  }
  Overspeed overspeed(const Vec3& v, const Vec3& w) const {
    Overspeed o;
    const double speed = glm::length(v), spin = glm::length(w);
    if (speed > settings_.max_speed) o.speed = true, o.speed_factor = settings_.max_speed / speed;
    if (spin > settings_.max_spin) o.spin = true, o.spin_factor = settings_.max_spin / spin;
    return o;
  }
  // The runaway guard's report: the first body of a step that ran away and the bound it passed,
  // which step() names.
  void note_runaway(int body, Runaway bound) {
    if (runaway_body_ < 0) runaway_body_ = body, runaway_bound_ = bound;
  }
  Status runaway_status() const;
  int character_count() const { return static_cast<int>(chars_.size()); }
  double time() const { return static_cast<double>(steps_) * settings_.step; }

  // character.cpp: a character's setup, targets and outputs, and the policies both solvers
  // share.
  // Each tendon's hinge frames, and the joints of two or three degrees of freedom.
  void hinge_frames(Character& C) const;
  void muscle_torques(Character& C, std::span<const BoneBody> bodies) const;
  void add_bone_bodies(int c, Character& C, std::span<const BoneBody> bodies);
  void floor_connector_inertia(const Character& C);  // xpbd: see add_character
  void find_no_collide(int c);
  // Whether bones a and b of C never collide: the same, joined, siblings at one joint, or
  // touching at rest (no_collide).
  static bool never_collide(const Character& C, int a, int b);
  void set_targets(int c, bool start_too);
  void refresh_inverse_mass(int c);
  void write_outputs(int c);
  // Drivers, a step's first stage: tone, kinematic travel, the driver's update, targets, a
  // wake for a changed pose, the muscles' strengths.
  void drive_characters(double dt);
  void fade_tone(Character& C, double dt) const;
  void muscle_strengths(Character& C) const;
  // N m/rad: the muscles' stiffness at tendon t, their strongest pull at drive_angle.
  double muscle_stiffness(const Character& C, int t) const {
    return std::max(C.drive_flex[t], C.drive_ext[t]) / settings_.drive_angle;
  }
  // N m s/rad: the muscles' own damping at tendon t, on top of the joint's (joint_damping). The
  // articulated solver drops it while they pull with all their strength (JointDrive).
  double muscle_damping(const Character& C, int t) const {
    return kDriveDampingTime * muscle_stiffness(C, t);
  }
  // N m: balance's strongest torque, by tone.
  double balance_torque(const Character& C) const { return C.tone * settings_.balance_torque; }
  // Whether a character's root body has fallen, so that balance gives up: turned balance_angle
  // or more from its animated rotation. xpbd measures the turn as rotvec(), the small-angle
  // vector its balance corrects along; the articulated solver measures the angle exactly and
  // also gives up on a root more than balance_drop lower than its animated centre (its balance
  // turns the whole body, and would hold a falling body's root upright as its legs fold).
  bool fallen(int root_body, Solver solver) const;
  // Tendon t's raw hinge angle as the arc tangent's arguments: (x, y), its cosine and sine times
  // one length, from the two bones' carried reference vectors.
  glm::dvec2 hinge_cos_sin(int c, int t) const;
  // Tendon t's flexion, rad: a hinge's from its reference vectors, a ball joint's turn from the
  // decomposition of its bones' relative rotation (ball_turns).
  double flexion(int c, int t) const;
  // A ball joint's turns, as its bodies lie now.
  Turns ball_turns(int c, const BallJoint& j) const;
  // The rotation taking the rest model frame to the world at bone's joint: its parent's body
  // rotation from its rest frame (a joint's axes in the world are this times rig's).
  Quat joint_frame(int c, int bone) const;
  // Whether tendon t's flexion lies surely (by more than 1e-6 rad) inside its limits, without
  // the arc tangent: a pass with no drive to apply needs no angle then.
  bool surely_within_limits(int c, int t) const;
  Vec3 bone_axis_world(int b) const { return b_.q[b] * Vec3(1.0, 0.0, 0.0); }  // unit +x
  Vec3 half_axis(int b) const { return bone_axis_world(b) * b_.half_length[b]; }  // centre to end

  // broad_phase.cpp. Bounding boxes of bodies and groups for xpbd's pass (the groups that take
  // it); each articulated character's reach box for the step.
  void refresh_boxes(int pass);
  static bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    return alo.x <= bhi.x && blo.x <= ahi.x && alo.y <= bhi.y && blo.y <= ahi.y && alo.z <= bhi.z &&
           blo.z <= ahi.z;
  }
  void reach_boxes(double dt);
  // Calls fn(i, j) for each pair i != j whose boxes [lo, hi] overlap, by sweep and prune along
  // the axis of widest spread: n log n plus the pairs whose spans along it meet. (Order: by the
  // lower box's start along that axis.)
  template <class Fn>
  static void overlapping_pairs(std::span<const Vec3> lo, std::span<const Vec3> hi, std::vector<int>& order,
                                Fn&& fn) {
    const int n = static_cast<int>(lo.size());
    if (n < 2) return;
    Vec3 mn(1e300), mx(-1e300);
    for (int i = 0; i < n; ++i) mn = glm::min(mn, lo[i]), mx = glm::max(mx, lo[i]);
    const Vec3 spread = mx - mn;
    const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
    order.resize(n);  // (scratch, kept so that a step need not allocate)
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return lo[a][axis] < lo[b][axis] || (lo[a][axis] == lo[b][axis] && a < b);
    });
    for (int k = 0; k < n; ++k) {
      const int i = order[k];
      for (int m = k + 1; m < n && lo[order[m]][axis] <= hi[i][axis]; ++m) {
        const int j = order[m];
        if (overlap(lo[i], hi[i], lo[j], hi[j])) fn(i, j);
      }
    }
  }
  // A bound on the speed of any point of body i's capsule: its centre's, and its spin's at the
  // capsule's far end.
  double fastest_point_speed(int i) const;
  // m: how far a body moving at fast, falling, may go in h (twice over, for safety).
  double swept(double fast, double h) const;

  // xpbd_ccd.cpp: continuous collision for xpbd's fast bodies, each substep (docs/physics.md,
  // "Fast bodies"). A body moving more than half its thickness in the substep is swept from its
  // pose at the substep's start to its pose after integrating against the static shapes and
  // the bodies whose swept boxes meet its own; each first touch becomes a contact whose normal
  // and points are those of the touch, solved in every pass in place of the discrete ones.
  struct SweptContact {
    int body, other;        // other: a body, or -1 for the static shape (kind, shape)
    int kind;               // (static) 0 a plane of all_planes_, 1 a box, 2 a sphere
    std::size_t shape;
    Vec3 normal;            // unit, from the other toward body, fixed for the substep
    Vec3 on_body, on_other; // core points in each body's frame (the static one's: world)
    double friction;
  };
  SweptShape swept_shape(int i) const;  // body i from its substep's start to now
  // Body i from where it is now, moving at v and spinning at w for h.
  SweptShape body_swept(int i, const Vec3& v, const Vec3& w, double h) const {
    SweptShape s = swept_shape(i);
    s.x0 = b_.x[i], s.q0 = s.q1 = b_.q[i];
    s.x1 = s.x0 + h * v;
    turn(s.q1, h * w);
    return s;
  }
  double moved(int i) const;  // m: a bound on how far any point of body i moved this substep
  void find_swept();
  void sweep_pair(int i, int j);  // fast body i against body j, or static shape -1 - j
  void solve_swept(int pass);
  void add_swept(int i, int other, int kind, std::size_t shape, const SweptHit& hit, double friction);

  // islands.cpp: sleep.
  bool sleeping(int body) const {
    return owner_[body] >= 0 ? chars_[owner_[body]].asleep : proj_asleep_[bone_[body]] != 0;
  }
  int island_find(int group);
  void island_unite(int a, int b);
  void begin_islands();  // every group its own island, for the step
  // Slower than factor x sleep_speed (and its spin, times 0.1 m).
  bool slow(int body, double factor = 1.0) const;
  void set_group_asleep(int group, bool asleep);
  // Wakes at once (mid-step too: a hit on a sleeper is solved with it moving) the island that
  // body's group sleeps in; nothing if it is awake.
  void wake_island(int body);
  // A sleeping articulated character wakes when an awake projectile or a kinematic character's
  // bone comes within reach this step: the substeps do not see it.
  void wake_approached(int c, double dt);
  void count_stillness(double dt);  // each awake group's seconds spent still
  void fall_asleep();  // the step's end: islands that have all been still long enough sleep

  // xpbd_solver.cpp: passes, substeps, joints, damping.
  // Whether group g is slow this step (PhysicsSettings::slow_speed), from its bodies at its start.
  bool slow_group(int g, double dt) const;
  void choose_passes(double dt);  // each group's passes for the step
  void substeps(double dt);       // all of them, unless nothing is left to move
  void substep(double h, double alpha);
  void integrate(double h, double s);
  void derive_velocities(double h);
  void guard_runaways(double h);  // xpbd's bodies: undone if non-finite, else clamped
  void gyroscopic(int body, double h);  // a box's spin over a substep, free of torques
  void solve_character(int c, double h, bool springs, bool backward);
  // A joint of two or three degrees of freedom in one pass: its limits, cone and lacking turns,
  // and (with springs) its muscles.
  void solve_ball(int c, const BallJoint& j, double h, bool springs);
  void damp(double h);
  // Implicit damping d (N m s/rad) of the rate a . (relative spin of bodies p and e): a hinge's
  // about its unit axis, a ball joint's turn along its gradient.
  void damp_turn(int p, int e, const Vec3& a, double d, double h);
  Vec3 inv_inertia_times(int b, const Vec3& v) const {
    // The orientation of the substep's start: XPBD's usual linearisation, and one matrix product.
    return b_.inv_inertia_world[b] * v;
  }
  void refresh_inertia(int b);
  double generalized_inv_mass(int b, const Vec3& r, const Vec3& n) const;
  double angular_inv_mass(int b, const Vec3& n) const;
  // Moves point r2 of body b2 by corr (and r1 of b1 by -corr, by their shares), compliance
  // alpha (already divided by h^2); b1 may be -1 for the static world. Returns the multiplier.
  double positional(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& corr, double alpha,
                    double max_lambda = -1.0);
  // Turns body b2 by the rotation vector corr relative to b1 (b1 turns back by its share).
  double angular(int b1, int b2, const Vec3& corr, double alpha, double max_lambda = -1.0);
  Vec3 point_velocity(int b, const Vec3& r) const { return b_.v[b] + glm::cross(b_.w[b], r); }
  void velocity_impulse(int b1, const Vec3& r1, int b2, const Vec3& r2, const Vec3& impulse);

  // xpbd_contacts.cpp: contacts found and solved in each pass, and their velocity pass.
  void solve_contacts(int pass);  // the contacts of the groups that take this pass
  void solve_static_contacts(int i);  // body i's with the planes, boxes and spheres
  void solve_static_box(int i);       // a box's: patches
  void solve_pairs(int pass);
  void body_pairs(int g0, int g1, int h0, int h1, std::vector<std::pair<int, int>>& out);
  // Narrow phase of two bodies: whether they touch, and unless solve is false, their contact
  // solved.
  bool pair_contact(int i, int j, bool solve = true);
  void contact(int b, const Vec3& point, const Vec3& normal, double depth, double friction,
               int other, const Vec3& other_point);
  // The normal speed (>= 0) a contact of b with other leaves by restitution (BodyDef).
  double bounce(int b, const Vec3& rb, int other, const Vec3& ro, const Vec3& n) const;
  // A patch of count <= 8 points with one normal (a box's face or corners on a box or a plane),
  // solved together from one state with each point taking its share, so that a symmetric hit
  // stays symmetric.
  void contact_patch(int b, int other, const Vec3& normal, int count, const Vec3* on_b,
                     const Vec3* on_other, const double* depth, double friction);
  void contact_velocities(double h);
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

  // articulated.cpp: the articulated solver's state from the character's bodies (a pose, a mode
  // or sleep change), its step, and the bodies from it.
  void step_articulated(double dt);  // every awake articulated character, in order
  void to_articulation(int c);
  bool articulation_step(int c, double h);  // false: the step was undone (it ran away)
  void set_drives(int c);  // the muscles' and the root's drives for the step
  // The runaway guard for an articulation's step, from its root pose x0, q0 and flexions before;
  // false: the step was undone (and, if only too fast, taken again slower).
  bool guard_articulation(int c, double h, const Vec3& x0, const Quat& q0);
  void push_free_bodies(int c);  // what the step gave the projectiles and others it touched
  void from_articulation(int c);
  void prescribe_animated(int c);  // chains of weight 0 follow the clip
  // The index in character c's step of body j as a free body (a projectile, an animated bone
  // of a kinematic character, or another articulated character's bone), added if new.
  int free_body(int c, int j, double h);
  FreeBody free_body_now(int j, double h) const;  // body j as a free body, as it is now

  // articulated_contacts.cpp: an articulated character's contact candidates for its step.
  void articulation_contacts(int c, double h);
  // Each bone's candidates among many (near_candidates): all, or a list per bone, in order.
  struct NearLists {
    bool all = true;
    std::vector<int> start, items;  // (bones + 1) offsets into items
    int size(int bone) const { return start[bone + 1] - start[bone]; }
    int item(int bone, int k) const { return items[start[bone] + k]; }
    void build(int bones, std::vector<std::pair<int, int>>& pairs);  // (bone, item) pairs
  };
  void near_candidates(int c, double h);
  void meet_others(int c);  // others_: the characters whose bones c's step meets
  // Character c's candidate contacts with the static world (the ground, planes, boxes, spheres),
  // appended to out with keys below static_keys(its bones).
  void static_contacts(int c, double h, std::vector<ArticulationContact>& out);
  std::uint64_t static_keys(int bones) const;
  void projectile_contacts(int c, int bone, double h);
  void character_contacts(int c, int bone, double h);  // other characters' bones
  void self_contacts(int c, int bone, double h);
  // Touched articulated characters' own supports (static contacts), as bone -1 rows.
  void support_contacts(int c, double h);
  void predict_free_bodies(int c, double h);
  // A touch (gap within the contact margin) of c's bones with body j: j's island wakes and
  // joins c's.
  void touch(int c, int j, double gap);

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
  // Sleeping islands: the island each sleeping group (a character, or a projectile) fell asleep
  // with (-1 awake); a union-find forest of the groups that touched this step, and scratch.
  std::vector<int> group_of_;  // (bodies) group
  std::vector<int> sleep_island_, island_root_;
  std::vector<char> island_ready_;
  std::vector<Contact> contacts_;
  std::vector<char> fast_;                 // (bodies) swept this substep (xpbd_ccd.cpp)
  std::vector<SweptContact> swept_;        // this substep's
  std::vector<Vec3> swept_lo_, swept_hi_;  // scratch: find_swept's broad phase
  std::vector<int> swept_of_;
  std::vector<std::pair<int, int>> swept_pairs_;
  // scratch: solve_pairs' broad phase (overlapping groups, then bodies of a pair of groups)
  std::vector<std::pair<int, int>> group_pairs_, bodies_near_;
  std::vector<Vec3> pair_lo_, pair_hi_;
  std::vector<int> pair_of_, sweep_order_;
  NearLists near_proj_, near_bones_, near_self_;  // (articulated) projectiles, others' bones, own
  std::vector<int> near_body_;  // near_bones_' items: their bodies
  NearLists reach_near_;        // (reach_) the characters whose reach boxes meet each one's
  std::vector<double> wake_reach_;  // scratch, wake_approached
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
  long long steps_ = 0;  // steps taken: time is counted, not summed, so that it does not drift
  int runaway_body_ = -1;
  Runaway runaway_bound_ = Runaway::non_finite;
  // The step's planes (collect_planes()).
  std::vector<PlaneShape> all_planes_;
  std::vector<int> kinematic_;          // the characters in kinematic mode, for a step
  std::vector<int> others_;             // the characters whose bones a character's step meets
  // Each articulated character's bones' box at the step's start, and the reach of their speeds
  // over the step, in character order: one small array that a crowd's pair tests scan.
  struct CharacterBox {
    Vec3 lo, hi;
    int character;
  };
  std::vector<CharacterBox> reach_;
  // (bones) static_contacts()' reach of each bone of the character it last ran for: that
  // character's articulation_contacts() reads it before the next call (for a character it
  // touches) overwrites it.
  std::vector<double> slack_;
  std::vector<ArticulationContact> support_;  // scratch
  std::vector<char> near_;                    // scratch, (bones)
  std::vector<Articulation::BoneImpulse> bone_impulses_;  // scratch
};

}  // namespace sinew
