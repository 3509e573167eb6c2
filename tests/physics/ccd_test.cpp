// Continuous collision (docs/physics.md, "Fast bodies"): fast projectiles hit what lies in
// their path over a step, push it with the momentum they bring, and never pass through a thin
// wall or a limb; a fast ball that passes by is not stopped. Run for each solver.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/physics/world.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::load_or_fail;
using test::models_dir;
using test::ball;
using test::rig_from;

const char* kStickXml = R"(<skeleton name="stick" version="1">
  <bone id="stick" start="0 0 0" end="0 1 0" radius="0.03"/>
</skeleton>)";

PhysicsSettings free_space() {
  PhysicsSettings s = test::physics_settings();
  s.ground = false;
  s.gravity = Vec3(0.0);
  return s;
}

// A 0.4 kg ball at 1000 m/s into a standing human's forearm, in free space (no gravity or ground
// to add impulses): the step of the hit keeps the total linear momentum to rounding with both
// solvers (the contact impulses are equal and opposite; xpbd's bodies' momenta add exactly, and
// the articulated step ends with the momentum its impulses gave: docs/format.md, "Momentum
// kept"; without that, its semi-implicit Euler step through the hit's large turn of the limb
// erred by 15 N s). The state stays finite and nothing runs away.
TEST(PhysicsCcd, ABulletIntoAHumanKeepsTheMomentumAndStaysFinite) {
  World w(free_space());
  const int c = w.add_character(load_or_fail(models_dir() + "/human.xml"), {}).value();
  (void)c;
  ASSERT_TRUE(w.add_body(ball(0.06, 0.4, Vec3(1.2, 0.94, 0.02), Vec3(-1000, 0, 0))).ok());
  const Vec3 before = test::momentum(w);
  ASSERT_NEAR(before.x, -400.0, 1e-9);
  const Status s = w.step();
  EXPECT_TRUE(s.ok()) << s.errors()[0].message;
  // The ball met the body this step: it is slower, and the body took the difference.
  EXPECT_GT(w.projectile(0).velocity.x, -900.0);
  EXPECT_LT(glm::length(test::momentum(w) - before), 1e-9 * 400.0);
  for (int k = 0; k < 60; ++k) {
    const Status t = w.step();
    EXPECT_TRUE(t.ok()) << t.errors()[0].message;
  }
  EXPECT_TRUE(test::all_finite(w));
}

// On the ground, standing, for a second: finite, no runaway, and the body was pushed.
TEST(PhysicsCcd, ABulletIntoAStandingHumanPushesItAndNothingRunsAway) {
  World w(test::physics_settings());
  CharacterDef def;
  def.body.translation = Vec3(0, 0.03, 0);
  const int c = w.add_character(load_or_fail(models_dir() + "/human.xml"), def).value();
  ASSERT_TRUE(w.add_body(ball(0.06, 0.4, Vec3(1.2, 0.97, 0.02), Vec3(-1000, 0, 0))).ok());
  for (int k = 0; k < 240; ++k) {
    const Status t = w.step();
    ASSERT_TRUE(t.ok()) << t.errors()[0].message;
  }
  EXPECT_TRUE(test::all_finite(w));
  EXPECT_LT(w.bones(c)[0].start.x, -0.05);  // the hit pushed it toward -x
}

// A 1 cm ball at 50, 300 and 1000 m/s at a 1 cm thick static wall: it stops at the wall's near
// face, never past it.
TEST(PhysicsCcd, AFastSmallBallDoesNotPassAThinWall) {
  for (const double speed : {50.0, 300.0, 1000.0}) {
    World w(free_space());
    w.add_box({Vec3(0.0), Quat(1, 0, 0, 0), Vec3(0.005, 1.0, 1.0), 0.5});
    ASSERT_TRUE(w.add_body(ball(0.01, 0.01, Vec3(2.0, 0.1, 0.0), Vec3(-speed, 0, 0))).ok());
    for (int k = 0; k < 60; ++k) ASSERT_TRUE(w.step().ok());
    const auto p = w.projectile(0);
    EXPECT_GT(p.position.x, 0.005 + 0.01 - 1e-3) << speed << " m/s";
    EXPECT_NEAR(p.velocity.x, 0.0, 0.01) << speed << " m/s";  // stopped: neither through nor bounced back
    EXPECT_TRUE(test::all_finite(w));
  }
}

