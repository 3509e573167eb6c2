// Joints of two and three degrees of freedom in the xpbd solver: the decomposition of a joint's
// rotation into its turns (a round trip), muscles reaching their targets on each kind of degree
// of freedom, limits, cones and the turns a joint lacks holding under hard pushes, and the
// same slow driven motion as the articulated solver's.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "ball_joint.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/physics/world.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::rig_from;

// A shoulder of three degrees of freedom at a bent rest pose (a bend with a cone, a swing about
// the clavicle's line, a twist), an elbow whose forearm twists (bend and twist), a wrist of two
// bends at a straight joint (its axes given, not square to each other's complement: 0.6/0.8)
// with a cone, and a neck that only twists (a hinge about its own line).
const char* kBallXml = R"(<skeleton name="ball" version="1">
  <bone id="clavicle" start="0 1.4 0" end="0.2 1.4 0" radius="0.03"/>
  <bone id="arm" parent="clavicle" end="0.2 1.1 0" radius="0.04"/>
  <bone id="fore" parent="arm" end="0.2 0.9 0.15" radius="0.03"/>
  <bone id="hand" parent="fore" end="0.2 0.82 0.21" radius="0.025"/>
  <bone id="neck" parent="clavicle" end="0 1.5 0.01" radius="0.03"/>
  <tendon id="abduction" start="clavicle" end="arm" min_angle="30" max_angle="180" cone="100"/>
  <tendon id="flexion" start="clavicle" end="arm" kind="swing" axis="1 0 0" min_angle="-60" max_angle="170"/>
  <tendon id="rotation" start="clavicle" end="arm" kind="twist" min_angle="-80" max_angle="80"/>
  <tendon id="elbow" start="arm" end="fore" min_angle="30" origin="0.2" insertion="0.3"/>
  <tendon id="pronation" start="arm" end="fore" kind="twist" min_angle="-85" max_angle="80"/>
  <tendon id="wrist_flex" start="fore" end="hand" axis="1 0 0" min_angle="100"/>
  <tendon id="wrist_dev" start="fore" end="hand" axis="0 0.6 0.8" min_angle="140" cone="60"/>
  <tendon id="neck_turn" start="clavicle" end="neck" kind="twist" min_angle="-75" max_angle="75"/>
  <muscle id="adductor" bone="clavicle" tendon="abduction"/>
  <muscle id="deltoid" bone="arm" tendon="abduction" action="extend"/>
  <muscle id="front" bone="arm" tendon="flexion"/>
  <muscle id="back" bone="arm" tendon="flexion" action="extend"/>
  <muscle id="inward" bone="arm" tendon="rotation"/>
  <muscle id="outward" bone="arm" tendon="rotation" action="extend"/>
  <muscle id="biceps" bone="arm" tendon="elbow"/>
  <muscle id="triceps" bone="arm" tendon="elbow" action="extend"/>
  <muscle id="pronator" bone="fore" tendon="pronation"/>
  <muscle id="supinator" bone="fore" tendon="pronation" action="extend"/>
  <muscle id="wrist_flexor" bone="fore" tendon="wrist_flex"/>
  <muscle id="wrist_extensor" bone="fore" tendon="wrist_flex" action="extend"/>
  <muscle id="radial" bone="hand" tendon="wrist_dev"/>
  <muscle id="ulnar" bone="hand" tendon="wrist_dev" action="extend"/>
  <muscle id="turn_left" bone="neck" tendon="neck_turn"/>
  <muscle id="turn_right" bone="neck" tendon="neck_turn" action="extend"/>
</skeleton>)";

constexpr int kClavicle = 0, kArm = 1, kFore = 2, kHand = 3, kNeck = 4;

PhysicsSettings settings(Solver solver, bool gravity) {
  PhysicsSettings s;
  s.solver = solver;
  s.ground = false;
  if (!gravity) s.gravity = Vec3(0.0);
  return s;
}

