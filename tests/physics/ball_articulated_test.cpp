// Joints of two and three degrees of freedom in the articulated solver, against mechanics worked
// by hand: the core's forward kinematics, a pendulum's period about each degree of freedom alone,
// energy and momentum kept without drives, drives reaching their targets, and limits and cones
// holding under a hard push.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "articulation.hpp"
#include "sinew/core/solver.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::bundled_models;
using test::load_or_fail;
using test::rig_from;

Articulation build(const Rig& rig, double density = 1000.0) {
  const auto radii = capsule_radii(rig, {}, 1.0);
  EXPECT_TRUE(radii.ok());
  auto a = Articulation::build(rig, 1.0, capsule_bodies(rig, 1.0, radii.value(), density));
  EXPECT_TRUE(a.ok());
  return a.value();
}

ArticulationSettings weightless() {
  ArticulationSettings s;
  s.gravity = Vec3(0.0);
  return s;
}

// A chain of ball joints at a bent rest pose: a 3-dof shoulder whose twist is declared before
// its bend (so its degrees of freedom are not in the tendons' order), an elbow with a twist, and
// a 2-dof wrist with a cone; limits wide enough that motions below stay clear of them.
const char* kChainXml = R"(<skeleton name="ball_chain" version="1">
  <bone id="base" start="0 0 0" end="0.1 0 0" radius="0.03"/>
  <bone id="upper" parent="base" end="0.1 -0.5 0" radius="0.03"/>
  <bone id="lower" parent="upper" end="0.1 -0.5 0.4" radius="0.025"/>
  <bone id="hand" parent="lower" end="0.12 -0.8 0.65" radius="0.02"/>
  <tendon id="upper_twist" start="base" end="upper" kind="twist" min_angle="-170" max_angle="170"/>
  <tendon id="upper_bend" start="base" end="upper" min_angle="2" max_angle="178"/>
  <tendon id="upper_swing" start="base" end="upper" kind="swing" axis="1 0 0" min_angle="-170" max_angle="170"/>
  <tendon id="elbow" start="upper" end="lower" min_angle="10" max_angle="180"/>
  <tendon id="forearm" start="upper" end="lower" kind="twist" min_angle="-170" max_angle="170"/>
  <tendon id="wrist_bend" start="lower" end="hand" min_angle="20" max_angle="180"/>
  <tendon id="wrist_swing" start="lower" end="hand" kind="swing" axis="0 0.64 0.77" min_angle="-170" max_angle="170" cone="160"/>
</skeleton>)";

// A thick chain hanging straight from a pivot bone along +x: a 3-dof shoulder (its twist declared
// first), an elbow that swings and twists, and a wrist of two swings in a cone. Its hanging pose
// lies well inside every limit, and its bones are thick enough that no twist spins up fast.
const char* kHangingXml = R"(<skeleton name="ball_hanging" version="1">
  <bone id="base" start="0 0 0" end="0.1 0 0" radius="0.07"/>
  <bone id="upper" parent="base" end="0.1 -0.5 0" radius="0.07"/>
  <bone id="lower" parent="upper" end="0.1 -0.9 0" radius="0.06"/>
  <bone id="hand" parent="lower" end="0.1 -1.1 0" radius="0.05"/>
  <tendon id="upper_twist" start="base" end="upper" kind="twist" min_angle="-170" max_angle="170"/>
  <tendon id="upper_bend" start="base" end="upper" min_angle="10" max_angle="170"/>
  <tendon id="upper_swing" start="base" end="upper" kind="swing" axis="1 0 0" min_angle="-80" max_angle="80"/>
  <tendon id="elbow" start="upper" end="lower" kind="swing" axis="1 0 0" min_angle="-150" max_angle="150"/>
  <tendon id="forearm" start="upper" end="lower" kind="twist" min_angle="-170" max_angle="170"/>
  <tendon id="wrist_flex" start="lower" end="hand" kind="swing" axis="1 0 0" min_angle="-80" max_angle="80"/>
  <tendon id="wrist_dev" start="lower" end="hand" kind="swing" axis="0 0 1" min_angle="-80" max_angle="80" cone="75"/>
