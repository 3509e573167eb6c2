// A character's skeleton as one articulated rigid body in reduced coordinates: the root bone's
// pose and velocity (6 degrees of freedom) and one flexion angle a tendon. Each bone is a rigid
// body joined at its parent's end: a bone with a joint of one or two degrees of freedom turns by
// them (rig.bone_dofs, in that order, each axis carried by the parent and the joint's earlier
// ones, as update_bones() composes them: a massless frame between, as two hinges in one body in
// MuJoCo); a joint of three is a ball (its rotation a quaternion, its velocities the relative
// spin along three axes its parent carries, so that no pose of it is singular, as three hinges
// are where the twist's axis meets the first; its flexions are the rotation decomposed into its
// turns, ball_joint.hpp); the other bones are welded. Joints therefore hold exactly, by
// construction, with no solver passes.
//
// A step is semi-implicit Euler on the joint-space equations of motion M(q) u' = tau - C(q, u):
// M by the composite rigid body algorithm, C (velocity products and gravity) by a recursive
// Newton-Euler pass, and M factored as L^T D L with the tree's own sparsity (Featherstone 2005,
// "Efficient factorization of the joint-space inertia matrix for branched kinematic trees").
// Joint springs and dampers (the muscles) are implicit in M, so that a spring of any stiffness
// is stable at any step length (a spring at its cap, gravity and the velocity terms are
// explicit); so are a joint's limit, while the joint is at it or passes it in the step (a stiff
// spring that carries the limit's torque along the chain through the factors), prescribed
// (animated) joints, and the root's drive. Contacts and joints near a limit are velocity
// constraints solved speculatively (a gap may close within the step, no more), as in Box2D
// (Catto 2013, "Continuous Collision"), by projected Gauss-Seidel on their coupled effective
// masses, the Delassus matrix J M^-1 J^T. A joint's cone (its first two flexions held to
// f1^2 + f2^2 <= cone^2) is such a constraint too.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "ball_joint.hpp"