// The rig's character hanging from its clavicle, which follows the (still) animation.
struct Hanging {
  World w;
  int c = -1;
  Hanging(Solver solver, bool gravity, double tone) : w(settings(solver, gravity)) {
    CharacterDef def;
    def.tone = tone;
    c = w.add_character(rig_from(kBallXml), def).value();
    EXPECT_TRUE(w.set_chain_weight(c, kClavicle, 0.0).ok());
    EXPECT_TRUE(w.set_chain_weight(c, kArm, 1.0).ok());
    EXPECT_TRUE(w.set_chain_weight(c, kNeck, 1.0).ok());
  }
  const Rig& rig() const { return w.skeleton(c).rig(); }
  int tendon(const char* id) const { return rig().tendon_index.find(id); }
  void run(double seconds) {
    for (int k = 0; k < static_cast<int>(std::lround(seconds / w.settings().step)); ++k) {
      ASSERT_TRUE(w.step().ok());
    }
  }
  // The joint of bone b's rotation relative to its parent, from the bodies (rest model frame).
  Quat relative(int b) const {
    const int p = rig().bone_parent[b];
    return glm::normalize(glm::conjugate(w.bone_rotation(c, p)) * w.bone_rotation(c, b));
  }
  // deg: how far a joint's relative rotation lies from the one its reported turns compose (a
  // turn it lacks at 0): what the joint does that its degrees of freedom cannot.
  double off_joint(int b) const {
    BallJoint j;
    EXPECT_TRUE(ball_joint(rig(), b, j));
    Turns f{0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      if (j.tendon[k] >= 0) f[k] = w.character_state(c).flexion[j.tendon[k]];
    }
    const Quat d = compose(j, f) * glm::conjugate(relative(b));
    return 2.0 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w)) * kRadToDeg;
  }
  // deg: how far a joint's relative rotation lies past its limits and cone (and the turns it
  // lacks), at most: its angle from the rotation of nearest_held, which the joint allows. (Near
  // gimbal lock, where the first and third turns move the bone alike, a tiny rotation past the
  // limits can be several degrees of a turn past its own: this measures the rotation.)
  double past_limits(int b) const {
    BallJoint j;
    EXPECT_TRUE(ball_joint(rig(), b, j));
    const Quat rel = relative(b);
    const Quat d = compose(j, nearest_held(j, decompose(j, rel))) * glm::conjugate(rel);
    return 2.0 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w)) * kRadToDeg;
  }
};

TEST(BallXpbd, DecompositionRoundTrip) {
  // Random turns within each joint's limits and cone compose to a rotation whose decomposition
  // gives them back. Each joint here has one turn of a range under 180 degrees (or one it lacks,
  // held at 0), so that the second solution (the first and third turned by a half turn) lies
  // outside; draws within 0.06 degrees of gimbal lock (carried axes nearly dependent, where the
  // first and third turns are only known as a sum) are skipped.
  const auto rig = rig_from(kBallXml);
  ASSERT_TRUE(rig);
  std::mt19937 gen(20);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int joints = 0;
  for (const int b : {kArm, kFore, kHand}) {
    BallJoint j;
    ASSERT_TRUE(ball_joint(*rig, b, j)) << rig->bone_id[b];
    ++joints;
    double worst = 0.0;
    int checked = 0;
    for (int n = 0; n < 3000; ++n) {
      Turns f{};
      for (int k = 0; k < 3; ++k) f[k] = j.lo[k] + unit(gen) * (j.hi[k] - j.lo[k]);
      f = held(j, f);
      const std::array<Vec3, 3> a = carried_axes(j, f);
      if (std::abs(glm::dot(a[0], glm::cross(a[1], a[2]))) < 1e-3) continue;
      const Turns g = decompose(j, compose(j, f));
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(g[k] - f[k]));
      ++checked;
    }
    EXPECT_GT(checked, 2900) << rig->bone_id[b];
    EXPECT_LT(worst, 1e-9) << rig->bone_id[b];
  }
  EXPECT_EQ(joints, 3);
  BallJoint hinge;
  EXPECT_FALSE(ball_joint(*rig, kNeck, hinge));  // the neck: one degree of freedom, a hinge
}

// rad: the angle of the turn between two rotations.
double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a * glm::conjugate(b);
  return 2.0 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w));
}