</skeleton>)";

// A rod (1 m, 2 cm thick) hanging from a pivot along +x, on a joint with all three kinds: a bend
// about z (implied by the bent rest pose), a swing about x and a twist about the rod itself.
const char* kPendulumXml = R"(<skeleton name="ball_pendulum" version="1">
  <bone id="pivot" start="-0.1 0 0" end="0 0 0"/>
  <bone id="rod" parent="pivot" end="0 -1 0" radius="0.02"/>
  <tendon id="bend" start="pivot" end="rod" min_angle="10" max_angle="170"/>
  <tendon id="swing" start="pivot" end="rod" kind="swing" axis="1 0 0" min_angle="-80" max_angle="80"/>
  <tendon id="twist" start="pivot" end="rod" kind="twist" min_angle="-90" max_angle="90"/>
</skeleton>)";

// The same joint with a narrow twist and a 40-degree cone on its swing, for the limits.
const char* kLimitedXml = R"(<skeleton name="ball_limited" version="1">
  <bone id="pivot" start="-0.1 0 0" end="0 0 0"/>
  <bone id="rod" parent="pivot" end="0 -1 0" radius="0.02"/>
  <tendon id="bend" start="pivot" end="rod" min_angle="10" max_angle="170" cone="40"/>
  <tendon id="swing" start="pivot" end="rod" kind="swing" axis="1 0 0" min_angle="-80" max_angle="80"/>
  <tendon id="twist" start="pivot" end="rod" kind="twist" min_angle="-30" max_angle="30"/>
</skeleton>)";

// A torso and an arm hanging from it on a shoulder of two swings (about x, then z) and a twist,
// limited to 170 degrees each way (kWideShoulderXml: the first swing and the twist to 180, so
// that both of a rotation's decompositions lie within them). Its gimbal lock, where the twist's
// axis meets the first swing's, is the arm along x.
const char* kShoulderXml = R"(<skeleton name="shoulder" version="1">
  <bone id="torso" start="0 -0.4 0" end="0 0 0" radius="0.12"/>
  <bone id="arm" parent="torso" end="0 -0.6 0" radius="0.04"/>
  <tendon id="flex" start="torso" end="arm" kind="swing" axis="1 0 0" min_angle="-170" max_angle="170"/>
  <tendon id="abduct" start="torso" end="arm" kind="swing" axis="0 0 1" min_angle="-170" max_angle="170"/>
  <tendon id="turn" start="torso" end="arm" kind="twist" min_angle="-170" max_angle="170"/>
</skeleton>)";
const char* kWideShoulderXml = R"(<skeleton name="wide_shoulder" version="1">
  <bone id="torso" start="0 -0.4 0" end="0 0 0" radius="0.12"/>
  <bone id="arm" parent="torso" end="0 -0.6 0" radius="0.04"/>
  <tendon id="flex" start="torso" end="arm" kind="swing" axis="1 0 0" min_angle="-180" max_angle="180"/>
  <tendon id="abduct" start="torso" end="arm" kind="swing" axis="0 0 1" min_angle="-170" max_angle="170"/>
  <tendon id="turn" start="torso" end="arm" kind="twist" min_angle="-180" max_angle="180"/>
</skeleton>)";

std::vector<double> random_flexions(const Rig& r, std::mt19937& rng, double share = 1.0) {
  std::vector<double> f(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) {
    std::uniform_real_distribution<double> in(share * min_flexion(r, t), share * max_flexion(r, t));
    f[t] = in(rng);
  }
  return f;
}