namespace sinew {

struct PlaneShape;

// A bone's rigid body: mass and capsule. Its local frame has +x along the bone.
struct BoneBody {
  double mass = 1.0;     // kg, > 0
  Vec3 inertia{1.0};     // kg m^2 about the centre, principal (local axes), > 0
  double radius = 0.05;  // m, capsule radius
};

// Each bone's capsule radius, world units: given[b] (when > 0), else the bone's radius attribute,
// else its thickest relaxed muscle, else its thickest neighbour's, else the format's default
// muscle radius (0.05); model radii are scaled by scale. Fails on a non-finite radius.
Result<std::vector<double>> capsule_radii(const Rig& rig, std::span<const double> given, double scale);

// Each bone's body: a capsule of the bone's length (scaled) and its radius at density (kg/m^3),
// with the inertia of a solid cylinder of the bone's length (axis x, then the two across).
std::vector<BoneBody> capsule_bodies(const Rig& rig, double scale, std::span<const double> radii,
                                     double density);

// One tendon's joint drive over a step: an implicit spring-damper toward target, whose spring
// torque is capped on each side (the muscles' strength).
struct JointDrive {
  double target = 0.0;     // rad, flexion
  double stiffness = 0.0;  // N m/rad, >= 0
  // N m, >= 0: the largest torques toward more flexion and toward less (none by default)
  double flex_max = std::numeric_limits<double>::infinity();
  double ext_max = std::numeric_limits<double>::infinity();
  double damping = 0.0;    // N m s/rad, >= 0, against the joint's rate, uncapped
  // N m s/rad, >= 0, against the joint's rate while the spring is within its caps (a muscle
  // pulling with all its strength adds none)
  double spring_damping = 0.0;
};

struct ArticulationSettings {
  Vec3 gravity{0.0, -9.81, 0.0};  // m/s^2
  int iterations = 8;             // projected Gauss-Seidel passes over limits and contacts
  double contact_margin = 0.02;   // m: gaps narrower than this are contacts (speculative)
  double limit_margin = 0.02;     // rad: joints nearer a limit than this get a limit row
  // A joint at a limit, or passing it in the step, is held there by an implicit spring whose
  // stiffness is this times the joint's inertia over h^2 (0: by Gauss-Seidel rows alone).
  double limit_lock = 100.0;
  double correction = 0.2;        // share of a penetration or limit overrun undone a step
  double max_push = 1.0;          // m/s (rad/s for limits): the fastest an overrun is undone
  // Rolling resistance: a torque against a touching bone's rolling on what it touches, of up to
  // this times the bone's radius times the contact's normal force (0: none).
  double rolling_friction = 0.0;
};

// A contact of a step: a point on a bone's capsule and the unit normal along which it is pushed
// (away from what it touches), with the gap between them (m, < 0 overlapping). The other side is
// the static world, another bone of the same articulation (self-collision) or one of the step's
// free bodies; either is pushed back along -normal at other_point.
// With bone -1, the contact is the free body's alone, with the static world (its support): the
// step solves it along with its own contacts, so that they push the body as it will be held, and
// counts nothing of it in the body's velocity or impulse (the body's own step solves it again).
struct ArticulationContact {
  int bone = 0;
  Vec3 point{0.0};
  Vec3 normal{0.0, 1.0, 0.0};
  double gap = 0.0;
  double friction = 0.8;  // Coulomb coefficient
  int other_bone = -1;    // a bone of the articulation, or -1
  int body = -1;          // an index into the step's free bodies, or -1
  Vec3 other_point{0.0};  // on the other bone or body, world
  double bounce = 0.0;    // m/s: the separating speed it must leave at least (restitution)
  // Names the contact from one step to the next (its multipliers start from last step's); two
  // contacts of a step must not share one.
  std::uint64_t key = 0;
};

class Articulation;

// A free body that a step's contacts may push: a rigid one (a projectile), or a bone of another
// articulation (Articulation::free_body). The step reads velocity and spin as they will be
// without contacts this step, and adds the impulse it gave the body to impulse and
// angular_impulse. A rigid body's velocity and spin it leaves as the contacts make them; a bone's
// it leaves, for its articulation's apply_impulses() to answer the impulses.
struct FreeBody {
  Vec3 center{0.0};
  Vec3 velocity{0.0}, spin{0.0};
  double inv_mass = 0.0;              // 1/kg, 0: immovable
  glm::dmat3 inv_inertia{0.0};        // world, 1/(kg m^2)
  // A bone of this articulation instead: contacts on it, and on others of its bones, move the
  // articulation's degrees of freedom, coupled through its inertia (J M^-1 J^T).
  Articulation* tree = nullptr;
  int tree_bone = -1;
  Vec3 impulse{0.0}, angular_impulse{0.0};  // N s, and N m s about center
};

class Articulation {
 public:
  // The rig's bones with the given bodies, scaled by scale (> 0) from model units to metres.
  // Bone 0 must be the only root. Flexion is measured from the rest pose, as State::flexion.
  static Result<Articulation> build(const Rig& rig, double scale, std::span<const BoneBody> bodies);

  int bone_count() const { return static_cast<int>(parent_.size()); }
  int tendon_count() const { return static_cast<int>(axis_.size()); }
  int dof_count() const { return static_cast<int>(lambda_.size()); }  // 6 + tendons
  // A tendon's degree of freedom: its row in mass_matrix() and velocities() (a ball's three rows
  // are its relative spin along its rest frame's axes, in the order of its tendons' rows).
  // The joints' degrees of freedom follow the tendons' declaration order, a joint's together in its order
  // (rig.bone_dofs) where its first is declared (so a hinge-only rig's are the tendons' own), or,
  // if that puts one before a degree of freedom of a bone above it, bone by bone.
  int dof(int tendon) const { return 6 + slot_[tendon]; }

