// Physical checks of the ragdoll world: analytic free fall, resting contact, conservation of
// momentum, rigid bones, joint limits and hinges that hold, muscles that hold and recover.
#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "sinew/physics/world.hpp"
#include "sinew/io/xml.hpp"
#include "box_util.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::corner_depth;
using test::load_or_fail;
using test::models_dir;
using test::rig_from;

std::shared_ptr<const Rig> human() { return load_or_fail(models_dir() + "/human.xml"); }

const char* kStickXml = R"(<skeleton name="stick" version="1">
  <bone id="stick" start="0 0 0" end="1 0 0"/>
</skeleton>)";

// No ground and no gravity: bodies in free space.
PhysicsSettings free_space() {
  PhysicsSettings s = test::physics_settings();
  s.ground = false;
  s.gravity = Vec3(0.0);
  return s;
}

// Largest distance between a child's start and its parent's end, over the body.
double worst_joint_gap(const World& w, int c) {
  const Rig& r = w.skeleton(c).rig();
  double worst = 0.0;
  for (int b = 0; b < r.bone_count(); ++b) {
    const int p = r.bone_parent[b];
    if (p >= 0) worst = std::max(worst, glm::length(w.bones(c)[b].start - w.bones(c)[p].end));
  }
  return worst;
}

// Worst excursion past a joint limit, degrees (0 when all are within).
double worst_limit_excess(const World& w, int c) {
  const Rig& r = w.skeleton(c).rig();
  const State& s = w.character_state(c);
  double worst = 0.0;
  for (int t = 0; t < r.tendon_count(); ++t) {
    const double angle = joint_angle(r, s, t);
    worst = std::max({worst, (r.tendon_min_angle[t] - angle) * kRadToDeg,
                      (angle - r.tendon_max_angle[t]) * kRadToDeg});
  }
  return worst;
}

// Worst angle between a joint's rotation and the one its reported flexions compose (the core's
// update_bones: its parent's, turned by each degree of freedom in order), degrees: a hinge's
// tilt off its axis, a ball joint's turn that it lacks.
double worst_hinge_tilt(const World& w, int c) {
  const Rig& r = w.skeleton(c).rig();
  const State& s = w.character_state(c);
  double worst = 0.0;
  for (int b = 0; b < r.bone_count(); ++b) {
    if (r.bone_parent[b] < 0 || r.bone_dof_count[b] == 0) continue;
    Quat q = s.rotation[r.bone_parent[b]];
    for (int k = r.bone_dof_start[b]; k < r.bone_dof_start[b] + r.bone_dof_count[b]; ++k) {
      const int t = r.bone_dofs[k];
      q = glm::normalize(q * axis_angle(r.tendon_axis[t], s.flexion[t]));
    }
    const Quat d = q * glm::conjugate(s.rotation[b]);
    worst = std::max(worst, 2.0 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w)) * kRadToDeg);
  }
  return worst;
}

// A world moves (its state with it) and does not copy: a moved world steps on exactly as the
// one it was moved from would have.
static_assert(std::is_nothrow_move_constructible_v<World> && std::is_nothrow_move_assignable_v<World>);
static_assert(!std::is_copy_constructible_v<World> && !std::is_copy_assignable_v<World>);
TEST(PhysicsWorld, AMovedWorldStepsOnAsBefore) {
  auto make = [] {
    World w{test::physics_settings()};
    CharacterDef def;
    def.body.translation = Vec3(0, 0.5, 0);
    EXPECT_TRUE(w.add_character(human(), def).ok());
    def.body.translation = Vec3(0.0, 0.5, 2.0);
    EXPECT_TRUE(w.add_character(human(), def).ok());  // (the second shares the first's work)
    BodyDef ball;
    ball.position = Vec3(0.3, 2.0, 0.0);
    EXPECT_TRUE(w.add_body(ball).ok());
    return w;
  };
  World a = make(), b = make();
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(a.step().ok() && b.step().ok());
  World c = std::move(b);
  World d{test::physics_settings()};
  d = std::move(c);
  for (int k = 0; k < 60; ++k) ASSERT_TRUE(a.step().ok() && d.step().ok());
  EXPECT_EQ(a.state_hash(), d.state_hash());
  EXPECT_EQ(d.character_count(), 2);
  EXPECT_EQ(d.projectile_count(), 1);
}

// The articulated solver is the default, and it takes one tree: a rig with two roots is refused
// with the fix (xpbd), which then takes it and drops both bones as free bodies.
TEST(PhysicsWorld, TheDefaultSolverIsArticulatedAndTwoRootsNeedXpbd) {
  EXPECT_EQ(PhysicsSettings{}.solver, Solver::articulated);
  const auto two = rig_from(R"(<skeleton name="two" version="1">
  <bone id="a" start="0 1 0" end="1 1 0"/>
  <bone id="b" start="0 2 0" end="1 2 0"/>
</skeleton>)");
  ASSERT_NE(two, nullptr);
  World art;
  const Result<int> refused = art.add_character(two, CharacterDef{});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.errors()[0].message.find("bone 'b' is a second root"), std::string::npos);
  EXPECT_NE(refused.errors()[0].message.find("the xpbd solver takes any: solver=\"xpbd\""), std::string::npos);
  EXPECT_EQ(art.character_count(), 0);

  PhysicsSettings set;
  set.solver = Solver::xpbd;
  set.ground = false;
  World xpbd(set);
  ASSERT_TRUE(xpbd.add_character(two, CharacterDef{}).ok());
  const double t = 0.25;
  for (int k = 0; k < 60; ++k) ASSERT_TRUE(xpbd.step().ok());
  // Both roots fall freely, each by g t^2 / 2.
  EXPECT_NEAR(xpbd.bone_center(0, 0).y, 1.0 - 0.5 * 9.81 * t * t, 2e-3);
  EXPECT_NEAR(xpbd.bone_center(0, 1).y, 2.0 - 0.5 * 9.81 * t * t, 2e-3);
}

// A bone's radius attribute is its capsule's radius: a thick stick rests on it, a thin one on its
// own, and a scene's radius still overrides the model's.
TEST(PhysicsWorld, ABonesRadiusAttributeIsItsCapsule) {
  const auto thick = rig_from(R"(<skeleton name="stick" version="1">
  <bone id="stick" start="0 0 0" end="1 0 0" radius="0.2"/>
</skeleton>)");
  ASSERT_NE(thick, nullptr);
  EXPECT_EQ(thick->bone_radius[0], 0.2);
  for (const double scene_radius : {0.0, 0.08}) {
    World w{test::physics_settings()};
    CharacterDef def;
    def.body.translation = Vec3(0, 0.3, 0);
    if (scene_radius > 0) def.radius = {scene_radius};
    const int c = w.add_character(thick, def).value();
    const double expected = scene_radius > 0 ? scene_radius : 0.2;
    EXPECT_EQ(w.bone_radius(c, 0), expected);
    for (int k = 0; k < 240 * 2; ++k) ASSERT_TRUE(w.step().ok());
    EXPECT_NEAR(w.bone_center(c, 0).y, expected, 1e-3);  // resting on its capsule
  }
  World w{test::physics_settings()};
  const int c = w.add_character(rig_from(kStickXml), CharacterDef{}).value();
  EXPECT_EQ(w.bone_radius(c, 0), 0.05);  // no muscles, no attribute: the default
}

// A limp ball-like bone (a capsule 2 cm long, 10 cm thick) sent sliding at 1 m/s: friction
// sets it rolling, and without rolling resistance it rolls on; with it (the default, 0.2) it
// stops, after at least the distance the resistance's torque alone allows from the rolling
// speed (its deceleration is at most rolling_friction x g, m r^2 being below the inertia about
// the touching point).
TEST(PhysicsWorld, RollingResistanceStopsARollingBone) {
  for (const double resistance : {0.0, 0.2}) {
    SCOPED_TRACE(resistance);
    PhysicsSettings set = test::physics_settings();
    set.rolling_friction = resistance;
    World w(set);
    CharacterDef def;
    def.body.translation = Vec3(0, 0.1, 0);
    def.velocity = Vec3(1, 0, 0);
    def.radius = {0.1};
    def.tone = 0.0;  // (alive, the root's drive holds it upright)
    const int c = w.add_character(rig_from(R"(<skeleton name="ball" version="1">
  <bone id="ball" start="0 0 0" end="0.02 0 0"/>
</skeleton>)"), def).value();
    for (int k = 0; k < 24; ++k) ASSERT_TRUE(w.step().ok());  // sliding, then rolling
    const double rolling = w.bone_velocity(c, 0).x, from = w.bone_center(c, 0).x;
    EXPECT_GT(rolling, 0.4);
    for (int k = 0; k < 240 * 2; ++k) ASSERT_TRUE(w.step().ok());
    if (resistance == 0.0) {
      EXPECT_GT(w.bone_velocity(c, 0).x, 0.4);
    } else {
      EXPECT_LT(glm::length(w.bone_velocity(c, 0)), 1e-3);
      EXPECT_GT(w.bone_center(c, 0).x - from, 0.5 * rolling * rolling / (resistance * 9.81));
    }
  }
}

TEST(PhysicsWorld, FreeFallMatchesHalfGTSquared) {
  PhysicsSettings set = test::physics_settings();
  set.ground = false;
  World w(set);
  CharacterDef def;
  def.body.translation = Vec3(0, 10, 0);
  const int c = w.add_character(rig_from(kStickXml), def).value();
  const Vec3 x0 = w.bone_center(c, 0);
  const int steps = 240;  // one second
  for (int k = 0; k < steps; ++k) ASSERT_TRUE(w.step().ok());
  const double t = steps * set.step;
  const double fallen = x0.y - w.bone_center(c, 0).y;
  EXPECT_NEAR(fallen, 0.5 * 9.81 * t * t, 0.01 * 0.5 * 9.81 * t * t);
  EXPECT_NEAR(w.bone_velocity(c, 0).y, -9.81 * t, 0.01 * 9.81 * t);
}

TEST(PhysicsWorld, BodyOnTheGroundComesToRest) {
  World w{test::physics_settings()};
  CharacterDef def;
  def.body.translation = Vec3(0, 0.06, 0);  // 1 cm above the ground (radius 0.05)
  const int c = w.add_character(rig_from(kStickXml), def).value();
  const double r = w.bone_radius(c, 0);
  double deepest = 0.0;
  for (int k = 0; k < 240 * 2; ++k) {
    ASSERT_TRUE(w.step().ok());
    for (const BoneSegment& s : w.bones(c)) {
      deepest = std::max({deepest, r - s.start.y, r - s.end.y});
    }
  }
  EXPECT_LT(deepest, 1e-3);
  EXPECT_LT(test::kinetic_energy(w), 1e-9);
  const Vec3 before = w.bone_center(c, 0);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_LT(glm::length(w.bone_center(c, 0) - before), 1e-6);  // no jitter, no creep
}

TEST(PhysicsWorld, LimpHumanCollapsesAndComesToRest) {
  World w{test::physics_settings()};
  CharacterDef def;
  def.tone = 0.0;  // dead: it crumples from standing
  def.body.translation = Vec3(0, 0.03, 0);
  const int c = w.add_character(human(), def).value();
  const Rig& r = w.skeleton(c).rig();
  double deepest = 0.0;
  for (int k = 0; k < 240 * 10; ++k) {
    ASSERT_TRUE(w.step().ok());
    for (int b = 0; b < r.bone_count(); ++b) {
      const BoneSegment& s = w.bones(c)[b];
      const double rad = w.bone_radius(c, b);
      deepest = std::max({deepest, rad - s.start.y, rad - s.end.y});
    }
  }
  EXPECT_LT(deepest, 1e-3);  // m below the ground, at any time
  EXPECT_LT(w.bone_center(c, 0).y, 0.3);  // it lies down
  EXPECT_LT(test::kinetic_energy(w), 1e-3);  // J
  std::vector<Vec3> before(r.bone_count());
  for (int b = 0; b < r.bone_count(); ++b) before[b] = w.bone_center(c, b);
  for (int k = 0; k < 120; ++k) ASSERT_TRUE(w.step().ok());
  for (int b = 0; b < r.bone_count(); ++b) {
    EXPECT_LT(glm::length(w.bone_center(c, b) - before[b]), 1e-3) << r.bone_id[b];
  }
}

TEST(PhysicsWorld, MomentumIsConservedInAHitInFreeSpace) {
  World w(free_space());
  CharacterDef def;
  def.tone = 0.5;
  const int c = w.add_character(human(), def).value();
  BodyDef ball;
  ball.radius = 0.1;
  ball.mass = 5.0;
  ball.position = Vec3(0, 1.35, -1.0);
  ball.velocity = Vec3(0, 0, 10);
  ASSERT_TRUE(w.add_body(ball).ok());
  const Vec3 p0 = test::momentum(w);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  const Vec3 p1 = test::momentum(w);
  EXPECT_LT(glm::length(p1 - p0), 1e-9 * glm::length(p0));  // (to rounding: both solvers keep it)
  // The hit happened: the body moves along the ball's path.
  EXPECT_GT(w.bone_velocity(c, 2).z, 0.1);
  EXPECT_LT(w.projectile(0).velocity.z, 9.0);
}

// Deepest overlap between a bone of character a and one of character b, m (0 when apart).
double worst_overlap(const World& w, int a, int b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < w.bones(a).size(); ++i) {
    for (std::size_t j = 0; j < w.bones(b).size(); ++j) {
      const BoneSegment &s = w.bones(a)[i], &t = w.bones(b)[j];
      // Closest points of the two segments, by sampling one and projecting on the other.
      double nearest = 1e300;
      for (int k = 0; k <= 64; ++k) {
        const Vec3 p = s.start + (s.end - s.start) * (k / 64.0);
        const Vec3 d = t.end - t.start;
        const double u = std::clamp(glm::dot(p - t.start, d) / glm::dot(d, d), 0.0, 1.0);
        nearest = std::min(nearest, glm::length(p - (t.start + u * d)));
      }
      const double depth = w.bone_radius(a, static_cast<int>(i)) + w.bone_radius(b, static_cast<int>(j)) - nearest;
      worst = std::max(worst, depth);
    }
  }
  return worst;
}