// With the root where the rest pose puts it, each bone lies and turns as the core's
// update_bones() puts it for the same flexions, whatever order the tendons were declared in.
TEST(BallArticulated, PoseRoundTripsWithTheCoresKinematics) {
  std::vector<std::shared_ptr<const Rig>> rigs{rig_from(kChainXml), rig_from(test::kBallXml)};
  for (const std::string& path : bundled_models()) rigs.push_back(load_or_fail(path));
  std::mt19937 rng(7);
  for (const auto& rig : rigs) {
    ASSERT_NE(rig, nullptr);
    const Rig& r = *rig;
    Articulation a = build(r);
    const Vec3 root = a.center(0);
    const Quat turn = a.rotation(0);
    for (int trial = 0; trial < 20; ++trial) {
      State s = make_state(r);
      s.flexion = random_flexions(r, rng);
      update_bones(r, s);
      a.set_pose(root, turn, s.flexion);
      for (int b = 0; b < r.bone_count(); ++b) {
        ASSERT_LT(glm::length(a.start(b) - s.start[b]), 1e-9) << r.name << " " << r.bone_id[b];
        ASSERT_LT(glm::length(a.end(b) - s.end[b]), 1e-9) << r.name << " " << r.bone_id[b];
        const Quat q = a.rotation(b) * glm::conjugate(r.bone_rest_frame[b]);
        ASSERT_GT(std::abs(glm::dot(q, s.rotation[b])), 1.0 - 1e-12) << r.name << " " << r.bone_id[b];
      }
      for (int t = 0; t < r.tendon_count(); ++t) ASSERT_EQ(a.flexion(t), s.flexion[t]);
    }
  }
}

// The joint-space inertia gives the bodies' kinetic energy, u^T M u / 2, in any pose and motion.
TEST(BallArticulated, JointSpaceInertiaGivesTheBodiesKineticEnergy) {
  for (const char* xml : {kChainXml, kHangingXml, test::kBallXml}) {
    const auto rig = rig_from(xml);
    ASSERT_NE(rig, nullptr);
    Articulation a = build(*rig);
    std::mt19937 rng(5);
    a.set_pose(Vec3(0.2, 1.0, -0.1), glm::normalize(Quat(0.9, 0.2, -0.3, 0.1)), random_flexions(*rig, rng));
    std::vector<double> rates(a.tendon_count());
    for (int t = 0; t < a.tendon_count(); ++t) rates[t] = std::sin(1.0 + 3.0 * t);
    a.set_velocity(Vec3(0.3, -0.2, 0.5), Vec3(0.4, -1.0, 0.7), rates);
    const std::vector<double> M = a.mass_matrix();
    const std::span<const double> u = a.velocities();
    const int n = a.dof_count();
    double e = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) e += 0.5 * u[i] * M[i * n + j] * u[j];
    }
    EXPECT_GT(a.kinetic_energy(), 0.1);
    EXPECT_NEAR(e, a.kinetic_energy(), 1e-10 * a.kinetic_energy()) << rig->name;
    // A hinge's velocity is its rate; a ball's three are its relative spin, from which its
    // turns' rates read back.
    for (int t = 0; t < a.tendon_count(); ++t) {
      if (rig->bone_dof_count[rig->tendon_end[t]] < 3) {
        EXPECT_EQ(u[a.dof(t)], rates[t]);
      }
      EXPECT_NEAR(a.flexion_rate(t), rates[t], 1e-12) << rig->tendon_id[t];
    }
  }
}

// Each degree of freedom's axis is the core's tendon axis carried by the parent and the joint's
// earlier turns, and a joint spins by the sum of its rates times them.
TEST(BallArticulated, AJointSpinsAboutItsCarriedAxes) {
  const auto rig = rig_from(kChainXml);
  ASSERT_NE(rig, nullptr);
  const Rig& r = *rig;
  Articulation a = build(r);
  std::mt19937 rng(3);
  a.set_fixed_root(true);
  a.set_pose(a.center(0), a.rotation(0), random_flexions(r, rng, 0.5));
  std::vector<double> rates(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) rates[t] = 0.3 + 0.1 * t;
  a.set_velocity(Vec3(0.0), Vec3(0.0), rates);
  for (int b = 1; b < r.bone_count(); ++b) {
    Vec3 spin(0.0);
    for (int k = 0; k < r.bone_dof_count[b]; ++k) {
      const int t = r.bone_dofs[r.bone_dof_start[b] + k];
      spin += rates[t] * a.dof_axis(t);
    }
    EXPECT_LT(glm::length(a.spin(b) - a.spin(r.bone_parent[b]) - spin), 1e-12) << r.bone_id[b];
  }
  // Numerically: the turn over a short time is the spin's.
  const double dt = 1e-6;
  std::vector<double> later(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) later[t] = a.flexion(t) + dt * rates[t];
  Articulation b = a;
  b.set_pose(a.center(0), a.rotation(0), later);
  for (int bone = 1; bone < r.bone_count(); ++bone) {
    const Vec3 turned = rotation_vector(b.rotation(bone) * glm::conjugate(a.rotation(bone))) / dt;
    EXPECT_LT(glm::length(turned - a.spin(bone)), 1e-5) << r.bone_id[bone];
  }
}