// A 1 cm, 10 g ball at a free 3 cm thick stick across its path: the ball stays on its near
// side and both leave together with the ball's momentum.
TEST(PhysicsCcd, AFastSmallBallDoesNotPassALimbAndPushesIt) {
  for (const double speed : {50.0, 300.0, 1000.0}) {
    World w(free_space());
    const int c = w.add_character(rig_from(kStickXml), {}).value();
    ASSERT_TRUE(w.add_body(ball(0.01, 0.01, Vec3(2.0, 0.5, 0.0), Vec3(-speed, 0, 0))).ok());
    const Vec3 before = test::momentum(w);
    for (int k = 0; k < 60; ++k) ASSERT_TRUE(w.step().ok());
    const auto p = w.projectile(0);
    const Vec3 stick = w.bone_center(c, 0);
    EXPECT_GT(p.position.x - stick.x, 0.03 + 0.01 - 2e-3) << speed << " m/s";
    EXPECT_LT(w.bone_velocity(c, 0).x, -0.01 * speed * 0.01 / w.bone_mass(c, 0)) << speed << " m/s";
    EXPECT_LT(glm::length(test::momentum(w) - before), 0.01 * glm::length(before)) << speed << " m/s";
    EXPECT_TRUE(test::all_finite(w));
  }
}

// A 1000 m/s ball passing 5 cm beside a stick flies on untouched (no contact from its path's
// nearness alone).
TEST(PhysicsCcd, AFastBallPassingByIsNotStopped) {
  World w(free_space());
  const int c = w.add_character(rig_from(kStickXml), {}).value();
  ASSERT_TRUE(w.add_body(ball(0.01, 0.01, Vec3(2.0, 0.5, 0.09), Vec3(-1000, 0, 0))).ok());
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(w.step().ok());
  EXPECT_NEAR(w.projectile(0).velocity.x, -1000.0, 1e-9);
  EXPECT_EQ(glm::length(w.bone_velocity(c, 0)), 0.0);
}

// A kinematic stick swept at 60 m/s through a ball asleep on the ground wakes it and knocks it
// on: the swept contact wakes a sleeper as a discrete one does (a sleeper's mass is set aside,
// which once made the pair look like two bodies that never move).
TEST(PhysicsCcd, AFastKinematicBoneWakesTheSleeperItSweepsThrough) {
  World w(test::physics_settings());
  ASSERT_TRUE(w.add_body(ball(0.1, 1.0, Vec3(0.0, 0.1, 0.0), Vec3(0.0))).ok());
  for (int k = 0; k < 480 && !w.projectile(0).asleep; ++k) ASSERT_TRUE(w.step().ok());
  ASSERT_TRUE(w.projectile(0).asleep);
  CharacterDef def;
  def.mode = Mode::kinematic;
  def.body.translation = Vec3(-3.0, 0.0, 0.0);
  def.velocity = Vec3(60.0, 0.0, 0.0);  // 0.25 m a step: past its 3 cm thickness in a substep
  ASSERT_TRUE(w.add_character(rig_from(kStickXml), def).ok());
  for (int k = 0; k < 24; ++k) ASSERT_TRUE(w.step().ok());  // it passes x = 0 at step 12
  const auto p = w.projectile(0);
  EXPECT_FALSE(p.asleep);
  EXPECT_GT(p.velocity.x, 1.0);
  EXPECT_TRUE(test::all_finite(w));
}

}  // namespace
}  // namespace sinew