// Two limp bodies in free space, one thrown side-on into the other: they do not pass through
// each other, and the hit keeps their momentum, to rounding (each body's own steps too, limbs
// striking their limits after the hit: docs/format.md, "Momentum kept").
TEST(PhysicsWorld, ARagdollThrownIntoAnotherPushesItAndKeepsTheMomentum) {
  World w(free_space());
  CharacterDef def;
  def.tone = 0.0;
  def.velocity = Vec3(4, 0, 0);
  const int a = w.add_character(human(), def).value();
  def.velocity = Vec3(0.0);
  def.body.translation = Vec3(0.8, 0.0, 0.0);  // side by side, a shoulder's width apart
  const int b = w.add_character(human(), def).value();
  const Vec3 p0 = test::momentum(w);
  double overlap = 0.0;
  for (int k = 0; k < 240; ++k) {
    ASSERT_TRUE(w.step().ok());
    overlap = std::max(overlap, worst_overlap(w, a, b));
  }
  EXPECT_LT(glm::length(test::momentum(w) - p0), 1e-9 * glm::length(p0));
  // The hit pushed b along a's path, and a stayed on its own side.
  double mass_b = 0.0, mass_a = 0.0;
  Vec3 pb(0.0), xa(0.0), xb(0.0);
  for (int bone = 0; bone < w.skeleton(b).rig().bone_count(); ++bone) {
    pb += w.bone_mass(b, bone) * w.bone_velocity(b, bone);
    xa += w.bone_mass(a, bone) * w.bone_center(a, bone);
    xb += w.bone_mass(b, bone) * w.bone_center(b, bone);
    mass_a += w.bone_mass(a, bone), mass_b += w.bone_mass(b, bone);
  }
  EXPECT_GT(pb.x, 0.25 * p0.x);
  EXPECT_LT(xa.x / mass_a, xb.x / mass_b - 0.2);
  EXPECT_LT(overlap, 0.02);  // capsules sink into each other by less than 2 cm
}

// A heavy stick thrown flat against a light rod of four welded bones, in free space: they move
// off together (a hit without bounce), with the momentum they had, whichever was added first
// (with the articulated solver, the pair is solved in the first one's step).
TEST(PhysicsWorld, AStickHittingARodFlatMovesOffWithItWhicheverIsFirst) {
  const auto rod = rig_from(R"(<skeleton name="rod" version="1">
  <bone id="a" start="0 0 0" end="0.25 0 0" radius="0.05"/>
  <bone id="b" parent="a" end="0.5 0 0" radius="0.05"/>
  <bone id="c" parent="b" end="0.75 0 0" radius="0.05"/>
  <bone id="d" parent="c" end="1 0 0" radius="0.05"/>
</skeleton>)");
  const auto stick = rig_from(R"(<skeleton name="stick" version="1">
  <bone id="stick" start="0 0 0" end="1 0 0" radius="0.15"/>
</skeleton>)");
  ASSERT_TRUE(rod && stick);
  for (const bool stick_first : {true, false}) {
    SCOPED_TRACE(stick_first ? "stick first" : "rod first");
    World w(free_space());
    CharacterDef thrown, still;
    thrown.body.translation = Vec3(0, 0.3, 0);  // 0.1 m above the rod
    thrown.velocity = Vec3(0, -1, 0);
    int s = 0, r = 0;
    if (stick_first) {
      s = w.add_character(stick, thrown).value();
      r = w.add_character(rod, still).value();
    } else {
      r = w.add_character(rod, still).value();
      s = w.add_character(stick, thrown).value();
    }
    const Vec3 p0 = test::momentum(w);
    for (int k = 0; k < 120; ++k) ASSERT_TRUE(w.step().ok());
    EXPECT_LT(glm::length(test::momentum(w) - p0), 1e-6 * glm::length(p0));
    Vec3 rod_v(0.0);
    double rod_m = 0.0;
    for (int b = 0; b < 4; ++b) rod_v += w.bone_mass(r, b) * w.bone_velocity(r, b), rod_m += w.bone_mass(r, b);
    rod_v /= rod_m;
    const double together = p0.y / (rod_m + w.bone_mass(s, 0));  // the inelastic hit's speed
    EXPECT_NEAR(w.bone_velocity(s, 0).y, together, 0.02 * std::abs(together));
    EXPECT_NEAR(rod_v.y, together, 0.02 * std::abs(together));
  }
}

// A limp body lying across another's back, whichever steps first: the lower one holds it up,
// pressed into the ground (not sunk into it), and neither sinks into the other. (With the
// articulated solver the pair is solved in the first one's step: the ground under the lower one
// takes part in it.)
TEST(PhysicsWorld, ABodyLyingAcrossAnotherRestsOnItWhicheverIsFirst) {
  for (const bool upper_first : {false, true}) {
    SCOPED_TRACE(upper_first ? "upper first" : "lower first");
    World w{test::physics_settings()};
    CharacterDef lower;
    lower.tone = 0.0;
    lower.body.translation = Vec3(0, 0.3, 0);
    lower.body.rotation = Quat(std::sqrt(0.5), std::sqrt(0.5), 0, 0);  // lying along z, face down
    CharacterDef upper = lower;  // along x, across the lower one's back
    upper.body.translation = Vec3(-1.0, 0.7, 1.2);
    upper.body.rotation = glm::angleAxis(kPi / 2, Vec3(0, 1, 0)) * lower.body.rotation;
    // Balls added first, and resting apart, so that the characters' bodies come after theirs.
    for (int b = 0; b < 10; ++b) {
      BodyDef ball;
      ball.position = Vec3(3.0 + 0.5 * b, 0.1, 0);
      ASSERT_TRUE(w.add_body(ball).ok());
    }
    int lo = 0, hi = 0;
    if (upper_first) {
      hi = w.add_character(human(), upper).value();
      lo = w.add_character(human(), lower).value();
    } else {
      lo = w.add_character(human(), lower).value();
      hi = w.add_character(human(), upper).value();
    }
    double overlap = 0.0, sink = 0.0;
    // (6 s: the upper one's arm slides slowly off the lower one's back to the ground, and the
    // pair sleeps after about 5 s.)
    for (int k = 0; k < 240 * 6; ++k) {
      ASSERT_TRUE(w.step().ok());
      if (k < 240) continue;  // (landing)
      overlap = std::max(overlap, worst_overlap(w, lo, hi));
      for (int b = 0; b < w.skeleton(lo).rig().bone_count(); ++b) {
        const BoneSegment& s = w.bones(lo)[b];
        sink = std::max(sink, w.bone_radius(lo, b) - std::min(s.start.y, s.end.y));
      }
    }
    EXPECT_GT(w.bone_center(hi, 0).y, 0.3);  // the upper one's pelvis on the lower one's back
    EXPECT_LT(overlap, 0.002);
    EXPECT_LT(sink, 0.001);
    EXPECT_TRUE(w.asleep(lo) && w.asleep(hi));
  }
}