// The rod pinned at its top swings with the compound pendulum's period about the bend and the
// swing alone, the other degrees of freedom staying at rest; about its own axis (the twist),
// gravity has no hold, and a spring K alone gives a torsion pendulum of 2 pi sqrt(I / K).
TEST(BallArticulated, EachDegreeOfFreedomAloneSwingsWithThePendulumsPeriod) {
  const auto rig = rig_from(kPendulumXml);
  ASSERT_NE(rig, nullptr);
  for (int dof = 0; dof < 3; ++dof) {
    Articulation a = build(*rig);
    a.set_fixed_root(true);
    const double m = a.mass(1), d = 0.5;
    const double I = dof < 2 ? a.inertia(1).y + m * d * d : a.inertia(1).x;
    const double K = 0.02;
    const double period = dof < 2 ? 2.0 * kPi * std::sqrt(I / (m * 9.81 * d)) : 2.0 * kPi * std::sqrt(I / K);
    std::vector<double> flex(3, 0.0);
    flex[dof] = 3.0 * kDegToRad;
    a.set_pose(a.center(0), a.rotation(0), flex);
    std::vector<JointDrive> drives(3);
    drives[2].stiffness = dof == 2 ? K : 0.0;
    const double dt = 1.0 / 240.0;
    std::vector<double> crossings;  // downward zero crossings, interpolated
    double last = a.flexion(dof), others = 0.0;
    for (int k = 1; k <= 240 * 10; ++k) {
      a.step(dt, ArticulationSettings{}, drives, {});
      const double now = a.flexion(dof);
      if (last > 0.0 && now <= 0.0) crossings.push_back((k - 1 + last / (last - now)) * dt);
      last = now;
      for (int t = 0; t < 3; ++t) others = std::max(others, t == dof ? 0.0 : std::abs(a.flexion(t)));
    }
    ASSERT_GE(crossings.size(), 4u) << dof;
    const double measured =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    EXPECT_NEAR(measured, period, 1e-3 * period) << dof;  // 3 degrees lengthen it by about 2e-4
    EXPECT_LT(others, 1e-9) << dof;
  }
}

// Energy of the hanging chain swinging under gravity from a raised pose, every joint turning
// (kinetic plus potential), pinned at its base, with no drives: its largest departure from the
// start over two seconds, relative to its largest kinetic energy.
double energy_drift(double dt) {
  const auto rig = rig_from(kHangingXml);
  const Rig& r = *rig;
  Articulation a = build(r);
  a.set_fixed_root(true);
  std::vector<double> flex(r.tendon_count(), 0.0), rates(r.tendon_count());
  const double raised[] = {0.2, 0.25, -0.3, 0.2, 0.15, 0.15, 0.25};
  for (int t = 0; t < r.tendon_count(); ++t) flex[t] = raised[t], rates[t] = 0.5 * std::cos(1.0 + 2.0 * t);
  a.set_pose(a.center(0), a.rotation(0), flex);
  a.set_velocity(Vec3(0.0), Vec3(0.0), rates);
  const ArticulationSettings set;
  auto energy = [&] {
    double e = a.kinetic_energy();
    for (int b = 0; b < a.bone_count(); ++b) e -= a.mass(b) * glm::dot(set.gravity, a.center(b));
    return e;
  };
  const double e0 = energy();
  double scale = 0.0, worst = 0.0;
  for (int k = 0; k < static_cast<int>(std::lround(2.0 / dt)); ++k) {
    a.step(dt, set, {}, {});
    scale = std::max(scale, a.kinetic_energy());
    worst = std::max(worst, std::abs(energy() - e0));
    for (int t = 0; t < r.tendon_count(); ++t) {  // (no limit takes energy away)
      EXPECT_GT(std::min(a.flexion(t) - min_flexion(r, t), max_flexion(r, t) - a.flexion(t)), 0.1);
    }
  }
  return worst / scale;
}