TEST(BallXpbd, ACorrectionNearGimbalLockIsTheLeastTurn) {
  // The shoulder's swing at 85 degrees, 5 from gimbal lock (its bend and twist axes nearly in
  // line), its twist 5.65 degrees past its limit (80), inside its cone: clamping the twist alone
  // would turn the arm 5.65 degrees; the nearest rotation within the limits is a tenth of that
  // away (the bend takes most of it). Within them, the turns are kept.
  const auto rig = rig_from(kBallXml);
  ASSERT_TRUE(rig);
  BallJoint j;
  ASSERT_TRUE(ball_joint(*rig, kArm, j));
  const Turns f{-30.0 * kDegToRad, 85.0 * kDegToRad, 85.65 * kDegToRad};
  const Turns g = nearest_held(j, f), clamped = held(j, f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(g[k], j.lo[k] - 1e-12);
    EXPECT_LE(g[k], j.hi[k] + 1e-12);
  }
  EXPECT_LE(std::hypot(g[0], g[1]), j.cone + 1e-12);
  EXPECT_NEAR(angle_between(compose(j, clamped), compose(j, f)) * kRadToDeg, 5.65, 1e-9);
  EXPECT_LT(angle_between(compose(j, g), compose(j, f)) * kRadToDeg, 0.6);
  const Turns inside{-20.0 * kDegToRad, 40.0 * kDegToRad, 10.0 * kDegToRad};
  EXPECT_EQ(nearest_held(j, inside), inside);
  // Random turns up to 10 degrees past the limits (no cone): the nearest is never farther than
  // the clamp, but for the first order's error (0.05 degree).
  j.cone = 0.0;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double gain = 0.0;  // the largest saving, rad
  for (int n = 0; n < 5000; ++n) {
    Turns t{};
    for (int k = 0; k < 3; ++k) {
      const double past = 10.0 * kDegToRad;
      t[k] = j.lo[k] - past + unit(gen) * (j.hi[k] - j.lo[k] + 2.0 * past);
    }
    const Quat q = compose(j, t);
    const double nearest = angle_between(compose(j, nearest_held(j, t)), q);
    const double clamp = angle_between(compose(j, held(j, t)), q);
    EXPECT_LE(nearest, clamp + 0.05 * kDegToRad);
    gain = std::max(gain, clamp - nearest);
  }
  EXPECT_GT(gain * kRadToDeg, 5.0);  // near gimbal lock
}

TEST(BallXpbd, AKinematicPoseReportsTheDriversFlexions) {
  // The world's bodies from the driver's pose and back: each flexion the same to 1e-9, through
  // the bones' world rotations under a turned body transform.
  World w(settings(Solver::xpbd, true));
  CharacterDef def;
  def.mode = Mode::kinematic;
  def.body.rotation = glm::normalize(Quat(0.9, 0.1, -0.3, 0.2));
  def.body.translation = Vec3(1, 2, 3);
  const int c = w.add_character(rig_from(kBallXml), def).value();
  const Rig& r = w.skeleton(c).rig();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> command(0.0, 1.0);
  for (int pose = 0; pose < 20; ++pose) {
    for (int m = 0; m < r.muscle_count(); ++m) {
      ASSERT_TRUE(w.skeleton(c).contract(m, command(gen) < 0.5 ? 0.0 : command(gen)).ok());
    }
    ASSERT_TRUE(w.step().ok());
    const State& driver = w.skeleton(c).state();
    const State& out = w.character_state(c);
    for (int t = 0; t < r.tendon_count(); ++t) {
      EXPECT_NEAR(out.flexion[t], driver.flexion[t], 1e-9) << r.tendon_id[t] << " pose " << pose;
    }
  }
}

// Each kind of degree of freedom, driven alone from rest without gravity: it reaches the
// driver's flexion, and the joint's other turns stay at theirs.
void expect_reaches(const char* muscle, const char* tendon) {
  Hanging h(Solver::xpbd, false, 1.0);
  ASSERT_TRUE(h.w.skeleton(h.c).contract(muscle, 0.5).ok());
  h.run(2.0);
  const Rig& r = h.rig();
  const int t = h.tendon(tendon);
  const State& driver = h.w.skeleton(h.c).state();
  const State& s = h.w.character_state(h.c);
  EXPECT_GT(std::abs(driver.flexion[t]) * kRadToDeg, 20.0) << muscle;  // a real move
  for (int u = 0; u < r.tendon_count(); ++u) {
    EXPECT_NEAR(s.flexion[u] * kRadToDeg, driver.flexion[u] * kRadToDeg, 0.5) << muscle << ": " << r.tendon_id[u];
  }
  for (const int b : {kArm, kFore, kHand}) EXPECT_LT(h.off_joint(b), 0.05) << muscle;
}