// A stick dropped across a sleeping one wakes it and comes to rest on top of it; then the two
// sleep together.
TEST(PhysicsWorld, ABodyDroppedOnASleepingOneWakesItAndRestsOnIt) {
  World w{test::physics_settings()};
  CharacterDef lying;
  lying.body.translation = Vec3(-0.5, 0.05, 0);  // along x from -0.5 to 0.5, on its radius
  const int below = w.add_character(rig_from(kStickXml), lying).value();
  for (int t = 0; t < 240; ++t) ASSERT_TRUE(w.step().ok());
  ASSERT_TRUE(w.asleep(below));
  const Vec3 rest = w.bone_center(below, 0);
  CharacterDef across;  // along z, 0.3 m above the lying one
  across.body.translation = Vec3(0, 0.45, 0.5);
  across.body.rotation = glm::angleAxis(kPi / 2, Vec3(0, 1, 0));
  const int above = w.add_character(rig_from(kStickXml), across).value();
  bool woken = false;
  for (int t = 0; t < 240 * 3; ++t) {
    ASSERT_TRUE(w.step().ok());
    woken = woken || !w.asleep(below);
  }
  EXPECT_TRUE(woken);
  // On top: the two radii above the lower one's centre, within 0.5 mm; and the lower one stayed.
  EXPECT_NEAR(w.bone_center(above, 0).y, w.bone_center(below, 0).y + 0.1, 0.0005);
  EXPECT_NEAR(std::abs(w.bone_center(above, 0).z), 0.0, 0.1);
  EXPECT_LT(glm::length(w.bone_center(below, 0) - rest), 0.02);
  EXPECT_TRUE(w.asleep(below));
  EXPECT_TRUE(w.asleep(above));
}

// A living human standing on flat feet (the shins' flexors lift the toes until the sole is level).
int standing_human(World& w, double tone = 1.0, double x = 0.0) {
  CharacterDef def;
  def.tone = tone;
  def.body.translation = Vec3(x, 0.03, 0);  // the lowest capsule touches the ground
  const int c = w.add_character(human(), def).value();
  EXPECT_TRUE(w.skeleton(c).contract("tibialis_anterior_l", 0.9).ok());
  EXPECT_TRUE(w.skeleton(c).contract("tibialis_anterior_r", 0.9).ok());
  w.skeleton(c).update(0.0);
  w.reset_pose(c);
  return c;
}

TEST(PhysicsWorld, BonesStayRigidAndJointsHoldInATwentyMetreASecondImpact) {
  World w{test::physics_settings()};
  const int c = standing_human(w);
  BodyDef ball;
  ball.radius = 0.1;
  ball.mass = 5.0;
  ball.position = Vec3(0, 1.3, -0.5);
  ball.velocity = Vec3(0, 0, 20);
  ASSERT_TRUE(w.add_body(ball).ok());
  const Rig& r = w.skeleton(c).rig();
  double worst_len = 0.0, worst_gap = 0.0, worst_limit = 0.0, worst_tilt = 0.0;
  double furthest = 0.0;  // of the chest along the ball's path
  for (int k = 0; k < 480; ++k) {
    ASSERT_TRUE(w.step().ok());
    furthest = std::max(furthest, w.bone_center(c, 2).z);
    for (int b = 0; b < r.bone_count(); ++b) {
      const BoneSegment& s = w.bones(c)[b];
      worst_len = std::max(worst_len, std::abs(glm::length(s.end - s.start) / r.bone_length[b] - 1));
    }
    worst_gap = std::max(worst_gap, worst_joint_gap(w, c));
    worst_limit = std::max(worst_limit, worst_limit_excess(w, c));
    worst_tilt = std::max(worst_tilt, worst_hinge_tilt(w, c));
  }
  EXPECT_LT(worst_len, 0.005);
  EXPECT_LT(worst_gap, 1e-3);  // m: the joints do not come apart
  EXPECT_LT(worst_limit, 1.0);
  EXPECT_LT(worst_tilt, 1.0);
  EXPECT_GT(furthest, 0.1);  // the hit pushed the body along the ball's path
}

TEST(PhysicsWorld, JointLimitsAndHingesHoldInAWallSlam) {
  World w{test::physics_settings()};
  w.add_box({Vec3(0, 1.5, 1.2), Quat(1, 0, 0, 0), Vec3(2, 1.5, 0.2), 0.8});
  CharacterDef def;
  def.tone = 0.2;
  def.velocity = Vec3(0, 0, 20);
  def.body.translation = Vec3(0, 0.1, 0);
  const int c = w.add_character(human(), def).value();
  const Rig& r = w.skeleton(c).rig();
  double worst_limit = 0.0, worst_tilt = 0.0, worst_len = 0.0;
  for (int k = 0; k < 480; ++k) {
    ASSERT_TRUE(w.step().ok());
    worst_limit = std::max(worst_limit, worst_limit_excess(w, c));
    worst_tilt = std::max(worst_tilt, worst_hinge_tilt(w, c));
    for (int b = 0; b < r.bone_count(); ++b) {
      const BoneSegment& s = w.bones(c)[b];
      worst_len = std::max(worst_len, std::abs(glm::length(s.end - s.start) / r.bone_length[b] - 1));
      // Nothing passes the wall's face at z = 1 by more than 5 mm.
      EXPECT_LT(std::max(s.start.z, s.end.z), 1.0 - w.bone_radius(c, b) + 5e-3) << r.bone_id[b];
    }
  }
  EXPECT_LT(worst_len, 0.005);
  EXPECT_LT(worst_limit, 1.0);
  EXPECT_LT(worst_tilt, 1.0);
}

// The paper's arm hanging from a fixed shoulder (its root animated), the biceps holding the
// elbow at the given command; returns the elbow's error from the commanded angle after 1 s.
PhysicsSettings no_ground() {
  PhysicsSettings s = test::physics_settings();
  s.ground = false;
  return s;
}

struct HangingArm {
  World w{test::physics_settings()};
  int c = -1;
  explicit HangingArm(double tone, const PhysicsSettings& set = no_ground()) : w(set) {
    CharacterDef def;
    def.tone = tone;
    def.body.translation = Vec3(0, 1.5, 0);
    c = w.add_character(load_or_fail(models_dir() + "/arm.xml"), def).value();
    EXPECT_TRUE(w.set_chain_weight(c, 0, 0.0).ok());  // the upper arm follows the animation
    EXPECT_TRUE(w.set_chain_weight(c, 1, 1.0).ok());  // the forearm is physical
    EXPECT_TRUE(w.skeleton(c).contract("biceps", 0.5).ok());
  }
  // |measured - commanded| elbow angle, degrees.
  double error() const {
    const Rig& r = w.skeleton(c).rig();
    return std::abs(joint_angle(r, w.character_state(c), 0) - w.skeleton(c).joint_angle(0)) *
           kRadToDeg;
  }
  void run(double seconds) {
    for (int k = 0; k < static_cast<int>(seconds / w.settings().step); ++k) {
      ASSERT_TRUE(w.step().ok());
    }
  }
};

TEST(PhysicsMuscles, ToneHoldsAPoseAgainstGravity) {
  HangingArm alive(1.0), dead(0.0);
  alive.run(1.0);
  dead.run(1.0);
  // Commanded: about 100 degrees, forearm forward and up. Dead, it hangs straight.
  EXPECT_GT(dead.error(), 40.0);
  EXPECT_LT(alive.error(), 0.2 * dead.error());
  EXPECT_LT(alive.error(), 10.0);
}

TEST(PhysicsMuscles, RecoveryFromLimpMovesTowardTheCommandedPose) {
  HangingArm arm(0.0);
  arm.run(1.0);
  const double limp = arm.error();
  ASSERT_TRUE(arm.w.set_tone(arm.c, 1.0, 0.5).ok());
  arm.run(0.25);
  EXPECT_GT(arm.w.tone(arm.c), 0.4);
  EXPECT_LT(arm.w.tone(arm.c), 0.6);  // half way through the fade
  arm.run(1.75);
  EXPECT_DOUBLE_EQ(arm.w.tone(arm.c), 1.0);
  EXPECT_LT(arm.error(), 0.2 * limp);
}

TEST(PhysicsMuscles, ToneFadesLinearlyToDeath) {
  HangingArm arm(1.0);
  arm.run(1.0);
  const double alive = arm.error();
  ASSERT_TRUE(arm.w.set_tone(arm.c, 0.0, 1.0).ok());
  arm.run(0.5);
  EXPECT_NEAR(arm.w.tone(arm.c), 0.5, 0.01);
  arm.run(1.5);
  EXPECT_EQ(arm.w.tone(arm.c), 0.0);
  EXPECT_GT(arm.error(), alive + 30.0);
}

TEST(PhysicsModes, SwitchingToPhysicsKeepsPositionsAndVelocities) {
  World w{test::physics_settings()};
  CharacterDef def;
  def.mode = Mode::kinematic;
  def.velocity = Vec3(2.0, 0.0, 0.0);  // walking sideways through the air, say
  def.body.translation = Vec3(0, 0.5, 0);
  const int c = w.add_character(human(), def).value();
  for (int k = 0; k < 24; ++k) ASSERT_TRUE(w.step().ok());
  const Rig& r = w.skeleton(c).rig();
  std::vector<Vec3> before(r.bone_count()), now(r.bone_count());
  for (int b = 0; b < r.bone_count(); ++b) before[b] = w.bone_center(c, b);
  ASSERT_TRUE(w.step().ok());
  for (int b = 0; b < r.bone_count(); ++b) now[b] = w.bone_center(c, b);
  w.set_mode(c, Mode::physics);
  for (int b = 0; b < r.bone_count(); ++b) {
    EXPECT_EQ(w.bone_center(c, b), now[b]);  // no pop
    EXPECT_NEAR(glm::length(w.bone_velocity(c, b) - Vec3(2, 0, 0)), 0.0, 1e-9);
  }
  ASSERT_TRUE(w.step().ok());
  // The first physical step carries on the motion: it lands where the kinematic step would
  // have, plus what gravity adds in one step (g dt^2 / 2 = 0.09 mm), within joint settling.
  for (int b = 0; b < r.bone_count(); ++b) {
    const Vec3 expected = 2.0 * now[b] - before[b];
    EXPECT_LT(glm::length(w.bone_center(c, b) - expected), 5e-4) << r.bone_id[b];
  }
}

TEST(PhysicsModes, AKinematicCharacterFollowsASkeletonAssignedOverItsDriver) {
  // The world keeps its targets while the driver's pose version stays; a skeleton assigned over
  // the driver brings its own version, so the next step follows its pose.
  World w{test::physics_settings()};
  CharacterDef def;
  def.mode = Mode::kinematic;
  def.body.translation = Vec3(0, 0.5, 0);
  const int c = w.add_character(human(), def).value();
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(w.step().ok());
  const Vec3 was = w.bone_center(c, 0);
  Skeleton moved(w.skeleton(c).shared_rig());
  BodyTransform body = def.body;
  body.translation.x += 5.0;
  ASSERT_TRUE(moved.set_body_transform(body).ok());
  moved.update(0.0);
  w.skeleton(c) = moved;
  ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(glm::length(w.bone_center(c, 0) - (was + Vec3(5, 0, 0))), 0.0, 1e-9);
}