// Semi-implicit Euler keeps a system's energy only to first order in the step, so the drift is
// small and halves with the step, which a wrong inertia or velocity term would not do.
TEST(BallArticulated, AChainOfBallJointsKeepsItsEnergyWithoutDrives) {
  const double coarse = energy_drift(1.0 / 240.0), fine = energy_drift(1.0 / 480.0);
  EXPECT_LT(coarse, 0.04);  // (2.9% measured)
  EXPECT_LT(fine, 0.6 * coarse);
}

// In free flight, weightless, the chain tumbling with every joint turning: its momentum and its
// angular momentum about its centre of mass stay as they were, to rounding (each step ends with
// the root's velocity corrected for what the step's velocity products got wrong; without it they
// drifted 6% and 10% in a second at 240 Hz), and its energy to first order in the step: one step
// changes it by its length squared, so the velocity-product forces are right.
struct Flight {
  double momentum = 0.0, spin = 0.0, energy = 0.0;  // relative errors
};
Flight fly(double dt, int steps) {
  const auto rig = rig_from(kHangingXml);
  const Rig& r = *rig;
  Articulation a = build(r);
  std::mt19937 rng(11);
  std::vector<double> rates(r.tendon_count());
  for (int t = 0; t < r.tendon_count(); ++t) rates[t] = 0.3 * std::cos(1.0 + 2.0 * t);
  a.set_pose(Vec3(0.1, 0.2, 0.3), glm::normalize(Quat(0.9, 0.2, -0.3, 0.1)), random_flexions(r, rng, 0.3));
  a.set_velocity(Vec3(0.3, -0.2, 0.5), Vec3(0.4, -1.0, 0.7), rates);
  const Vec3 p0 = a.momentum(), L0 = a.angular_momentum(a.center_of_mass());
  const double e0 = a.kinetic_energy();
  for (int k = 0; k < steps; ++k) a.step(dt, weightless(), {}, {});
  return {glm::length(a.momentum() - p0) / glm::length(p0),
          glm::length(a.angular_momentum(a.center_of_mass()) - L0) / glm::length(L0),
          std::abs(a.kinetic_energy() - e0) / e0};
}

TEST(BallArticulated, FreeFlightKeepsMomentum) {
  const Flight second = fly(1.0 / 240.0, 240);
  EXPECT_LT(second.momentum, 1e-12);
  EXPECT_LT(second.spin, 1e-12);
  const Flight longer = fly(1e-4, 1), shorter = fly(1e-5, 1);
  EXPECT_GT(longer.energy, 50.0 * shorter.energy);  // (100: second order)
}

// Each degree of freedom driven toward a target, weightless and pinned: every kind (bend, swing,
// twist) reaches its own, all at once, in the rod's joint and along the chain.
TEST(BallArticulated, DrivesReachTheirTargetsOnEachKind) {
  for (const char* xml : {kPendulumXml, kChainXml}) {
    const auto rig = rig_from(xml);
    ASSERT_NE(rig, nullptr);
    const Rig& r = *rig;
    Articulation a = build(r);
    a.set_fixed_root(true);
    std::vector<JointDrive> drives(r.tendon_count());
    for (int t = 0; t < r.tendon_count(); ++t) {
      drives[t].target = (t % 2 == 0 ? 0.4 : -0.3) * (t % 3 == 0 ? 1.0 : 0.5);
      drives[t].stiffness = 5.0;
      drives[t].damping = 2.0;
    }
    for (int k = 0; k < 240 * 8; ++k) a.step(1.0 / 240.0, weightless(), drives, {});
    for (int t = 0; t < r.tendon_count(); ++t) {
      EXPECT_NEAR(a.flexion(t), drives[t].target, 1e-4) << r.name << " " << r.tendon_id[t];
    }
  }
}