  // The pose: the root bone's centre (m) and rotation (from its local frame), each tendon's
  // flexion (rad); velocities: the root centre's (m/s), its spin (rad/s), flexion rates (rad/s),
  // by tendon.
  void set_pose(const Vec3& root_center, const Quat& root_rotation, std::span<const double> flexion);
  void set_velocity(const Vec3& root_velocity, const Vec3& root_spin, std::span<const double> rates);
  // All the generalized velocities at once, in dof() order (velocities()' own).
  void set_velocities(std::span<const double> u);
  // A ball's spin relative to its parent (world, rad/s), in place of what its turns' rates gave
  // it: exact at any pose, where rates lose what their axes do not span near gimbal lock. A bone
  // whose joint is not a ball is left as it is.
  void set_joint_spin(int bone, const Vec3& spin);
  // A fixed root holds its pose whatever acts on it (a chain pinned to the world); its
  // velocities are zeroed.
  void set_fixed_root(bool fixed);
  bool fixed_root() const { return fixed_root_; }

  // One step of h seconds. drives: one a tendon, or empty (no drives). contacts: the candidates
  // (a candidate whose gap stays wider than the contact margin this step makes no row), whose
  // free bodies are bodies.
  void step(double h, const ArticulationSettings& settings, std::span<const JointDrive> drives,
            std::span<const ArticulationContact> contacts, std::span<FreeBody> bodies = {});
  // The root's drive for the next step: an implicit spring-damper pulling the root bone toward
  // a pose, its torque capped (a game ragdoll's balance, or a root partly animated).
  struct RootDrive {
    Vec3 center{0.0};
    Quat rotation{1, 0, 0, 0};
    double stiffness = 0.0, damping = 0.0;                // N/m, N s/m
    double angular_stiffness = 0.0, angular_damping = 0.0;  // N m/rad, N m s/rad
    double max_torque = std::numeric_limits<double>::infinity();  // N m
  };
  void set_root_drive(const RootDrive& drive) { root_drive_ = drive; }
  // Prescribed motion (animated bones): from the next step on, the root's pose, or a tendon's
  // flexion, reaches the given one at each step's end exactly, whatever acts on it, and the
  // rest of the body responds to that motion. Off again with on = false.
  void prescribe_root(bool on, const Vec3& center = Vec3(0.0), const Quat& rotation = Quat(1, 0, 0, 0));
  void prescribe(int tendon, bool on, double flexion = 0.0);

  // An impulse (N s) at a world point on bone b, taking effect at once.
  void apply_impulse(int bone, const Vec3& point, const Vec3& impulse);
  // The inverse inertia that world point p on bone b sees now, J M^-1 J^T for forces along the
  // world axes there (its prescribed degrees of freedom held; m/s per N s, symmetric): what
  // apply_impulse(b, p, j) changes that point's velocity by is this times j.
  glm::dmat3 point_inverse_mass(int bone, const Vec3& p);
  // Impulses at bones' centres, and angular impulses (N m s), taking effect at once, together.
  struct BoneImpulse {
    int bone = 0;
    Vec3 impulse{0.0}, angular{0.0};
  };
  void apply_impulses(std::span<const BoneImpulse> impulses);
  // Bone b as a free body for another articulation's step (two characters touching): its centre,
  // velocity and spin now, and this articulation as its tree (its prescribed degrees of freedom
  // held). What that step gives the body's impulse and angular_impulse, apply_impulses() then
  // gives this articulation; nothing may change it in between.
  FreeBody free_body(int bone);