TEST(PhysicsModes, ChainWeightAnimatesTheBodyWhileOneArmIsPhysical) {
  World w{test::physics_settings()};
  CharacterDef def;
  def.tone = 0.0;
  def.body.translation = Vec3(0, 0.5, 0);
  const int c = w.add_character(human(), def).value();
  const Rig& r = w.skeleton(c).rig();
  ASSERT_TRUE(w.set_chain_weight(c, 0, 0.0).ok());
  ASSERT_TRUE(w.set_chain_weight(c, r.bone_index.find("clavicle_l"), 1.0).ok());
  ASSERT_TRUE(w.skeleton(c).contract("deltoid_l").ok());  // the animation lifts the left arm
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  const int hand = r.bone_index.find("hand_l"), chest = r.bone_index.find("chest");
  const int thigh = r.bone_index.find("thigh_r");
  // Animated bones are exactly where the skeleton puts them, in mid-air with gravity on.
  EXPECT_LT(glm::length(w.bones(c)[chest].end - w.skeleton(c).bones()[chest].end), 1e-9);
  EXPECT_LT(glm::length(w.bones(c)[thigh].end - w.skeleton(c).bones()[thigh].end), 1e-9);
  // The limp physical arm hangs instead of rising, still joined to the animated chest.
  EXPECT_GT(glm::length(w.bones(c)[hand].end - w.skeleton(c).bones()[hand].end), 0.3);
  EXPECT_LT(worst_joint_gap(w, c), 1e-3);
}

// An animated chain may jump (a chain weight of 0 snaps a lying body back to its clip's pose):
// that is no runaway. And an impulse moves the physical bones only, not the animated ones.
TEST(PhysicsModes, AnAnimatedJumpIsNoRunawayAndAnImpulseLeavesAnimatedBones) {
  World w{test::physics_settings()};
  CharacterDef def;
  def.tone = 0.0;
  def.body.translation = Vec3(0, 0.03, 0);
  const int c = w.add_character(human(), def).value();
  const Rig& r = w.skeleton(c).rig();
  for (int k = 0; k < 240 * 3; ++k) ASSERT_TRUE(w.step().ok());
  ASSERT_LT(w.bone_center(c, 0).y, 0.3);  // lying down
  ASSERT_TRUE(w.set_chain_weight(c, 0, 0.0).ok());
  EXPECT_TRUE(w.step().ok());  // the whole body jumps up to the standing clip
  EXPECT_GT(w.bone_center(c, 0).y, 0.9);
  ASSERT_TRUE(w.set_chain_weight(c, r.bone_index.find("clavicle_l"), 1.0).ok());
  for (int k = 0; k < 24; ++k) ASSERT_TRUE(w.step().ok());
  const int hand = r.bone_index.find("hand_l"), chest = r.bone_index.find("chest");
  const int other_hand = r.bone_index.find("hand_r");
  const Vec3 root_velocity = w.bone_velocity(c, 0), hand_velocity = w.bone_velocity(c, hand);
  const Vec3 chest_velocity = w.bone_velocity(c, chest);
  const Vec3 other_velocity = w.bone_velocity(c, other_hand);
  // Forward, the way the shoulder's flexion swings the hanging arm.
  ASSERT_TRUE(w.apply_impulse(c, hand, w.bone_center(c, hand), Vec3(0, 0, 1)).ok());
  // Animated: the root, the spine's joints and the other arm's, unmoved.
  EXPECT_EQ(w.bone_velocity(c, 0), root_velocity);
  EXPECT_EQ(w.bone_velocity(c, chest), chest_velocity);
  EXPECT_EQ(w.bone_velocity(c, other_hand), other_velocity);
  // 1 N s on the 0.62 kg hand: 1.6 m/s with xpbd (the hand's body alone, its joints share it
  // out in the step), 1.3 m/s articulated (shared along the arm at once).
  EXPECT_GT(w.bone_velocity(c, hand).z - hand_velocity.z, 0.5);
}

// A kinematic character walking sideways (its clip's pose, moved at 1 m/s) sweeps a stick lying
// in its way along the ground: animated bones push physical ones and are not pushed back.
TEST(PhysicsModes, AKinematicCharacterPushesAPhysicalOne) {
  World w{test::physics_settings()};
  CharacterDef walker;
  walker.mode = Mode::kinematic;
  walker.velocity = Vec3(1, 0, 0);
  walker.body.translation = Vec3(-1, 0.03, 0);
  ASSERT_TRUE(w.add_character(human(), walker).ok());
  CharacterDef lying;
  lying.body.translation = Vec3(0.5, 0.05, 0);  // along x from 0.5 to 1.5, on its radius
  const int c = w.add_character(rig_from(kStickXml), lying).value();
  const Vec3 start = w.bone_center(c, 0);
  for (int t = 0; t < 240; ++t) ASSERT_TRUE(w.step().ok());
  EXPECT_TRUE(w.asleep(c));  // at rest before the walker's feet arrive: they must wake it
  for (int t = 0; t < 240 * 2; ++t) ASSERT_TRUE(w.step().ok());
  EXPECT_GT(w.bone_center(c, 0).x - start.x, 0.5);  // pushed on ahead of the walker
}

// One scripted run: a human thrown at a wall with a ball flying at it, switched from kinematic
// to physics and with its tone faded on fixed steps.
std::uint64_t scripted_run(int switch_step) {
  World w{test::physics_settings()};
  w.add_box({Vec3(0, 1.5, 1.5), Quat(1, 0, 0, 0), Vec3(2, 1.5, 0.2), 0.8});
  CharacterDef def;
  def.mode = Mode::kinematic;
  def.velocity = Vec3(0, 0, 3);
  def.body.translation = Vec3(0, 0.05, 0);
  const int c = w.add_character(human(), def).value();
  BodyDef ball;
  ball.mass = 2.0;
  ball.position = Vec3(1.0, 1.2, 0.3);
  ball.velocity = Vec3(-8, 1, 0);
  EXPECT_TRUE(w.add_body(ball).ok());
  for (int k = 0; k < 480; ++k) {
    if (k == switch_step) w.set_mode(c, Mode::physics);
    if (k == 200) {
      EXPECT_TRUE(w.set_tone(c, 0.0, 0.5).ok());
    }
    EXPECT_TRUE(w.step().ok());
  }
  return w.state_hash();
}

TEST(PhysicsDeterminism, TheSameRunGivesTheSameBits) {
  const std::uint64_t a = scripted_run(60), b = scripted_run(60);
  EXPECT_EQ(a, b);
  // And the hash sees the state: switching at another step gives another one.
  EXPECT_NE(a, scripted_run(61));
}

TEST(PhysicsWorld, ARunawayIsReportedAndTheStateStaysFinite) {
  PhysicsSettings set = test::physics_settings();
  set.ground = false;
  World w(set);
  const int c = w.add_character(rig_from(kStickXml), {}).value();
  // The largest accepted hit (1e6 N s) on a 7.9 kg stick: over 1e5 m/s, past max_speed.
  ASSERT_TRUE(w.apply_impulse(c, 0, w.bone_center(c, 0), Vec3(1e6, 0, 0)).ok());
  const Status s = w.step();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.errors()[0].message.find("ran away"), std::string::npos);
  EXPECT_LE(glm::length(w.bone_velocity(c, 0)), set.max_speed * (1 + 1e-12));
  EXPECT_TRUE(std::isfinite(w.bone_center(c, 0).x));
}

TEST(PhysicsWorld, AnImpulseAtAPointPushesAndSpins) {
  World w(free_space());
  const int c = w.add_character(rig_from(kStickXml), {}).value();
  const double m = w.bone_mass(c, 0);
  // At the end of the stick (+x end), pushing +z: v = J/m, and it spins about -y.
  ASSERT_TRUE(w.apply_impulse(c, 0, w.bones(c)[0].end, Vec3(0, 0, 1)).ok());
  EXPECT_NEAR(w.bone_velocity(c, 0).z, 1.0 / m, 1e-12);
  EXPECT_LT(w.bone_angular_velocity(c, 0).y, 0.0);
  const Vec3 p0 = test::momentum(w);
  for (int k = 0; k < 24; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(test::momentum(w).z, p0.z, 1e-12);
}

// A free capsule's effective masses, worked by hand: m at its centre in any direction; at a point
// on its axis a from the centre, across it, 1 / (1/m + a^2 / I) with I its inertia across (a solid
// cylinder's, doubled for xpbd); on its surface off the axis, along the tangent that turns it about
// its own axis, 1 / (1/m + R^2 / I_axis); along the radius to that point, m again. And K j is what
// apply_impulse() of j there then changes the point's velocity by.
TEST(PhysicsWorld, APointsEffectiveMassIsAFreeCapsulesWorkedByHand) {
  World w(free_space());
  const int c = w.add_character(rig_from(kStickXml), {}).value();
  const double m = w.bone_mass(c, 0), R = w.bone_radius(c, 0), L = 1.0;
  const double factor = test::kSolver == Solver::xpbd ? kXpbdInertiaFactor : 1.0;
  const double across = factor * m * (3.0 * R * R + L * L) / 12.0, axial = factor * 0.5 * m * R * R;
  const Vec3 x = w.bone_center(c, 0);  // the stick lies along +x
  const auto mass = [&](const Vec3& p, const Vec3& d) { return w.effective_mass(c, 0, p, d).value(); };
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0.6, -0.8)}) EXPECT_NEAR(mass(x, d), m, 1e-9 * m);
  const double a = 0.3;
  EXPECT_NEAR(mass(x + Vec3(a, 0, 0), Vec3(0, 2, 0)), 1.0 / (1.0 / m + a * a / across), 1e-9 * m);
  EXPECT_NEAR(mass(x + Vec3(a, 0, 0), Vec3(1, 0, 0)), m, 1e-9 * m);  // along the axis: no turn
  EXPECT_NEAR(mass(x + Vec3(0, R, 0), Vec3(0, 0, 1)), 1.0 / (1.0 / m + R * R / axial), 1e-9 * m);
  EXPECT_NEAR(mass(x + Vec3(0, R, 0), Vec3(0, 1, 0)), m, 1e-9 * m);
  // The matrix itself: symmetric, and an impulse's change of the point's velocity.
  const Vec3 p = x + Vec3(a, R, 0), j(0.3, -0.2, 0.5);
  const glm::dmat3 K = w.point_inverse_mass(c, 0, p).value();
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(K[i][k], K[k][i], 1e-15);
  }
  ASSERT_TRUE(w.apply_impulse(c, 0, p, j).ok());
  const Vec3 dv = w.bone_velocity(c, 0) + glm::cross(w.bone_angular_velocity(c, 0), p - w.bone_center(c, 0));
  EXPECT_NEAR(glm::length(dv - K * j), 0.0, 1e-12);
  // Out of range: an error, not a throw.
  EXPECT_FALSE(w.point_inverse_mass(c, 1, p).ok());
  EXPECT_FALSE(w.point_inverse_mass(c + 1, 0, p).ok());
  EXPECT_FALSE(w.point_inverse_mass(c, 0, Vec3(2e6, 0, 0)).ok());
  EXPECT_FALSE(w.effective_mass(c, 0, p, Vec3(0.0)).ok());
  // Animated, nothing moves it: no inverse mass, an infinite effective mass.
  w.set_mode(c, Mode::kinematic);
  EXPECT_EQ(w.point_inverse_mass(c, 0, p).value(), glm::dmat3(0.0));
  EXPECT_TRUE(std::isinf(mass(p, Vec3(0, 1, 0))));
}