// A hard push past a limit: drives toward far beyond a twist's limit and a cone's edge, and a
// blow against them. The flexions stay within 0.01 rad (0.6 degrees) of the limits, and the
// body does press on them (within 0.02 rad, the limit margin): the limits are what holds it.
TEST(BallArticulated, TwistAndConeLimitsHoldUnderAHardPush) {
  const auto rig = rig_from(kLimitedXml);
  ASSERT_NE(rig, nullptr);
  const Rig& r = *rig;
  ASSERT_EQ(r.cone_bone.size(), 1u);
  const double cone = r.cone_angle[0], twist_hi = max_flexion(r, 2);
  for (const double direction : {1.0, -1.0}) {
    Articulation a = build(r);
    a.set_fixed_root(true);
    std::vector<JointDrive> drives(3);
    for (int t = 0; t < 3; ++t) drives[t].stiffness = 200.0, drives[t].damping = 1.0;
    drives[0].target = direction * 1.0;  // the swing toward (1, 1) rad, far past the cone
    drives[1].target = 1.0;
    drives[2].target = 2.0;              // past the twist's 30 degrees
    double worst_cone = 0.0, worst_twist = 0.0, reached_cone = 0.0, reached_twist = 0.0;
    for (int k = 0; k < 240 * 2; ++k) {
      if (k == 240) {  // a blow on the rod's end, across it and about its axis
        a.apply_impulse(1, a.end(1) + Vec3(0.02, 0.0, 0.0), Vec3(direction * 5.0, 0.0, 5.0));
      }
      a.step(1.0 / 240.0, weightless(), drives, {});
      const double swing = std::hypot(a.flexion(0), a.flexion(1));
      worst_cone = std::max(worst_cone, swing - cone);
      worst_twist = std::max(worst_twist, a.flexion(2) - twist_hi);
      reached_cone = std::max(reached_cone, swing);
      reached_twist = std::max(reached_twist, a.flexion(2));
    }
    EXPECT_LT(worst_cone, 0.01) << direction;
    EXPECT_LT(worst_twist, 0.01) << direction;
    EXPECT_GT(reached_cone, cone - 0.02) << direction;
    EXPECT_GT(reached_twist, twist_hi - 0.02) << direction;
    for (int t = 0; t < 2; ++t) {  // each swing's own limits too
      EXPECT_GE(a.flexion(t), min_flexion(r, t) - 0.01);
      EXPECT_LE(a.flexion(t), max_flexion(r, t) + 0.01);
    }
  }
}