  double flexion(int tendon) const { return theta_[slot_[tendon]]; }
  double flexion_rate(int tendon) const { return turn_rate(slot_[tendon]); }
  // A tendon's turning axis in the world at the current pose (unit), carried by its joint's
  // earlier degrees of freedom: a joint's spin relative to its parent is the sum of its rates
  // times these (for a ball, while its gradients are not held near gimbal lock).
  Vec3 dof_axis(int tendon) const;
  Vec3 center(int bone) const { return x_[bone]; }
  Quat rotation(int bone) const { return q_[bone]; }
  Vec3 velocity(int bone) const { return v_[bone]; }        // of the centre, m/s
  Vec3 spin(int bone) const { return w_[bone]; }            // rad/s
  Vec3 half_axis(int bone) const { return half_[bone] * rot_[bone][0]; }  // centre to end, m
  Vec3 start(int bone) const { return x_[bone] - half_axis(bone); }  // at its parent's end
  Vec3 end(int bone) const { return x_[bone] + half_axis(bone); }
  double radius(int bone) const { return radius_[bone]; }
  int parent(int bone) const { return parent_[bone]; }
  double mass(int bone) const { return mass_[bone]; }
  Vec3 inertia(int bone) const { return inertia_[bone]; }  // kg m^2, local principal

  double kinetic_energy() const;                  // J
  Vec3 momentum() const;                          // kg m/s
  Vec3 angular_momentum(const Vec3& about) const; // kg m^2/s
  Vec3 center_of_mass() const;                    // m

  // From now on this articulation uses other's working arrays (a step's constraint rows and
  // Delassus matrix, and the subtree sums of each inertia computation, in step(), impulses and
  // free_body(); none outlasts the call that fills it), so that articulations used one after
  // another on one thread (a world's characters) keep one set warm in the cache rather than
  // each its own. Never for articulations used at the same time on different threads. A copy
  // of either gets its own again; a move hands its set over.
  void share_work(Articulation& other) { work_.share(other.work_); }
  // The poses from the present velocities over h, as a step ends them (semi-implicit Euler;
  // prescribed ones exactly): for a step taken again at other velocities (the runaway guard).
  void integrate(double h);

  // The joint-space inertia matrix at the current pose (dof_count()^2, row-major, in dof()
  // order; a fixed root's block is the identity): for tests.
  std::vector<double> mass_matrix() const;
  // The generalized velocities: root velocity, root spin, then the joints' rates in dof() order.
  std::span<const double> velocities() const { return u_; }

 private:
  void kinematics();                   // bones' poses, velocities and bias accelerations
  // kinematics()'s velocities and bias accelerations alone, at the poses it left (the same
  // arithmetic): after a change of the velocities alone (articulation_momentum.cpp).
  void spin_and_speed();
  // Bone b's velocity, spin and bias accelerations from its parent's, with its spin w and spin
  // bias alpha through its joint: rp from the parent's centre to its end, rc from the joint to
  // b's centre (kinematics() and spin_and_speed() both).
  void carry_motion(int b, const Vec3& rp, const Vec3& rc, const Vec3& w, const Vec3& alpha);
  // kinematics() for bone b of a joint of several degrees of freedom: its rotation, and its
  // axes' world directions and their share of its spin w and bias acceleration alpha.
  void turn_joint(int b, Vec3& w, Vec3& alpha);
  void ball_kinematics(int b, Vec3& w, Vec3& alpha);  // turn_joint()'s for a ball
  void build_balls(const Rig& rig);  // build()'s for the balls (balls_, ball_slot_)