// A hinged bar folding down onto the bar it hangs from: with self-collision it comes to rest on
// it, radius on radius; without, it swings through.
double folded_gap(bool self_collision) {
  PhysicsSettings set = test::physics_settings();
  set.ground = false;
  set.self_collision = self_collision;
  World w(set);
  const int c = w.add_character(rig_from(R"(<skeleton name="fold" version="1">
  <bone id="a" start="0 1 0" end="1 1 0"/>
  <bone id="b" parent="a" end="1 1.3 0"/>
  <bone id="c" parent="b" end="0 1.3 0"/>
  <tendon id="bc" start="b" end="c" min_angle="1" max_angle="179"/>
</skeleton>)"), {}).value();
  EXPECT_TRUE(w.set_chain_weight(c, 0, 0.0).ok());
  EXPECT_TRUE(w.set_chain_weight(c, 2, 1.0).ok());
  EXPECT_TRUE(w.set_tone(c, 0.0).ok());
  double lowest = 1e300;
  for (int k = 0; k < 480; ++k) {
    EXPECT_TRUE(w.step().ok());
    lowest = std::min(lowest, w.bones(c)[2].end.y);
  }
  return lowest - 1.0;  // the free end's lowest height above bar a's axis
}

TEST(PhysicsWorld, SelfCollisionStopsABoneFoldingThroughAnother) {
  EXPECT_LT(folded_gap(false), -0.3);  // swings down past bar a
  const double gap = folded_gap(true);
  EXPECT_GT(gap, 0.1 - 0.005);  // two radii of 0.05, within 5 mm
  EXPECT_LT(gap, 0.1 + 0.02);   // and it did fold down onto a
}

// Sleeping off, for checks that a body comes to rest by itself (a sleeper is still by decree).
PhysicsSettings awake() {
  PhysicsSettings s = test::physics_settings();
  s.sleep_speed = 0.0;
  return s;
}

// Angular momentum (kg m^2/s) of every projectile about the origin.
Vec3 angular_momentum(const World& w) {
  Vec3 l(0.0);
  for (int k = 0; k < w.projectile_count(); ++k) {
    const World::ProjectileView p = w.projectile(k);
    Vec3 inertia;  // principal moments, local
    if (p.kind == BodyDef::Kind::box) {
      const Vec3 e2 = 4.0 * p.half * p.half;
      inertia = p.mass / 12.0 * Vec3(e2.y + e2.z, e2.x + e2.z, e2.x + e2.y);
    } else {
      inertia = Vec3(0.4 * p.mass * p.radius * p.radius);
    }
    const Vec3 spin_local = glm::conjugate(p.rotation) * p.angular_velocity;
    l += p.mass * glm::cross(p.position, p.velocity) + p.rotation * (inertia * spin_local);
  }
  return l;
}

BodyDef crate(const Vec3& half, double mass, const Vec3& position, const Vec3& velocity,
              const Quat& rotation = Quat(1, 0, 0, 0)) {
  BodyDef d;
  d.kind = BodyDef::Kind::box;
  d.half = half;
  d.mass = mass;
  d.position = position;
  d.velocity = velocity;
  d.rotation = rotation;
  return d;
}

// A free box spun at w0 for a number of steps: the worst relative changes of its angular momentum
// and energy, and the largest angle its angular velocity turned by.
struct FreeSpin {
  double momentum = 0.0, energy = 0.0, turned_deg = 0.0;
};
FreeSpin spin_free_box(const Vec3& half, double mass, const Vec3& w0, int steps) {
  World w(free_space());
  BodyDef box = crate(half, mass, Vec3(0.0), Vec3(0.0));
  box.angular_velocity = w0;
  EXPECT_TRUE(w.add_body(box).ok());
  const Vec3 l0 = angular_momentum(w);
  const double e0 = test::kinetic_energy(w);
  FreeSpin r;
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(w.step().ok());
    r.momentum = std::max(r.momentum, glm::length(angular_momentum(w) - l0) / glm::length(l0));
    r.energy = std::max(r.energy, std::abs(test::kinetic_energy(w) / e0 - 1.0));
    const double c = glm::dot(glm::normalize(w.projectile(0).angular_velocity), glm::normalize(w0));
    r.turned_deg = std::max(r.turned_deg, std::acos(std::clamp(c, -1.0, 1.0)) * kRadToDeg);
  }
  return r;
}

// A box spinning freely keeps its angular momentum (Euler's equations), not its angular
// velocity, and its energy (the implicit midpoint rule keeps it exactly).
TEST(PhysicsSpin, AFreeBoxKeepsItsAngularMomentum) {
  const FreeSpin r = spin_free_box(Vec3(0.3, 0.2, 0.1), 2.0, Vec3(3, 4, 5), 480);
  EXPECT_LT(r.momentum, 0.01);
  EXPECT_GT(r.turned_deg, 20.0);  // its angular velocity does turn (precession)
  EXPECT_LT(r.energy, 1e-6);
}

// A thin plank spun fast about every axis at once, for 10 s: backward Euler would lose most of
// its energy (it kept 4% of it) and a quarter of its angular momentum.
TEST(PhysicsSpin, AFastThinPlankKeepsItsEnergyAndAngularMomentum) {
  const FreeSpin r = spin_free_box(Vec3(0.5, 0.02, 0.1), 1.0, Vec3(30, 20, 30), 2400);
  EXPECT_LT(r.energy, 1e-6);
  EXPECT_LT(r.momentum, 0.05);
}

// A ball spinning in free space keeps its spin: a substep's turn and the spin derived from it
// undo each other exactly.
TEST(PhysicsSpin, AFreeBallKeepsItsSpin) {
  World w(free_space());
  BodyDef ball = test::ball(0.1, 1.0, Vec3(0.0), Vec3(0.0));
  ball.angular_velocity = Vec3(0, 7, 0);
  ASSERT_TRUE(w.add_body(ball).ok());
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(glm::length(w.projectile(0).angular_velocity), 7.0, 1e-9);
}

// The tennis-racket theorem: a box spun about its middle principal axis turns over (the spin
// about that axis reverses in the box's frame within seconds), while spins about its largest
// and smallest axes stay within a degree of them.
TEST(PhysicsSpin, ABoxSpunAboutItsMiddleAxisTurnsOverAndAboutTheOthersDoesNot) {
  // Halves 0.3, 0.2, 0.1: moments about x, y, z in the ratio 5 : 10 : 13, y the middle one.
  // The same at a tenth of the size and a twentieth of the mass (moments 2000 times smaller).
  auto spin_about = [](int axis, double seconds, double& flipped_at, double& worst_deg,
                       double size = 1.0, double mass = 2.0) {
    World w(free_space());
    BodyDef box = crate(size * Vec3(0.3, 0.2, 0.1), mass, Vec3(0.0), Vec3(0.0));
    Vec3 s(0.01);
    s[axis] = 5.0;  // rad/s, with a small nudge off the axis
    box.angular_velocity = s;
    EXPECT_TRUE(w.add_body(box).ok());
    flipped_at = -1.0;
    worst_deg = 0.0;
    for (int k = 0; k < static_cast<int>(seconds * 240); ++k) {
      EXPECT_TRUE(w.step().ok());
      const World::ProjectileView p = w.projectile(0);
      const Vec3 local = glm::conjugate(p.rotation) * p.angular_velocity;
      if (flipped_at < 0.0 && local[axis] < 0.0) flipped_at = w.time();
      const double off = std::acos(std::clamp(std::abs(local[axis]) / glm::length(local), 0.0, 1.0));
      worst_deg = std::max(worst_deg, off * kRadToDeg);
    }
  };
  double flipped = 0.0, worst = 0.0;
  for (const double size : {1.0, 0.1}) {
    spin_about(1, 10.0, flipped, worst, size, size == 1.0 ? 2.0 : 0.1);
    EXPECT_GT(flipped, 0.5) << size;  // s: it grows from the nudge, exp(2.4 t) for these moments
    EXPECT_LT(flipped, 5.0) << size;
    for (const int axis : {0, 2}) {
      spin_about(axis, 10.0, flipped, worst, size, size == 1.0 ? 2.0 : 0.1);
      EXPECT_LT(flipped, 0.0) << axis << " " << size;
      EXPECT_LT(worst, 1.0) << axis << " " << size;
    }
  }
}

TEST(PhysicsBoxes, ABoxDroppedOnABoxComesToRestOnItsTop) {
  World w(awake());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.3, 0.2, 0.3), 20.0, Vec3(0, 0.2, 0), Vec3(0.0))).ok());
  const Quat turned = glm::angleAxis(glm::radians(30.0), Vec3(0, 1, 0));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.1, 0.2), 5.0, Vec3(0.05, 0.8, 0), Vec3(0.0), turned)).ok());
  double deepest = 0.0;
  for (int k = 0; k < 480; ++k) {
    ASSERT_TRUE(w.step().ok());
    deepest = std::max(deepest, corner_depth(w.projectile(0), w.projectile(1)));
  }
  const auto low = w.projectile(0), top = w.projectile(1);
  EXPECT_NEAR(low.position.y, 0.2, 1e-3);                   // on the ground
  EXPECT_NEAR(top.position.y, 0.4 + 0.1, 1e-3);             // on the lower box's top, not in it
  EXPECT_NEAR(std::abs(glm::dot(top.rotation * Vec3(0, 1, 0), Vec3(0, 1, 0))), 1.0, 1e-4);  // flat
  EXPECT_LT(deepest, 2e-3);
  EXPECT_LT(test::kinetic_energy(w), 1e-4);
}

TEST(PhysicsBoxes, AWideBoxBalancesOnANarrowPedestal) {
  // No corner of the wide box touches the pedestal: only its face does.
  World w(awake());
  w.add_box({Vec3(0, 0.5, 0), Quat(1, 0, 0, 0), Vec3(0.1, 0.5, 0.1), 0.8});
  ASSERT_TRUE(w.add_body(crate(Vec3(0.5, 0.05, 0.5), 10.0, Vec3(0, 1.2, 0), Vec3(0.0))).ok());
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(w.projectile(0).position.y, 1.05, 1e-3);
  EXPECT_LT(test::kinetic_energy(w), 1e-4);
}