TEST(BallXpbd, ABendSwingOrTwistDrivenAloneReachesItsTarget) {
  expect_reaches("deltoid", "abduction");    // a bend among three
  expect_reaches("front", "flexion");        // a swing
  expect_reaches("inward", "rotation");      // a twist among three
  expect_reaches("pronator", "pronation");   // a twist after a bend
  expect_reaches("radial", "wrist_dev");     // the second of two bends
  expect_reaches("turn_left", "neck_turn");  // a twist alone (a hinge)
}

// How a limp arm (under gravity) takes a hard push over 1 s: the worst rotation of any joint
// past its limits and cone (past_limits), the worst turn a joint makes that it lacks (off_joint),
// degrees, and how far the shoulder's twist and swing went.
struct Push {
  double past = 0.0, off = 0.0, twist = 0.0, swing = 0.0;
};
Push push(int bone, const Vec3& offset, const Vec3& impulse, bool first_twisted = false,
          bool couple = false) {
  Hanging h(Solver::xpbd, true, 0.0);
  if (first_twisted) {  // a small twist at the arm's end, 1 s before
    const BoneSegment arm = h.w.bones(h.c)[kArm];
    EXPECT_TRUE(h.w.apply_impulse(h.c, kArm, arm.end + Vec3(0.04, 0, 0), Vec3(0, 0, 3)).ok());
    h.run(1.0);
  }
  const int rotation = h.tendon("rotation"), abduction = h.tendon("abduction"), flexion = h.tendon("flexion");
  Push out;
  EXPECT_TRUE(h.w.apply_impulse(h.c, bone, h.w.bones(h.c)[bone].end + offset, impulse).ok());
  if (couple) {
    EXPECT_TRUE(h.w.apply_impulse(h.c, bone, h.w.bones(h.c)[bone].end - offset, -impulse).ok());
  }
  for (int k = 0; k < 240; ++k) {
    EXPECT_TRUE(h.w.step().ok());
    const State& s = h.w.character_state(h.c);
    out.swing = std::max(out.swing, std::hypot(s.flexion[abduction], s.flexion[flexion]) * kRadToDeg);
    out.twist = std::max(out.twist, std::abs(s.flexion[rotation]) * kRadToDeg);
    for (const int b : {kArm, kFore, kHand}) {
      out.past = std::max(out.past, h.past_limits(b));
      out.off = std::max(out.off, h.off_joint(b));
    }
  }
  return out;
}

TEST(BallXpbd, TwistAndConeLimitsHoldUnderAHardPush) {
  // A limp arm (with its forearm and hand 3 kg) twisted at its end by two opposite impulses of
  // 40 or 80 N s, 4 cm either side of its axis; struck at its end forward or sideways with 20 or
  // 40 N s (up to 13 m/s), into its cone; struck forward 1 s after a small twist; or its hand
  // twisted: each joint's rotation stays within 1 degree of its limits and cone, and makes no
  // turn it lacks (the hinge tests' slack).
  for (const double j : {20.0, 40.0}) {
    const Push twist = push(kArm, Vec3(0.04, 0, 0), Vec3(0, 0, 2.0 * j), false, true);
    EXPECT_GT(twist.twist, 79.0) << j;  // to its limit
    const Push forward = push(kArm, Vec3(0.0), Vec3(0, 0, -j));
    const Push sideways = push(kArm, Vec3(0.0), Vec3(-j, 0, 0));
    EXPECT_GT(std::max(forward.swing, sideways.swing), 99.0) << j;  // to the cone
    const Push after_twist = push(kArm, Vec3(0.0), Vec3(0, 0, -j), true);
    const Push hand = push(kHand, Vec3(0.025, 0, 0), Vec3(0, 0.6 * j / 10, -0.8 * j / 10));
    for (const Push& p : {twist, forward, sideways, after_twist, hand}) {
      EXPECT_LT(p.past, 1.0) << j;
      EXPECT_LT(p.off, 1.0) << j;
    }
  }
}