// A shoulder of two swings and a twist whose arm sweeps past the pose where the twist's axis
// meets the first swing's (the arm along x): three hinges in a row lose a degree of freedom
// there, and their rates grow without bound as the arm nears it (1 / cos of the second swing).
// As a ball, the arm swings by unhurried: the body keeps its angular momentum, gains no energy
// (a turn at its limit, here where a full turn wraps around, is inelastic), and the flexions
// read off the ball stay finite and within their limits.
TEST(BallArticulated, AnArmSweepingPastGimbalLockKeepsItsMomentum) {
  const auto rig = rig_from(kWideShoulderXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  // The arm raised 80 degrees toward +x, spinning about the vertical relative to the torso, so
  // that it sweeps through x.
  a.set_pose(a.center(0), a.rotation(0), std::vector<double>{0.0, 80.0 * kDegToRad, 0.0});
  // (a relative spin about z and a little about y: the rates that give it, from the carried
  // axes)
  Vec3 axes[3];
  for (int t = 0; t < 3; ++t) axes[t] = a.dof_axis(t);
  const glm::dmat3 W(axes[0], axes[1], axes[2]);
  const Vec3 r = glm::inverse(W) * Vec3(0.0, 0.3, 2.0);
  a.set_velocity(Vec3(0.0), Vec3(0.0, -0.2, 0.0), std::vector<double>{r.x, r.y, r.z});
  const Vec3 L0 = a.angular_momentum(a.center_of_mass());
  const double e0 = a.kinetic_energy();
  double nearest = 1.0;  // the least angle between the arm and x, rad
  for (int k = 0; k < 240; ++k) {
    a.step(1.0 / 240.0, weightless(), {}, {});
    const Vec3 arm = glm::normalize(a.end(1) - a.start(1));
    nearest = std::min(nearest, std::acos(std::min(std::abs(arm.x), 1.0)));
    for (int t = 0; t < 3; ++t) {
      ASSERT_TRUE(std::isfinite(a.flexion(t)));
      EXPECT_GE(a.flexion(t), min_flexion(*rig, t) - 1e-9);
      EXPECT_LE(a.flexion(t), max_flexion(*rig, t) + 1e-9);
    }
  }
  EXPECT_LT(nearest, 2.0 * kDegToRad);  // it passed through the lock
  EXPECT_LT(glm::length(a.angular_momentum(a.center_of_mass()) - L0), 0.01 * glm::length(L0));
  EXPECT_LT(a.kinetic_energy(), 1.01 * e0);
  EXPECT_GT(a.kinetic_energy(), 0.2 * e0);  // (the torso and arm still tumble)
}

// A rod hanging from a fixed pivot on a twist limited to 5 degrees (alone, or the last turn of a
// ball whose swings are held within 3 degrees), struck on its side by a heavy ball sliding past:
// the contact's friction spins the rod's small twist inertia hard, which the limit, having no row
// before the contact's push (the rod at rest, far from it), then stops within the same step.
// (Without the late limit rows the lone twist ends at 5.06 degrees; the ball's, whose swings
// share the push, stays within its limit either way.)
TEST(BallArticulated, AContactsFrictionCannotSpinATwistPastItsLimit) {
  for (const char* xml : {R"(<skeleton name="twist" version="1">
  <bone id="pivot" start="0 0.1 0" end="0 0 0" radius="0.05"/>
  <bone id="rod" parent="pivot" end="0 -0.6 0" radius="0.05"/>
  <tendon id="turn" start="pivot" end="rod" kind="twist" min_angle="-5" max_angle="5"/>
</skeleton>)", R"(<skeleton name="ball" version="1">
  <bone id="pivot" start="0 0.1 0" end="0 0 0" radius="0.05"/>
  <bone id="rod" parent="pivot" end="0 -0.6 0" radius="0.05"/>
  <tendon id="flex" start="pivot" end="rod" kind="swing" axis="1 0 0" min_angle="-3" max_angle="3"/>
  <tendon id="abduct" start="pivot" end="rod" kind="swing" axis="0 0 1" min_angle="-3" max_angle="3"/>
  <tendon id="turn" start="pivot" end="rod" kind="twist" min_angle="-5" max_angle="5"/>
</skeleton>)"}) {
    const auto rig = rig_from(xml);
    ASSERT_NE(rig, nullptr);
    Articulation a = build(*rig);
    a.set_fixed_root(true);
    FreeBody ball;  // 5 kg, 5 cm, pressing on the rod's +x side and sliding along z
    ball.center = Vec3(0.1, -0.3, 0.0);
    ball.velocity = Vec3(-2.0, 0.0, 3.0);
    ball.inv_mass = 1.0 / 5.0;
    ball.inv_inertia = glm::dmat3(1.0 / (0.4 * 5.0 * 0.05 * 0.05));
    std::vector<FreeBody> bodies{ball};
    ArticulationContact c;
    c.bone = 1;
    c.point = Vec3(0.05, -0.3, 0.0);
    c.normal = Vec3(-1, 0, 0);  // (the rod's point is pushed away from the ball)
    c.gap = 0.0;
    c.friction = 1.0;
    c.body = 0;
    c.other_point = c.point;
    ArticulationSettings set = weightless();
    set.iterations = 50;  // (converged: the contact's and the limit's rows are coupled)
    a.step(1.0 / 240.0, set, {}, {&c, 1}, bodies);
    EXPECT_GT(glm::length(bodies[0].impulse), 0.5) << rig->name;  // it pushed
    // Within the limit after the step, or its overrun a speculative row allows: none.
    const int twist = a.tendon_count() - 1;
    EXPECT_GE(a.flexion(twist), -5.0 * kDegToRad - 1e-6) << rig->name;
    EXPECT_LE(a.flexion(twist), 5.0 * kDegToRad + 1e-6) << rig->name;
    EXPECT_GT(std::abs(a.flexion(twist)), 4.0 * kDegToRad) << rig->name;  // (it turned to the limit)
  }
}

// A ball's spin given whole (as the world hands a body over from the xpbd solver) is exact at
// any pose; rates along its turns' axes cannot give the part those axes do not span at gimbal
// lock (the arm along x, where the first turn's axis and the twist's meet).
TEST(BallArticulated, AJointsSpinGivenWholeIsExactAtGimbalLock) {
  const auto rig = rig_from(kShoulderXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  a.set_pose(Vec3(0.0, 1.0, 0.0), glm::normalize(Quat(0.9, 0.1, 0.3, -0.2)), std::vector<double>{0.3, 90.0 * kDegToRad, -0.2});
  a.set_velocity(Vec3(0.1, 0.0, 0.0), Vec3(0.0, 0.5, 0.0), std::vector<double>(3, 0.0));
  const Vec3 rel(0.3, -1.1, 0.7);
  a.set_joint_spin(1, rel);
  EXPECT_LT(glm::length(a.spin(1) - a.spin(0) - rel), 1e-12);
  EXPECT_LT(glm::length(a.spin(0) - Vec3(0.0, 0.5, 0.0)), 1e-12);  // (the root's as given)
  // The carried axes at the lock span two directions only: the first's and the twist's meet.
  const Vec3 w1 = a.dof_axis(0), w3 = a.dof_axis(2);
  EXPECT_GT(std::abs(glm::dot(w1, w3)), 1.0 - 1e-9);
}

// Where both of a ball's decompositions lie within its limits, its flexions follow the one it
// had: a ball turning steadily moves its flexions steadily, never by a jump to the other
// solution (here the mids, all 0, are nearer the other one once the turns' sum passes 3 pi / 2).
TEST(BallArticulated, ItsFlexionsFollowTheSolutionTheyHad) {
  const auto rig = rig_from(kWideShoulderXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  a.set_fixed_root(true);
  a.set_pose(a.center(0), a.rotation(0), std::vector<double>{1.2, 1.0, 1.2});
  a.set_velocity(Vec3(0.0), Vec3(0.0), std::vector<double>{0.6, 0.6, 0.6});
  std::vector<double> last{1.2, 1.0, 1.2};
  double sum = 0.0, jump = 0.0;
  for (int k = 0; k < 240; ++k) {
    a.step(1.0 / 240.0, weightless(), {}, {});
    sum = 0.0;
    for (int t = 0; t < 3; ++t) {
      jump = std::max(jump, std::abs(a.flexion(t) - last[t]));
      last[t] = a.flexion(t);
      sum += std::abs(a.flexion(t));
    }
  }
  EXPECT_GT(sum, 1.5 * kPi);  // (it passed where the mids would take the other solution)
  EXPECT_LT(jump, 0.05);      // rad in a step
}

// A ball with one of its turns animated is animated whole: the animated turn reaches its
// flexion at each step's end exactly, and its other turns stay where they were, though gravity
// pulls the arm, held out level, down; released, gravity takes it again.
TEST(BallArticulated, ABallWithATurnAnimatedIsAnimatedWhole) {
  const auto rig = rig_from(kShoulderXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  a.set_fixed_root(true);
  const std::vector<double> start{0.2, 80.0 * kDegToRad, 0.3};
  a.set_pose(a.center(0), a.rotation(0), start);
  for (int k = 0; k < 120; ++k) {
    a.prescribe(2, true, 0.3 + 0.005 * k);  // the twist turning, animated
    a.step(1.0 / 240.0, ArticulationSettings{}, {}, {});
    EXPECT_NEAR(a.flexion(2), 0.3 + 0.005 * k, 1e-9);
    EXPECT_NEAR(a.flexion(0), start[0], 1e-9);
    EXPECT_NEAR(a.flexion(1), start[1], 1e-9);
  }
  a.prescribe(2, false);
  for (int k = 0; k < 60; ++k) a.step(1.0 / 240.0, ArticulationSettings{}, {}, {});
  EXPECT_GT(std::abs(a.flexion(1) - start[1]), 0.05);  // free again: the arm falls
}

}  // namespace
}  // namespace sinew