TEST(PhysicsBoxes, EqualBoxesMeetingHeadOnStopWithoutSpinningOrSinkingIn) {
  PhysicsSettings set = free_space();
  set.sleep_speed = 0.0;
  World w(set);
  const Vec3 half(0.2);
  ASSERT_TRUE(w.add_body(crate(half, 3.0, Vec3(-0.5, 0, 0), Vec3(4, 0, 0))).ok());
  ASSERT_TRUE(w.add_body(crate(half, 3.0, Vec3(0.5, 0, 0), Vec3(-4, 0, 0))).ok());
  double deepest = 0.0;
  for (int k = 0; k < 240; ++k) {
    ASSERT_TRUE(w.step().ok());
    deepest = std::max({deepest, corner_depth(w.projectile(0), w.projectile(1)),
                        corner_depth(w.projectile(1), w.projectile(0))});
  }
  for (int b = 0; b < 2; ++b) {
    EXPECT_LT(glm::length(w.projectile(b).velocity), 1e-6) << b;  // no restitution: both stop
    EXPECT_LT(glm::length(w.projectile(b).angular_velocity), 1e-6) << b;
    EXPECT_NEAR(w.projectile(b).position.y, 0.0, 1e-9) << b;
  }
  EXPECT_NEAR(w.projectile(1).position.x - w.projectile(0).position.x, 0.4, 1e-3);
  EXPECT_LT(deepest, 5e-3);  // a substep's travel at most
}

TEST(PhysicsBoxes, AnOffsetHitConservesMomentumAndLeavesTheBoxesApart) {
  World w(free_space());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 3.0, Vec3(-0.6, 0.15, 0), Vec3(6, 0, 0))).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.3, 0.25), 8.0, Vec3(0.4, -0.1, 0.05), Vec3(-1, 0, 0))).ok());
  const Vec3 p0 = test::momentum(w), l0 = angular_momentum(w);
  const double e0 = test::kinetic_energy(w);
  Vec3 l_after(0.0);
  for (int k = 0; k < 240; ++k) {
    ASSERT_TRUE(w.step().ok());
    if (k == 23) l_after = angular_momentum(w);  // the hit is over by 0.1 s
  }
  EXPECT_LT(glm::length(test::momentum(w) - p0), 0.01 * glm::length(p0));
  // The contact forces are equal and opposite along one line: no torque on the pair either.
  // (Measured just after the hit: a free non-cubic box then keeps its spin, not its angular
  // momentum, as the solver has no gyroscopic term.)
  EXPECT_LT(glm::length(l_after - l0), 0.01 * glm::length(l0));
  EXPECT_LT(test::kinetic_energy(w), e0);  // an inelastic hit only loses energy
  const auto a = w.projectile(0), b = w.projectile(1);
  EXPECT_LT(corner_depth(a, b), 1e-3);
  EXPECT_LT(corner_depth(b, a), 1e-3);
  // The hit pushed the heavy box along the light one's path, and turned both.
  EXPECT_GT(b.velocity.x, 0.0);
  EXPECT_GT(glm::length(b.angular_velocity), 1.0);
}

TEST(PhysicsBoxes, CrossedEdgesMeetAtTheirMiddlesAndPushStraight) {
  // Edge on edge: a box turned 45 degrees about z (an edge along z on top) under one turned 45
  // degrees about x (an edge along x below). The edges cross on the line of the centres, so the
  // push runs through both centres: no spin.
  PhysicsSettings set = free_space();
  set.sleep_speed = 0.0;
  World w(set);
  const double reach = 0.2 * std::sqrt(2.0);  // centre to edge
  const Quat about_z = glm::angleAxis(glm::radians(45.0), Vec3(0, 0, 1));
  const Quat about_x = glm::angleAxis(glm::radians(45.0), Vec3(1, 0, 0));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 2.0, Vec3(0, 0, 0), Vec3(0, 2, 0), about_z)).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 2.0, Vec3(0, 2 * reach + 0.2, 0), Vec3(0, -2, 0), about_x)).ok());
  double closest = 1e9;
  for (int k = 0; k < 240; ++k) {
    ASSERT_TRUE(w.step().ok());
    closest = std::min(closest, w.projectile(1).position.y - w.projectile(0).position.y);
  }
  for (int b = 0; b < 2; ++b) {
    EXPECT_LT(glm::length(w.projectile(b).velocity), 1e-6) << b;
    EXPECT_LT(glm::length(w.projectile(b).angular_velocity), 1e-6) << b;
  }
  EXPECT_GT(closest, 2 * reach - 5e-3);  // the edges met and did not pass through each other
  EXPECT_LT(w.projectile(1).position.y - w.projectile(0).position.y, 2 * reach + 1e-3);
}

TEST(PhysicsBoxes, ATiltedBoxLandsFlatOnABoxAddedAfterIt) {
  // The lower box is the second body: its face is the reference one of the pair.
  World w(awake());
  const Quat tilt = glm::angleAxis(glm::radians(20.0), Vec3(1, 0, 0));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.1, 0.2), 5.0, Vec3(0.05, 0.8, 0), Vec3(0.0), tilt)).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.3, 0.2, 0.3), 20.0, Vec3(0, 0.2, 0), Vec3(0.0))).ok());
  double deepest = 0.0;
  for (int k = 0; k < 960; ++k) {
    ASSERT_TRUE(w.step().ok());
    deepest = std::max(deepest, corner_depth(w.projectile(1), w.projectile(0)));
  }
  const auto top = w.projectile(0);
  EXPECT_NEAR(top.position.y, 0.4 + 0.1, 1e-3);
  EXPECT_NEAR(std::abs(glm::dot(top.rotation * Vec3(0, 1, 0), Vec3(0, 1, 0))), 1.0, 1e-4);
  EXPECT_LT(std::abs(top.position.x), 0.3);  // still on the lower box
  EXPECT_LT(deepest, 2e-3);
  EXPECT_LT(test::kinetic_energy(w), 1e-4);
}

TEST(PhysicsBoxes, AWideBoxOffCentreOnANarrowPedestalTipsOff) {
  // Its centre of mass is 0.2 m beyond the pedestal's edge: only the clipped patch (the
  // pedestal's top, not the wide box's corners) can support it, and that one cannot.
  World w{test::physics_settings()};
  w.add_box({Vec3(0, 0.5, 0), Quat(1, 0, 0, 0), Vec3(0.1, 0.5, 0.1), 0.8});
  ASSERT_TRUE(w.add_body(crate(Vec3(0.5, 0.05, 0.5), 10.0, Vec3(0.3, 1.06, 0), Vec3(0.0))).ok());
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  const auto box = w.projectile(0);
  EXPECT_LT(box.position.y, 0.9);  // it fell off the 1 m pedestal
  EXPECT_GT(box.position.x, 0.1);  // on its side of it
}

TEST(PhysicsBoxes, CrossedEdgesMeetingOffCentreConserveAngularMomentum) {
  // As above, the upper box moved off the line of centres: the edges cross away from both
  // centres, so the hit turns both boxes, and only the right contact points keep the pair's
  // angular momentum (cubes: free spins keep it exactly too).
  World w(free_space());
  const double reach = 0.2 * std::sqrt(2.0);
  const Quat about_z = glm::angleAxis(glm::radians(45.0), Vec3(0, 0, 1));
  const Quat about_x = glm::angleAxis(glm::radians(45.0), Vec3(1, 0, 0));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 2.0, Vec3(0, 0, 0), Vec3(0, 2, 0), about_z)).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 2.0, Vec3(0.1, 2 * reach + 0.2, 0.12), Vec3(0, -2, 0), about_x)).ok());
  const Vec3 p0 = test::momentum(w), l0 = angular_momentum(w);
  for (int k = 0; k < 120; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_GT(glm::length(w.projectile(1).angular_velocity), 0.5);  // the hit turned them
  EXPECT_LT(glm::length(test::momentum(w) - p0), 1e-9);
  EXPECT_LT(glm::length(angular_momentum(w) - l0), 0.01 * glm::length(l0));
  EXPECT_LT(corner_depth(w.projectile(0), w.projectile(1)), 1e-3);
  EXPECT_LT(corner_depth(w.projectile(1), w.projectile(0)), 1e-3);
}

TEST(PhysicsBoxes, ARestingStackFallsAsleepOnASlopeAndABallWakesIt) {
  // Two crates, one on the other, on a 20 degree ramp whose friction holds them (tan 20 < 0.5);
  // they sleep together, exactly still.
  World w{test::physics_settings()};
  const Quat ramp = glm::angleAxis(glm::radians(20.0), Vec3(0, 0, 1));
  w.add_box({Vec3(0, 0, 0), ramp, Vec3(2, 0.5, 2), 0.5});
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.1, 0.2), 5.0, ramp * Vec3(0, 0.6, 0), Vec3(0.0), ramp)).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.15, 0.1, 0.15), 3.0, ramp * Vec3(0, 0.8, 0), Vec3(0.0), ramp)).ok());
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  ASSERT_TRUE(w.projectile(0).asleep);
  ASSERT_TRUE(w.projectile(1).asleep);
  const Vec3 low = w.projectile(0).position, high = w.projectile(1).position;
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_EQ(w.projectile(0).position, low);  // exactly still
  EXPECT_EQ(w.projectile(1).position, high);
  EXPECT_LT(glm::length(low - ramp * Vec3(0, 0.6, 0)), 0.02);  // near where they were put
  // A ball thrown at the upper crate wakes the island, both crates (they slept together).
  ASSERT_TRUE(w.add_body(test::ball(0.05, 2.0, high + Vec3(-1.0, 0.05, 0), Vec3(10, 0, 0))).ok());
  for (int k = 0; k < 48; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_FALSE(w.projectile(1).asleep);
  EXPECT_FALSE(w.projectile(0).asleep);
  EXPECT_GT(glm::length(w.projectile(1).position - high), 0.05);
}

TEST(PhysicsBoxes, AHitOnASleepingBallSharesTheMomentum) {
  // In free space: a resting ball falls asleep; an equal one hits it at 5 m/s. The sleeper wakes
  // before the hit is solved, so no momentum is lost to it (as if off a wall).
  for (const double offset : {0.0, 0.002, 0.004}) {
    World w(free_space());
    BodyDef still;
    still.radius = 0.1;
    still.position = Vec3(offset, 0, 0);
    ASSERT_TRUE(w.add_body(still).ok());
    for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
    ASSERT_TRUE(w.projectile(0).asleep);
    BodyDef ball = still;
    ball.position = Vec3(-0.5, 0, 0);
    ball.velocity = Vec3(5, 0, 0);
    ASSERT_TRUE(w.add_body(ball).ok());
    for (int k = 0; k < 120; ++k) ASSERT_TRUE(w.step().ok());
    EXPECT_NEAR(test::momentum(w).x, 5.0, 0.05) << offset;
    EXPECT_GT(w.projectile(0).velocity.x, 2.0) << offset;  // the sleeper took its share
  }
}