TEST(BallXpbd, ATwoDofJointKeepsItsTwistAtZero) {
  // The wrist (two bends, no twist) twisted hard at the hand, the forearm (a bend and a twist)
  // swung hard sideways, across its bend: neither makes the turn it lacks.
  Hanging h(Solver::xpbd, false, 0.0);
  double worst_hand = 0.0, worst_fore = 0.0;
  const BoneSegment hand = h.w.bones(h.c)[kHand];
  const Vec3 dir = glm::normalize(hand.end - hand.start);
  const Vec3 side = glm::normalize(glm::cross(dir, Vec3(1, 0, 0)));
  ASSERT_TRUE(h.w.apply_impulse(h.c, kHand, hand.end + 0.025 * Vec3(1, 0, 0), 1.0 * side).ok());
  const BoneSegment fore = h.w.bones(h.c)[kFore];
  ASSERT_TRUE(h.w.apply_impulse(h.c, kFore, fore.end, Vec3(3, 0, 0)).ok());
  for (int k = 0; k < 240; ++k) {
    ASSERT_TRUE(h.w.step().ok());
    worst_hand = std::max(worst_hand, h.off_joint(kHand));
    worst_fore = std::max(worst_fore, h.off_joint(kFore));
  }
  EXPECT_LT(worst_hand, 0.5);
  EXPECT_LT(worst_fore, 0.5);
}

TEST(BallXpbd, ASlowDrivenMotionMatchesTheArticulatedSolver) {
  // The arm hanging under gravity, its shoulder (all three turns), elbow, forearm and wrist held
  // by their muscles at 30% of the commands below for 1 s, then driven slowly to them (ramped
  // over 2 s, then held 1 s; a bend straight at rest starts away from it, where its angle
  // changes fast with its command):
  // both solvers follow it within 1.5 degrees of each other on every turn. (They differ in
  // transients: the paper's hinge arm under gravity, its biceps ramped the same from rest,
  // differs by up to 10 degrees in its first 0.3 s, xpbd's bones having twice the inertia.)
  Hanging x(Solver::xpbd, true, 1.0), a(Solver::articulated, true, 1.0);
  const Rig& r = x.rig();
  const char* muscles[] = {"deltoid", "front", "inward", "biceps", "supinator", "wrist_flexor", "radial"};
  const double peak[] = {0.6, 0.5, 0.4, 0.5, 0.5, 0.4, 0.3};
  auto command = [&](double ramp) {
    for (int m = 0; m < 7; ++m) {
      ASSERT_TRUE(x.w.skeleton(x.c).contract(muscles[m], peak[m] * (0.3 + 0.7 * ramp)).ok());
      ASSERT_TRUE(a.w.skeleton(a.c).contract(muscles[m], peak[m] * (0.3 + 0.7 * ramp)).ok());
    }
  };
  command(0.0);
  x.run(1.0);
  a.run(1.0);
  const int ramp_steps = 480;
  double worst = 0.0;
  int worst_tendon = -1;
  for (int k = 0; k < ramp_steps + 240; ++k) {
    command(std::min(k / double(ramp_steps), 1.0));
    ASSERT_TRUE(x.w.step().ok());
    ASSERT_TRUE(a.w.step().ok());
    for (int t = 0; t < r.tendon_count(); ++t) {
      const double d = std::abs(x.w.character_state(x.c).flexion[t] - a.w.character_state(a.c).flexion[t]);
      if (d > worst) worst = d, worst_tendon = t;
    }
  }
  EXPECT_LT(worst * kRadToDeg, 1.5) << (worst_tendon >= 0 ? r.tendon_id[worst_tendon] : "");
  // And the motion is one: the shoulder moved far from rest.
  EXPECT_GT(std::abs(x.w.character_state(x.c).flexion[x.tendon("flexion")]) * kRadToDeg, 30.0);
}

}  // namespace
}  // namespace sinew