  // A joint of three degrees of freedom (articulation_ball.cpp): its end bone, its turns (in
  // the rest model frame, ball_joint.hpp), its rest frame (bone-local to model), its rotation
  // relative to its parent's (bone-local rest frame), and the turns' axes as the flexions carry
  // them and their gradients (bone-local rest frame, by turn).
  struct Ball {
    int bone = -1;
    BallJoint joint;
    Quat rest{1, 0, 0, 0}, q{1, 0, 0, 0};
    std::array<Vec3, 3> carried{}, gradient{};
  };
  // (slots) The ball a turn belongs to and its place there, -1 for a hinge's.
  int ball_of(int s) const { return ball_slot_[s]; }
  // The ball's rotation from flexions (theta_), or its flexions, axes and gradients from its
  // rotation (decompose(): of its two solutions, the one less past the limits, then nearer the
  // flexions it had; its rotation is then composed again from them).
  void ball_from_turns(Ball& ball);
  void turns_from_ball(Ball& ball);
  // A turn's rate (its flexion's), from the velocities u (dofs; u_ by default).
  double turn_rate(int s, const double* u) const;
  double turn_rate(int s) const { return turn_rate(s, u_.data()); }
  // A turn's inertia: M's diagonal entry for a hinge, for a ball's turn the inertia its axis
  // sees, c^T M c.
  double turn_inertia(int s) const;
  // Adds value times the turn's row (d rate / d u) into row, a vector over the dofs.
  void add_turn_row(int s, double value, double* row) const;
  // Adds value times the turn's row's outer product into M (an implicit spring on its flexion).
  void add_turn_stiffness(int s, double value);
  static Quat local_turn(const Ball& ball, const TurnQuats& turns);  // its rotation of those turns
  // The ball's rotation its prescribed turns give it (its others where they are).
  Quat prescribed_ball(const Ball& ball) const;
  void composite(const Vec3& gravity); // subtree inertias, bias forces, M (lower triangle)
  void factor();                       // M -> L^T D L in place
  void solve(double* x) const;         // x <- M^-1 x with the factored M
  void backward(double* x) const;      // x <- L^-T x, M = L^T D L: solve()'s first half
  // backward()'s steps for count joint dofs (>= 6): order's, each after its descendants, or
  // without order all of them, the last first.
  void backward_hinges(const int* order, int count, double* x) const;
  void backward_root(double* x) const;          // its steps for the root's six, after the hinges'
  // Prescribed degrees of freedom out of M (before factor()): their rows and columns become the
  // identity's, and, given a right-hand side rhs, their velocities move into it (rhs: theirs,
  // the others' less M's column times them). Returns whether any is prescribed.
  bool decouple_prescribed(double* rhs);
  // J^T of a force along dir at world point p on bone b, added into out (dof_count()).
  void point_jacobian(int bone, const Vec3& p, const Vec3& dir, double* out) const;
  void angular_jacobian(int bone, const Vec3& torque, double* out) const;  // of a torque on b
  // M at the current pose, prescribed degrees of freedom decoupled, factored into m_ (once
  // until the pose or what is prescribed changes): for impulses and another's step.
  void factor_now();
  // L^-T J^T of a force along dir at p on bone b and a torque on it, with the prescribed degrees
  // of freedom held, into out (dof_count(), overwritten): a row's half-solve, after factor_now().
  void half_solved_jacobian(int bone, const Vec3& p, const Vec3& dir, const Vec3& torque, double* out) const;