// A dead human that has crumpled from standing and fallen asleep (within 10 s).
int limp_human_asleep(World& w) {
  CharacterDef def;
  def.tone = 0.0;
  def.body.translation = Vec3(0, 0.03, 0);
  const int c = w.add_character(human(), def).value();
  for (int k = 0; k < 240 * 10 && !w.asleep(c); ++k) EXPECT_TRUE(w.step().ok());
  return c;
}

TEST(PhysicsBoxes, ABoardAsleepOnABodyFallsWhenTheBodyIsMovedAway) {
  // A board and the lying body sleep as one island; putting the body elsewhere (reset_pose)
  // wakes the island, so the board falls instead of floating where the body was.
  World w{test::physics_settings()};
  const int c = limp_human_asleep(w);
  ASSERT_TRUE(w.asleep(c));
  const Vec3 chest = w.bone_center(c, w.skeleton(c).rig().bone_index.find("chest"));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.25, 0.02, 0.25), 1.0, chest + Vec3(0, 0.25, 0), Vec3(0.0))).ok());
  for (int k = 0; k < 240 * 10 && !(w.projectile(0).asleep && w.asleep(c)); ++k) {
    ASSERT_TRUE(w.step().ok());
  }
  ASSERT_TRUE(w.projectile(0).asleep);
  ASSERT_TRUE(w.asleep(c));
  ASSERT_GT(w.projectile(0).position.y, 0.1);  // on the body, not on the ground
  BodyTransform away = w.skeleton(c).body_transform();
  away.translation += Vec3(5, 0, 0);
  ASSERT_TRUE(w.skeleton(c).set_body_transform(away).ok());
  w.reset_pose(c);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(w.projectile(0).position.y, 0.02, 2e-3);  // a board on the ground
}

TEST(PhysicsBoxes, ABallAsleepOnABoxWakesWhenTheBoxIsPushedSlowly) {
  // The ball and the box touch, so they sleep as one island, and a push on the box wakes both:
  // the box, pushed slower than sleep_speed, does not leave the ball floating where it slept.
  World w{test::physics_settings()};
  ASSERT_TRUE(w.add_body(crate(Vec3(0.2), 10.0, Vec3(0, 0.2, 0), Vec3(0.0))).ok());
  BodyDef ball;
  ball.radius = 0.05;
  ball.position = Vec3(0, 0.45, 0);
  ASSERT_TRUE(w.add_body(ball).ok());
  CharacterDef pusher;  // an animated stick along x, its end 5 cm from the box, coming at 2.5 cm/s
  pusher.mode = Mode::kinematic;
  pusher.body.translation = Vec3(-1.3, 0.1, 0);
  pusher.velocity = Vec3(0.025, 0, 0);
  ASSERT_TRUE(w.add_character(rig_from(kStickXml), pusher).ok());
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  ASSERT_TRUE(w.projectile(0).asleep);
  ASSERT_TRUE(w.projectile(1).asleep);
  for (int k = 0; k < 240 * 5; ++k) ASSERT_TRUE(w.step().ok());
  const auto box = w.projectile(0), on_top = w.projectile(1);
  EXPECT_GT(box.position.x, 0.05);  // pushed
  EXPECT_FALSE(on_top.asleep);
  EXPECT_NEAR(on_top.position.y, 0.45, 5e-3);  // still on the box's top, not floating above it
  EXPECT_LT(std::abs(on_top.position.x - box.position.x), 0.2);
}

TEST(PhysicsWorld, ABallHittingASleepingBodyWakesItAndPushesIt) {
  World w{test::physics_settings()};
  const int c = limp_human_asleep(w);
  ASSERT_TRUE(w.asleep(c));  // crumpled and still
  const Vec3 chest = w.bone_center(c, w.skeleton(c).rig().bone_index.find("chest"));
  ASSERT_TRUE(w.add_body(test::ball(0.1, 5.0, chest + Vec3(-1.0, 0.15, 0), Vec3(8, 0, 0))).ok());
  double fastest = 0.0;
  for (int k = 0; k < 60; ++k) {
    ASSERT_TRUE(w.step().ok());
    for (int b = 0; b < w.skeleton(c).rig().bone_count(); ++b) {
      fastest = std::max(fastest, glm::length(w.bone_velocity(c, b)));
    }
  }
  EXPECT_FALSE(w.asleep(c));
  EXPECT_GT(fastest, 0.3);  // the hit moved the body, not only woke it
}

// The highest the body's lowest point rises after it first lands, m above the ground.
double rebound(World& w, double lowest_at_rest) {
  double peak = 0.0;
  bool landed = false;
  for (int k = 0; k < 240 * 3; ++k) {
    EXPECT_TRUE(w.step().ok());
    const World::ProjectileView p = w.projectile(0);
    if (!landed && p.velocity.y > 0.0) landed = true;  // on the way back up
    if (landed) {
      peak = std::max(peak, p.position.y - lowest_at_rest);
      if (p.velocity.y < 0.0) break;  // the top of the first bounce
    }
  }
  return peak;
}

TEST(PhysicsBounce, ABallAndAFlatBoxRiseToRestitutionSquaredTheirDrop) {
  for (const double e : {0.0, 0.5, 0.8, 1.0}) {
    World w{test::physics_settings()};
    BodyDef ball;
    ball.radius = 0.1;
    ball.restitution = e;
    ball.position = Vec3(0, 1.1, 0);  // 1 m above the ground
    ASSERT_TRUE(w.add_body(ball).ok());
    EXPECT_NEAR(rebound(w, 0.1), e * e * 1.0, 0.01) << "ball " << e;
    // A box falling flat lands on four corners at once: one patch, solved together.
    BodyDef box = crate(Vec3(0.1), 1.0, Vec3(0, 1.1, 0), Vec3(0.0));
    box.restitution = e;
    World u{test::physics_settings()};
    ASSERT_TRUE(u.add_body(box).ok());
    EXPECT_NEAR(rebound(u, 0.1), e * e * 1.0, 0.01) << "box " << e;
    EXPECT_LT(glm::length(u.projectile(0).angular_velocity), 1e-6) << "box " << e;  // no tumble
  }
}

TEST(PhysicsBounce, ElasticEqualSpheresExchangeVelocities) {
  World w(free_space());
  BodyDef a;
  a.radius = 0.1;
  a.mass = 2.0;
  a.restitution = 1.0;
  a.position = Vec3(-0.5, 0, 0);
  a.velocity = Vec3(3, 0, 0);
  BodyDef b = a;
  b.position = Vec3(0.5, 0, 0);
  b.velocity = Vec3(-1, 0, 0);
  ASSERT_TRUE(w.add_body(a).ok());
  ASSERT_TRUE(w.add_body(b).ok());
  const double e0 = test::kinetic_energy(w);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(w.projectile(0).velocity.x, -1.0, 1e-3);
  EXPECT_NEAR(w.projectile(1).velocity.x, 3.0, 1e-3);
  EXPECT_NEAR(test::kinetic_energy(w), e0, 1e-3 * e0);
}

TEST(PhysicsFriction, ASlidingBoxStopsWhereCoulombSays) {
  // v^2 / (2 mu g) for mu = 0.5 (the geometric mean of 0.5 and 0.5), on the ground and on a box.
  const double want = 2.0 * 2.0 / (2.0 * 0.5 * 9.81);
  for (int on_box = 0; on_box < 2; ++on_box) {
    PhysicsSettings set = awake();
    set.ground_friction = 0.5;
    World w(set);
    if (on_box) w.add_box({Vec3(0, -0.5, 0), Quat(1, 0, 0, 0), Vec3(5, 0.5, 5), 0.5});
    ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.1, 0.2), 5.0, Vec3(0, 0.1, 0), Vec3(2, 0, 0))).ok());
    for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
    EXPECT_NEAR(w.projectile(0).position.x, want, 0.01 * want) << on_box;
    EXPECT_LT(glm::length(w.projectile(0).velocity), 1e-6) << on_box;
  }
  // A bone's capsule sliding along its axis on the ground (mu 0.8: bones take the ground's).
  World w(awake());
  CharacterDef def;
  def.body.translation = Vec3(0, 0.05, 0);  // resting on its 0.05 m radius
  def.velocity = Vec3(2, 0, 0);
  const int c = w.add_character(rig_from(kStickXml), def).value();
  for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
  // Semi-implicit Euler at one step a step (the articulated solver) moves each step at the
  // speed friction leaves at its end, which stops it v h / 2 short of the continuous distance.
  const double lag = test::kSolver == Solver::articulated ? 2.0 * w.settings().step / 2.0 : 0.0;
  const double bone = 2.0 * 2.0 / (2.0 * 0.8 * 9.81) - lag;
  EXPECT_NEAR(w.bone_center(c, 0).x - 0.5, bone, 0.01 * bone);
}

TEST(PhysicsBoxes, StillNeighboursThatDoNotTouchSleepApart) {
  // A cube turned 45 degrees and one set diagonally off it, 4 cm from its edge but inside its
  // bounding box, settling at different times: each sleeps on its own, and neither wakes the
  // other (they never touch).
  World w{test::physics_settings()};
  const Quat turned = glm::angleAxis(glm::radians(45.0), Vec3(0, 1, 0));
  ASSERT_TRUE(w.add_body(crate(Vec3(0.1), 2.0, Vec3(0, 0.1, 0), Vec3(0.0), turned)).ok());
  ASSERT_TRUE(w.add_body(crate(Vec3(0.1), 2.0, Vec3(0.2, 0.4, 0.2), Vec3(0.0))).ok());
  for (int k = 0; k < 240 * 3; ++k) ASSERT_TRUE(w.step().ok());
  int awake_steps = 0;
  for (int k = 0; k < 240 * 3; ++k) {
    ASSERT_TRUE(w.step().ok());
    awake_steps += (w.projectile(0).asleep ? 0 : 1) + (w.projectile(1).asleep ? 0 : 1);
  }
  EXPECT_EQ(awake_steps, 0);
}

TEST(PhysicsBounce, ABouncyStackStaysAtRest) {
  // Restitution 1 on boxes resting on each other and on the ground: their settling speeds are
  // far below bounce_speed, so nothing bounces (sleeping off, so that rest is their own).
  PhysicsSettings set = test::physics_settings();
  set.sleep_speed = 0.0;
  World w(set);
  for (int k = 0; k < 3; ++k) {
    BodyDef box = crate(Vec3(0.2, 0.1, 0.2), k == 2 ? 30.0 : 2.0, Vec3(0, 0.1 + 0.2 * k, 0), Vec3(0.0));
    box.restitution = 1.0;
    ASSERT_TRUE(w.add_body(box).ok());
  }
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  double fastest = 0.0;
  for (int k = 0; k < 240 * 4; ++k) {
    ASSERT_TRUE(w.step().ok());
    for (int p = 0; p < 3; ++p) fastest = std::max(fastest, glm::length(w.projectile(p).velocity));
  }
  EXPECT_LT(fastest, 1e-4);
}

TEST(PhysicsFriction, ABoxHoldsOnARampBelowItsFrictionAngle) {
  // tan 20 = 0.36 < mu = 0.5: static friction holds it exactly, with sleeping off (friction on
  // velocities alone would let it creep by g sin(20) h^2 each substep, about 2 mm/s).
  for (int on_plane = 0; on_plane < 2; ++on_plane) {
    PhysicsSettings set = test::physics_settings();
    set.sleep_speed = 0.0;
    set.ground = false;
    World w(set);
    const Quat ramp = glm::angleAxis(glm::radians(20.0), Vec3(0, 0, 1));
    if (on_plane) {
      w.add_plane({ramp * Vec3(0, 1, 0), 0.5, 0.5});
    } else {
      w.add_box({Vec3(0, 0, 0), ramp, Vec3(2, 0.5, 2), 0.5});
    }
    ASSERT_TRUE(w.add_body(crate(Vec3(0.2, 0.1, 0.2), 5.0, ramp * Vec3(0, 0.6, 0), Vec3(0.0), ramp)).ok());
    for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
    const Vec3 settled = w.projectile(0).position;
    for (int k = 0; k < 480; ++k) ASSERT_TRUE(w.step().ok());
    EXPECT_LT(glm::length(w.projectile(0).position - settled), 1e-6) << on_plane;
  }
}

// A slow character (every bone point slower than slow_speed) takes min_iterations passes a
// substep; faster motion, or an awake projectile, takes them all.
TEST(PhysicsPasses, ASlowStepTakesFewerPassesAndAFastOneAll) {
  if (test::kSolver != Solver::xpbd) GTEST_SKIP() << "the xpbd solver's passes";
  const PhysicsSettings set = awake();
  World w(set);
  const int c = standing_human(w);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_EQ(test::last_passes(w), set.min_iterations);  // standing
  ASSERT_TRUE(w.apply_impulse(c, 0, w.bone_center(c, 0), Vec3(0, 0, 50)).ok());  // a shove
  ASSERT_TRUE(w.step().ok());
  EXPECT_EQ(test::last_passes(w), set.iterations);

  // A stick falling from rest is slow until |v + g dt| reaches slow_speed (0.5 m/s: 0.05 s).
  PhysicsSettings air = set;
  air.ground = false;
  World f(air);
  const int s = f.add_character(rig_from(kStickXml), {}).value();
  int slow = 0, full = 0;
  for (int k = 0; k < 24; ++k) {
    const double speed = glm::length(f.bone_velocity(s, 0) + air.step * air.gravity);
    ASSERT_TRUE(f.step().ok());
    const bool want_slow = speed < air.slow_speed;
    ASSERT_EQ(test::last_passes(f), want_slow ? air.min_iterations : air.iterations) << k;
    (want_slow ? slow : full) += 1;
  }
  EXPECT_EQ(slow, 12);  // 9.81 m/s^2 x 12/240 s = 0.49 m/s
  EXPECT_EQ(full, 12);

  // An animated bone is as fast as its clip: a kinematic stick gliding at 0.4 and at 0.6 m/s.
  for (const double v : {0.4, 0.6}) {
    World g(air);
    CharacterDef glide;
    glide.mode = Mode::kinematic;
    glide.velocity = Vec3(v, 0, 0);
    ASSERT_TRUE(g.add_character(rig_from(kStickXml), glide).ok());
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(g.step().ok());
    EXPECT_EQ(test::last_passes(g), v < air.slow_speed ? air.min_iterations : air.iterations) << v;
  }

  // A box resting on the ground takes every pass while awake (a stack jitters with fewer); once
  // it sleeps, steps are slow again.
  World b{test::physics_settings()};
  ASSERT_TRUE(b.add_body(crate(Vec3(0.2), 2.0, Vec3(0, 0.2, 0), Vec3(0.0))).ok());
  ASSERT_TRUE(b.step().ok());
  EXPECT_EQ(test::last_passes(b), b.settings().iterations);
  for (int k = 0; k < 240 * 2 && !b.projectile(0).asleep; ++k) ASSERT_TRUE(b.step().ok());
  ASSERT_TRUE(b.projectile(0).asleep);
  ASSERT_TRUE(b.step().ok());
  EXPECT_EQ(test::last_passes(b), b.settings().min_iterations);

  // min_iterations = iterations: every step takes them all.
  PhysicsSettings fixed = set;
  fixed.min_iterations = fixed.iterations;
  World h(fixed);
  standing_human(h);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(h.step().ok());
  EXPECT_EQ(test::last_passes(h), fixed.iterations);
}

// Bones about to jump, and islands woken mid-step, take every pass: a switch to kinematic mode
// (the bones go to the clip over the next step), a chain weight of 0 (the bone is animated at
// once), and a slow stick gliding into a sleeping box.
TEST(PhysicsPasses, JumpsAndWakingIslandsTakeEveryPass) {
  if (test::kSolver != Solver::xpbd) GTEST_SKIP() << "the xpbd solver's passes";
  World w(awake());
  CharacterDef limp;
  limp.tone = 0.0;
  limp.body.translation = Vec3(0, 0.03, 0);
  const int c = w.add_character(human(), limp).value();
  for (int k = 0; k < 240 * 3; ++k) ASSERT_TRUE(w.step().ok());
  ASSERT_EQ(test::last_passes(w), w.settings().min_iterations);  // lying still
  w.set_mode(c, Mode::kinematic);  // back to the standing clip, from lying
  ASSERT_TRUE(w.step().ok());
  EXPECT_EQ(test::last_passes(w), w.settings().iterations);

  World v(awake());
  const int d = v.add_character(human(), limp).value();
  for (int k = 0; k < 240 * 3; ++k) ASSERT_TRUE(v.step().ok());
  ASSERT_EQ(test::last_passes(v), v.settings().min_iterations);
  ASSERT_TRUE(v.set_chain_weight(d, 0, 0.0).ok());  // the whole body follows the clip now
  ASSERT_TRUE(v.step().ok());
  EXPECT_EQ(test::last_passes(v), v.settings().iterations);

  World u{test::physics_settings()};  // sleeping on
  ASSERT_TRUE(u.add_body(crate(Vec3(0.2), 2.0, Vec3(0, 0.2, 0), Vec3(0.0))).ok());
  for (int k = 0; k < 240 * 2 && !u.projectile(0).asleep; ++k) ASSERT_TRUE(u.step().ok());
  ASSERT_TRUE(u.projectile(0).asleep);
  CharacterDef glide;
  glide.mode = Mode::kinematic;
  glide.velocity = Vec3(0.3, 0, 0);  // slower than slow_speed
  glide.body.translation = Vec3(-1.4, 0.3, 0);  // the stick's far end 0.2 m short of the box
  ASSERT_TRUE(u.add_character(rig_from(kStickXml), glide).ok());
  int steps = 0;
  while (u.projectile(0).asleep && steps < 240 * 3) {
    ASSERT_TRUE(u.step().ok());
    ++steps;
    if (u.projectile(0).asleep) {
      ASSERT_EQ(test::last_passes(u), u.settings().min_iterations) << steps;
    }
  }
  ASSERT_FALSE(u.projectile(0).asleep);
  EXPECT_EQ(test::last_passes(u), u.settings().iterations);  // woken in this step: every pass since
}

// Each character takes its own passes: a shoved one all of them, a still one far away the
// fewest, and a still one that a ball hits all of them from the touch on.
TEST(PhysicsPasses, EachCharacterTakesItsOwnPasses) {
  if (test::kSolver != Solver::xpbd) GTEST_SKIP() << "the xpbd solver's passes";
  World w(awake());
  const int a = standing_human(w);
  const int b = standing_human(w, 1.0, 5.0);  // 5 m away
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());
  const int least = w.settings().min_iterations, most = w.settings().iterations;
  ASSERT_EQ(test::last_passes(w, a), least);
  ASSERT_EQ(test::last_passes(w, b), least);
  ASSERT_TRUE(w.apply_impulse(a, 0, w.bone_center(a, 0), Vec3(0, 0, 50)).ok());
  ASSERT_TRUE(w.step().ok());
  EXPECT_EQ(test::last_passes(w, a), most);
  EXPECT_EQ(test::last_passes(w, b), least);
  EXPECT_EQ(test::last_passes(w), most);

  // A ball at 5 m/s toward b's chest: b is slow until the step the ball reaches it.
  const Vec3 chest = w.bone_center(b, 2);
  ASSERT_TRUE(w.add_body(test::ball(0.05, 0.5, chest + Vec3(0, 0, -1.0), Vec3(0, 0, 5))).ok());
  int before = 0;
  for (int k = 0; k < 120 && w.projectile(0).velocity.z > 4.5; ++k) {
    ASSERT_TRUE(w.step().ok());
    if (w.projectile(0).velocity.z > 4.5) {  // not yet hit
      EXPECT_EQ(test::last_passes(w, b), least) << k;
      ++before;
    }
  }
  EXPECT_GT(before, 30);  // 0.75 m at 5 m/s: 36 steps
  EXPECT_LT(w.projectile(0).velocity.z, 4.5);  // hit, and in that step:
  EXPECT_EQ(test::last_passes(w, b), most);
}

// Slow steps are less converged but as long: an arm raised by its muscles follows the full
// passes' angle, and a standing body's pelvis their height, over the first seconds.
TEST(PhysicsPasses, SlowStepsFollowTheFullPassesOverSeconds) {
  if (test::kSolver != Solver::xpbd) GTEST_SKIP() << "the xpbd solver's passes";
  PhysicsSettings all = no_ground();
  all.min_iterations = all.iterations;
  HangingArm some(1.0), every(1.0, all);
  int slow = 0;
  double worst = 0.0;
  for (int k = 0; k < 240; ++k) {
    some.run(some.w.settings().step);
    every.run(every.w.settings().step);
    slow += test::last_passes(some.w) < all.iterations;
    worst = std::max(worst, std::abs(some.error() - every.error()));
  }
  EXPECT_GT(slow, 200);       // the arm rises slower than 0.5 m/s at its hand
  EXPECT_LT(some.error(), 10.0);  // and it did rise, from 70 degrees off
  EXPECT_LT(worst, 0.1);      // degrees, at every step of the rise

  PhysicsSettings one = awake(), three = awake();
  three.min_iterations = three.iterations;
  World a(one), b(three);
  const int ca = standing_human(a), cb = standing_human(b);
  double sag = 0.0;
  slow = 0;
  for (int k = 0; k < 240 * 2; ++k) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
    slow += test::last_passes(a) < three.iterations;
    sag = std::max(sag, std::abs(a.bone_center(ca, 0).y - b.bone_center(cb, 0).y));
  }
  EXPECT_GT(slow, 240);
  EXPECT_LT(sag, 1e-3);  // m: the pelvis sags no more than with every pass
}


}  // namespace
}  // namespace sinew