  // step()'s stages, in order (articulation_step.cpp). The free step: the free bodies' trees
  // factored (returns the largest's dof_count()); bias_ <- M u - h C; the joints' and the root's
  // drives, the limits' locks and the prescribed velocities (returns whether any) implicit in M
  // and bias_; then M factored and u_ <- M^-1 bias_ (returns M's largest diagonal entry).
  int factor_trees(std::span<FreeBody> bodies);
  void free_step_rhs(double h);
  void drive_joints(double h, std::span<const JointDrive> drives);
  void drive_root(double h);
  void lock_limits(double h, const ArticulationSettings& set);
  bool hold_prescribed(double h);
  double solve_free_step();
  // The constraint rows, counted in rows: a contact's normal and friction rows, and a limit's;
  // add_row() appends one, warm-started, and returns its J (dof_count(), zeroed).
  double* add_row(int& rows, double target, double friction, int normal, int chain, int chain2,
                  std::uint64_t key);
  void contact_rows(int& rows, double h, const ArticulationSettings& set,
                    std::span<const ArticulationContact> contacts, std::span<FreeBody> bodies,
                    bool any_prescribed, int tree_dofs);
  // Row r's free body, pushed along f at contact c's other point and turned by torque.
  void body_row(int r, const ArticulationContact& c, const FreeBody& body, const Vec3& f,
                const Vec3& torque, int tree_dofs);
  // The last row's J, j, with the prescribed degrees of freedom's part moved to its target.
  void given_motion(double* j, bool any_prescribed);
  void limit_rows(int& rows, double h, const ArticulationSettings& set);
  // After the passes: the turns the rows' impulses would carry past a limit that has no row (a
  // contact's friction spinning a thin twist) get one, and the rows are solved again, once.
  void late_limit_rows(int& rows, double h, const ArticulationSettings& set,
                       std::span<const FreeBody> bodies, double largest, int tree_dofs);
  // A limit's row, its key by slot and side.
  void limit_row(int& rows, int t, int side, double gap, double h, const ArticulationSettings& set);
  void cone_rows(int& rows, double h, const ArticulationSettings& set);
  // The rows' supports, y = L^-T J^T and D^-1 y; then A = J M^-1 J^T, the rows' speeds J u
  // with the warm start's multipliers, and projected Gauss-Seidel on the multipliers.
  void half_solve_rows(int rows);
  void delassus(int rows, double largest, int tree_dofs);
  void row_speeds(int rows, std::span<const FreeBody> bodies);
  void gauss_seidel(int rows, int iterations);
  // The multipliers' impulses into u_ and the free bodies, kept by key for the next step; then
  // the new positions.
  void apply_rows(int rows, std::span<FreeBody> bodies);
  void rows_impulse(int rows, std::vector<double>& out);  // out <- J^T lambda (dofs)
  void keep_warm(int rows);
  // Momentum kept (articulation_momentum.cpp): the momenta before the step, and after the new
  // positions the root's velocity corrected so that the bodies' momentum and angular momentum
  // are what gravity, the root's drive and the contacts gave them.
  void momentum_before();
  void keep_momentum(double h, const Vec3& gravity);
  // M's diagonal entry k.
  double& diagonal(int k) { return m_[static_cast<std::size_t>(k) * dof_count() + k]; }

  // Model, (bones) unless marked. A joint's degrees of freedom are consecutive, first to last in
  // its order; (slots) is by degree of freedom less the root's six (k - 6).
  std::vector<int> parent_;       // parent bone, -1 for the root (bone 0)
  std::vector<int> dof_;          // its joint's first degree of freedom, or -1 (welded, root)
  std::vector<int> dofs_;         // its joint's count of them, 0 to 3
  std::vector<int> chain_;        // the last degree of freedom that moves it (5 for the root)
  std::vector<double> mass_;      // kg
  std::vector<Vec3> inertia_;     // kg m^2, local principal
  std::vector<double> half_;      // m, half the bone length
  std::vector<double> radius_;    // m
  std::vector<Quat> weld_;        // parent-local to bone-local frame at zero flexion
  std::vector<Quat> weld_axis_;   // a hinge's weld times its axis (a pure quaternion), else 0
  std::vector<Vec3> axis_;        // (slots) turning axis in the end bone's local frame
  std::vector<double> lo_, hi_;   // (slots) flexion limits, rad
  std::vector<int> slot_;         // (tendons) its slot: dof(t) - 6
  std::vector<int> cone_slot_;    // (cones) the slot of the joint's first degree of freedom
  std::vector<double> cone_;      // (cones) rad
  std::vector<int> lambda_;       // (dofs) parent degree of freedom, -1 for the first
  // (dofs) a degree of freedom's joint ancestors (those >= 6), parent first:
  // anc_[anc_start_[k] .. anc_start_[k + 1]), by ancestors(k)
  std::vector<int> anc_start_, anc_;
  std::span<const int> ancestors(int k) const {
    return {anc_.data() + anc_start_[k], static_cast<std::size_t>(anc_start_[k + 1] - anc_start_[k])};
  }
  std::vector<int> dof_bone_;     // (dofs) the bone a joint's dof turns, -1 for the root's six
  std::vector<Ball> balls_;
  std::vector<int> ball_slot_;    // (slots) 3 x its ball + its place there, or -1

  // State: the root's centre and rotation, flexions (slots), generalized velocities (dofs); a
  // ball's rotation (balls_), of which its flexions are derived.
  Vec3 root_x_{0.0};
  Quat root_q_{1, 0, 0, 0};
  std::vector<double> theta_, u_;

  // Derived each step, (bones): pose, rotation matrix, velocities, bias accelerations (those of
  // the velocities alone), world inertia, subtree sums about the root centre.
  std::vector<Vec3> x_, v_, w_, acc_, alpha_;
  std::vector<Quat> q_;
  std::vector<glm::dmat3> rot_, inertia_world_;
  std::vector<Vec3> axis_world_;  // (dofs) a joint's turning axis, world (the root's six: 0)
  std::vector<Vec3> joint_;       // (bones) joint point, world
  // M, then its factors (factor()), on the tree's pattern alone, each row's entries side by side
  // in the order factor() and the solves walk them: the root's six rows first (6 x 6, row-major,
  // their lower triangle), then each joint degree of freedom k's: its diagonal, its joint
  // ancestors' entries in ancestors(k)'s order, the root's six (0 to 5). An ancestor up[m] of k
  // has the ancestors up[m+1..), so its row lines up with k's from k's entry 1 + m on, and
  // factor()'s update of it by k's row is one contiguous run. m_[row x dofs + column] is M's
  // entry there (either triangle, on the pattern).
  struct TreeMatrix {
    std::vector<double> v;
    std::vector<int> start;  // (dofs) where a row begins in v
    std::vector<int> depth;  // (dofs) a joint degree of freedom's count of joint ancestors
    std::vector<int> at;     // (dofs^2) an entry's place in v, by M's dense index; -1 off the pattern
    double& operator[](std::size_t i) { return v[static_cast<std::size_t>(at[i])]; }
    double operator[](std::size_t i) const { return v[static_cast<std::size_t>(at[i])]; }
    double* row(int k) { return v.data() + start[k]; }
    const double* row(int k) const { return v.data() + start[k]; }
  };
  // Entry (k + i, k + j), j <= i, of a ball's 3 x 3 block, its first degree of freedom k: each
  // of its three is the next one's parent, so row k + i holds k + j i - j places after its diagonal.
  double& ball_block(int k, int i, int j) { return m_.row(k + i)[i - j]; }
  double ball_block(int k, int i, int j) const { return m_.row(k + i)[i - j]; }
  // m_'s shape for this tree (build()'s, after anc_), its entries zero.
  void shape_matrix();
  TreeMatrix m_;
  std::vector<double> inv_diag_;  // (dofs) 1 / D, by factor()
  std::vector<double> bias_;  // (dofs) C(q, u)
  std::vector<double> scratch_;  // (dofs)
  bool fixed_root_ = false;
  bool factored_ = false;  // m_ holds factor_now()'s factors
  // The working arrays of composite() and of step(): nothing in them outlasts the call that
  // fills it, so articulations used one after another (share_work()) may share one set.
  struct Work {
    // composite(), (bones)
    std::vector<Vec3> moment_;  // (dofs) turning axis x (joint - root centre)
    std::vector<double> sub_mass_;
    std::vector<Vec3> sub_first_, sub_force_, sub_torque_;  // m r, bias force and its torque
    std::vector<glm::dmat3> sub_inertia_;
    // Constraint rows of a step: Jacobian, its transforms, bounds and state, (rows x dofs) and
    // (rows).
    std::vector<double> row_j_, row_y_;  // J, and L^-T J^T (M = L^T D L)
    std::vector<double> row_yd_;         // D^-1 L^-T J^T
    std::vector<int> row_support_, row_support_size_;  // (rows x dofs), (rows): J's nonzeros
    std::vector<double> delassus_;       // (rows x rows) J M^-1 J^T
    std::vector<double> row_speed_;      // (rows) J u during the passes
    std::vector<double> row_inv_diag_;   // (rows) 1 / A's diagonal, 0 for a dropped row
    std::vector<double> row_diag_, row_target_, row_lambda_, row_mu_;
    std::vector<int> row_normal_;  // friction rows: the normal row bounding them, else -1
    std::vector<int> row_chain_, row_chain2_;  // the row's last degrees of freedom (its support)
    std::vector<std::uint64_t> row_key_;  // its constraint's key (warm_)
    // A row's free body (-1: none), and the body's velocity and spin per unit multiplier; for a
    // bone of another articulation, its tree and L^-T J^T there (rows x the largest tree's dofs).
    std::vector<int> row_body_;
    std::vector<const Articulation*> row_tree_;
    std::vector<char> row_counted_;  // its impulse counts on its body (not a body's own support)
    std::vector<double> row_z_;
    std::vector<Vec3> row_body_dir_, row_body_arm_, row_body_dv_, row_body_dw_;
  };
  // Its own Work (made at first use), or one shared by share_work(); a copy of an articulation
  // gets its own, one assigned over keeps its own, and a move hands it over.
  class WorkRef {
   public:
    WorkRef() = default;
    WorkRef(const WorkRef&) {}
    WorkRef& operator=(const WorkRef&) { return *this; }
    WorkRef(WorkRef&&) noexcept = default;
    WorkRef& operator=(WorkRef&&) noexcept = default;
    Work& operator*() {
      if (!work_) work_ = std::make_shared<Work>();
      return *work_;
    }
    void share(WorkRef& other) {
      static_cast<void>(*other);  // (made now, if it was not yet)
      work_ = other.work_;
    }

   private:
    std::shared_ptr<Work> work_;
  };
  WorkRef work_;
  // Last step's multipliers by key, sorted: contacts' (key x 3 + direction) and limits'.
  std::vector<std::pair<std::uint64_t, double>> warm_, warm_next_;
  RootDrive root_drive_;
  // A step's momenta before it (about the centre of mass then), and what acted from outside on
  // the root's six degrees of freedom: the contacts' impulses and the root drive's terms (the
  // drive's impulse is drive_rhs_ - drive_diag_ x the new velocity).
  Vec3 momentum0_{0.0}, angular0_{0.0}, com0_{0.0}, root0_{0.0};
  double outside_[6] = {}, drive_diag_[6] = {}, drive_rhs_[6] = {};
  bool touches_fixed_ = false;  // a contact row this step with the ground or an immovable body
  std::vector<char> locked_;  // (slots) held at a limit this step
  std::vector<char> stiff_;   // (slots) driven this step more stiffly than its inertia holds
  std::vector<char> limit_row_;  // (slots) has a limit row this step
  // (dofs) prescribed, and the velocity that reaches the prescribed pose this step; the pose
  std::vector<char> prescribed_;
  std::vector<double> prescribed_u_;
  Vec3 prescribed_x_{0.0};
  Quat prescribed_q_{1, 0, 0, 0};
  std::vector<double> prescribed_theta_;  // (slots)
  std::vector<char> prescribed_turn_;     // (slots) prescribed by prescribe()
};

// Candidate contacts of the bones with the planes, plane by plane: each bone's end, and its start
// where its parent's end does not cover it (the root's, or a child thicker than its parent:
// static_contacts.hpp), appended to out with keys below planes x bones x 2; those with a gap
// wider than max_gap (m) are left out. Their friction is the plane's combined with the bone's
// own in friction (bones), or without it the plane's as given.
void plane_contacts(const Articulation& a, std::span<const PlaneShape> planes,
                    std::vector<ArticulationContact>& out,
                    double max_gap = std::numeric_limits<double>::infinity(),
                    std::span<const double> friction = {});

}  // namespace sinew
