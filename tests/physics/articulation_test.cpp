// The reduced-coordinate articulation against mechanics worked by hand: the kinetic energy of
// the joint-space inertia, impulses and momentum, free fall, a pendulum's period, a spring's
// equilibrium against gravity, and resting contact with joint limits.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "articulation.hpp"
#include "sinew/physics/world.hpp"
#include "sinew/core/solver.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::load_or_fail;
using test::models_dir;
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

// The human in a tumbling pose: every joint bent a little within its limits and turning.
struct Tumbling {
  std::shared_ptr<const Rig> rig = load_or_fail(models_dir() + "/human.xml");
  Articulation a = build(*rig);
  explicit Tumbling(double spin = 1.0) {
    std::vector<double> flex(a.tendon_count()), rates(a.tendon_count());
    for (int t = 0; t < a.tendon_count(); ++t) {
      const double lo = min_flexion(*rig, t), hi = max_flexion(*rig, t);
      flex[t] = lo + (0.3 + 0.4 * ((t * 7) % 5) / 4.0) * (hi - lo);
      rates[t] = spin * (0.5 - ((t * 3) % 4) / 3.0);
    }
    a.set_pose(Vec3(0.2, 1.0, -0.1), glm::normalize(Quat(0.9, 0.2, -0.3, 0.1)), flex);
    a.set_velocity(Vec3(0.3, -0.2, 0.5), spin * Vec3(0.4, -1.0, 0.7), rates);
  }
};

TEST(Articulation, JointSpaceInertiaGivesTheBodiesKineticEnergy) {
  Tumbling h;
  const std::vector<double> M = h.a.mass_matrix();
  const std::span<const double> u = h.a.velocities();
  const int n = h.a.dof_count();
  double e = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) e += 0.5 * u[i] * M[i * n + j] * u[j];
  }
  EXPECT_GT(h.a.kinetic_energy(), 1.0);
  EXPECT_NEAR(e, h.a.kinetic_energy(), 1e-10 * h.a.kinetic_energy());
}

// With the root where the rest pose puts it, the bones lie where the core's forward kinematics
// puts them for the same flexions (State::flexion's convention), and stay joined in flight.
TEST(Articulation, BonesFollowTheCoresKinematicsAndStayJoined) {
  Tumbling h;
  const Rig& r = *h.rig;
  Articulation rest = build(r);
  State s = make_state(r);
  for (int t = 0; t < r.tendon_count(); ++t) s.flexion[t] = h.a.flexion(t);
  update_bones(r, s);
  rest.set_pose(rest.center(0), rest.rotation(0), s.flexion);
  for (int b = 0; b < r.bone_count(); ++b) {
    EXPECT_LT(glm::length(rest.start(b) - s.start[b]), 1e-12) << r.bone_id[b];
    EXPECT_LT(glm::length(rest.end(b) - s.end[b]), 1e-12) << r.bone_id[b];
  }
  for (int k = 0; k < 240; ++k) h.a.step(1.0 / 240.0, weightless(), {}, {});
  for (int b = 1; b < r.bone_count(); ++b) {
    EXPECT_LT(glm::length(h.a.start(b) - h.a.end(r.bone_parent[b])), 1e-12) << r.bone_id[b];
  }
}

// An impulse changes the momentum by itself and the angular momentum about any point by its
// moment, whichever bone it strikes: the factorised solve is M^-1 exactly.
TEST(Articulation, AnImpulseChangesMomentumByItself) {
  for (const int bone : {0, 4, 9, 15, 20}) {
    Tumbling h;
    const Vec3 about(1.0, -2.0, 0.5);
    const Vec3 p0 = h.a.momentum(), L0 = h.a.angular_momentum(about);
    const Vec3 point = h.a.end(bone) + Vec3(0.01, 0.02, -0.01), impulse(3.0, -1.0, 2.0);
    h.a.apply_impulse(bone, point, impulse);
    EXPECT_LT(glm::length(h.a.momentum() - p0 - impulse), 1e-10) << bone;
    EXPECT_LT(glm::length(h.a.angular_momentum(about) - L0 - glm::cross(point - about, impulse)),
              1e-10)
        << bone;
  }
}

// A stick laid on a jointed rod and pressed into it: its contacts with the rod's four bones are
// rows of the stick's step that move the rod's degrees of freedom through the rod's own inertia
// (its bones are free bodies with the rod as their tree). What the solve assumed the rod would do
// is what apply_impulses() then makes it do: every contact that pushes ends at no speed along its
// normal (inelastic), none closing, and the two keep their momentum.
TEST(Articulation, ContactsWithAnotherArticulationMoveItThroughItsTree) {
  const auto stick_rig = rig_from(R"(<skeleton name="stick" version="1">
  <bone id="stick" start="0 0.1 0" end="1 0.1 0" radius="0.05"/>
</skeleton>)");
  const auto rod_rig = rig_from(R"(<skeleton name="rod" version="1">
  <bone id="a" start="0 0 0" end="0.25 0 0" radius="0.05"/>
  <bone id="b" parent="a" end="0.5 0 0" radius="0.05"/>
  <bone id="c" parent="b" end="0.75 0 0" radius="0.05"/>
  <bone id="d" parent="c" end="1 0 0" radius="0.05"/>
  <tendon id="ab" start="a" end="b" axis="0 0 1"/>
  <tendon id="bc" start="b" end="c" axis="0 0 1"/>
  <tendon id="cd" start="c" end="d" axis="0 0 1"/>
</skeleton>)");
  ASSERT_TRUE(stick_rig && rod_rig);
  Articulation stick = build(*stick_rig, 4000.0), rod = build(*rod_rig);
  stick.set_velocity(Vec3(0, -1, 0), Vec3(0.0), {});
  std::vector<double> rates(rod.tendon_count(), 0.0);
  rates[0] = 0.5;  // the rod flexing, so that its bones move apart
  rod.set_velocity(Vec3(0.1, 0.2, 0), Vec3(0, 0, 0.3), rates);
  std::vector<FreeBody> bodies;
  std::vector<ArticulationContact> contacts;
  for (int b = 0; b < rod.bone_count(); ++b) {
    bodies.push_back(rod.free_body(b));
    ArticulationContact k;
    k.bone = 0;
    k.point = Vec3(rod.center(b).x, 0.05, 0);
    k.normal = Vec3(0, 1, 0);
    k.gap = 0.0;
    k.friction = 0.0;
    k.body = b;
    k.other_point = k.point;
    k.key = static_cast<std::uint64_t>(b);
    contacts.push_back(k);
  }
  const Vec3 p0 = stick.momentum() + rod.momentum(), rod_p0 = rod.momentum();
  ArticulationSettings set = weightless();
  set.iterations = 200;
  stick.step(1.0 / 240.0, set, {}, contacts, bodies);
  std::vector<Articulation::BoneImpulse> hits;
  for (const FreeBody& fb : bodies) hits.push_back({fb.tree_bone, fb.impulse, fb.angular_impulse});
  rod.apply_impulses(hits);
  EXPECT_LT(glm::length(stick.momentum() + rod.momentum() - p0), 1e-9);
  EXPECT_GT(glm::length(rod.momentum() - rod_p0), 0.5);  // pushed
  int pushing = 0;
  for (const ArticulationContact& k : contacts) {
    // Each point's velocity as each body moves now.
    const Vec3 vs = stick.velocity(0) + glm::cross(stick.spin(0), k.point - stick.center(0));
    const Vec3 vr = rod.velocity(k.body) + glm::cross(rod.spin(k.body), k.other_point - rod.center(k.body));
    const double separating = glm::dot(vs - vr, k.normal);
    EXPECT_GT(separating, -1e-6) << k.key;
    if (bodies[k.body].impulse.y < 0.0) {  // pushed
      EXPECT_NEAR(separating, 0.0, 1e-6) << k.key;
    }
    pushing += bodies[k.body].impulse.y < 0.0 ? 1 : 0;
  }
  EXPECT_GE(pushing, 2);  // the hit spreads over several bones
}

// Internal forces cancel: in free flight the centre of mass falls as g t^2 / 2, and without
// gravity the angular momentum about it holds while the limbs flail. Semi-implicit Euler in
// joint space keeps neither exactly (its velocity-product forces are explicit), so each step
// ends with the root's velocity corrected to the momenta the outside forces give: they hold to
// rounding, limits struck or not. The centre's path keeps the integrator's first-order error,
// halving with the step, which a wrong force term would not do; the limits the tumbling body
// strikes are inelastic impacts, events whose timing moves with the step, so the halving is
// measured without them.
struct FlightErrors {
  double velocity = 0.0, drop = 0.0, spin = 0.0;  // m/s, m, kg m^2/s
};
FlightErrors fly(double dt, bool limits = true) {
  FlightErrors e;
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  ArticulationSettings set, still = weightless();
  if (!limits) {
    for (ArticulationSettings* s : {&set, &still}) s->limit_lock = 0.0, s->limit_margin = -1e300;
  }
  Tumbling h;
  double total = 0.0;
  for (int b = 0; b < h.a.bone_count(); ++b) total += h.a.mass(b);
  const Vec3 c0 = h.a.center_of_mass(), vc0 = h.a.momentum() / total;
  for (int k = 0; k < steps; ++k) h.a.step(dt, set, {}, {});
  e.velocity = glm::length(h.a.momentum() / total - (vc0 + set.gravity));
  e.drop = glm::length(h.a.center_of_mass() - (c0 + vc0 + 0.5 * set.gravity));
  Tumbling spin;
  const Vec3 L0 = spin.a.angular_momentum(spin.a.center_of_mass());
  for (int k = 0; k < steps; ++k) spin.a.step(dt, still, {}, {});
  e.spin = glm::length(spin.a.angular_momentum(spin.a.center_of_mass()) - L0) / glm::length(L0);
  return e;
}

TEST(Articulation, FreeFlightKeepsMomentumAndFallsAsGravitySays) {
  const FlightErrors held = fly(1.0 / 240.0);  // (its limits struck)
  EXPECT_LT(held.velocity, 1e-12 * 9.81);  // after 1 s
  EXPECT_LT(held.spin, 1e-12);
  EXPECT_LT(held.drop, 0.01 * 0.5 * 9.81);
  const FlightErrors coarse = fly(1.0 / 240.0, false), fine = fly(1.0 / 480.0, false);
  EXPECT_LT(fine.drop, 0.6 * coarse.drop);
}

// A rod (1 m, 2 cm thick) on a short pivot bone that points up and right: at rest the rod
// hangs straight down.
const char* kPendulumXml = R"(<skeleton name="pendulum" version="1">
  <bone id="pivot" start="-0.1 -0.1 0" end="0 0 0"/>
  <bone id="rod" parent="pivot" end="0 -1 0" radius="0.02"/>
  <tendon id="swing" start="pivot" end="rod"/>
</skeleton>)";

// The same rod held out level from a pivot that points straight up.
const char* kArmXml = R"(<skeleton name="level" version="1">
  <bone id="pivot" start="0 -0.1 0" end="0 0 0"/>
  <bone id="rod" parent="pivot" end="1 0 0" radius="0.02"/>
  <tendon id="lift" start="pivot" end="rod"/>
</skeleton>)";

// A rod pinned at one end: its small swings take 2 pi sqrt(I / (m g d)), I about the pin.
TEST(Articulation, APinnedRodSwingsWithThePendulumsPeriod) {
  const auto rig = rig_from(kPendulumXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  a.set_fixed_root(true);
  const double d = 0.5, I = a.inertia(1).y + a.mass(1) * d * d;
  const double period = 2.0 * kPi * std::sqrt(I / (a.mass(1) * 9.81 * d));
  a.set_pose(a.center(0), a.rotation(0), std::vector<double>{3.0 * kDegToRad});  // released
  const double dt = 1.0 / 240.0;
  std::vector<double> crossings;  // downward zero crossings of the flexion, interpolated
  double last = a.flexion(0);
  for (int k = 1; k <= 240 * 10; ++k) {
    a.step(dt, ArticulationSettings{}, {}, {});
    const double now = a.flexion(0);
    if (last > 0.0 && now <= 0.0) crossings.push_back((k - 1 + last / (last - now)) * dt);
    last = now;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured, period, 1e-3 * period);  // 3 degrees lengthen it by about 2e-4
}

// A spring holding the rod out against gravity settles where its torque meets gravity's:
// K (0 - f) = m g d cos f for a rod raised by f, with the elevation e = s f (s = +-1, the
// hinge's sense, from the pose).
TEST(Articulation, ASpringHoldsTheRodWhereItsTorqueMeetsGravitys) {
  const auto rig = rig_from(kArmXml);
  ASSERT_NE(rig, nullptr);
  Articulation a = build(*rig);
  a.set_fixed_root(true);
  const Vec3 root = a.center(0);
  const Quat turn = a.rotation(0);
  a.set_pose(root, turn, std::vector<double>{0.1});
  const double s = a.end(1).y > 0.0 ? 1.0 : -1.0;
  a.set_pose(root, turn, std::vector<double>{0.0});
  const double mgd = a.mass(1) * 9.81 * 0.5, K = 4.0 * mgd;
  // Only the lifting side's muscles may pull (s > 0: toward more flexion).
  const double none = std::numeric_limits<double>::infinity();
  JointDrive drive{0.0, K, s > 0.0 ? none : 0.0, s > 0.0 ? 0.0 : none, 0.5 * K};
  for (int k = 0; k < 240 * 5; ++k) a.step(1.0 / 240.0, ArticulationSettings{}, {&drive, 1}, {});
  double lo = -1.0, hi = 1.0;  // -K f - s m g d cos f, decreasing in f, is 0 between
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (-K * mid - s * mgd * std::cos(mid) > 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(a.flexion(0), lo, 1e-4);
  EXPECT_LT(s * a.flexion(0), -0.2);  // it sags
  EXPECT_LT(std::abs(a.flexion_rate(0)), 1e-4);
  // Muscles half as strong as the level rod's weight hold it where that weight's torque has
  // fallen to half: 60 degrees down.
  (s > 0.0 ? drive.flex_max : drive.ext_max) = 0.5 * mgd;
  drive.damping = 0.05 * K;
  for (int k = 0; k < 240 * 10; ++k) a.step(1.0 / 240.0, ArticulationSettings{}, {&drive, 1}, {});
  EXPECT_NEAR(s * a.flexion(0), -kPi / 3.0, 1e-3);
}

// A limp human dropped tumbling onto the ground comes to rest on it: once down (after its first
// second) no bone sinks more than a millimetre, no joint passes a limit by more than a degree,
// and its energy drains away. The landing itself sinks deeper, since 8 passes do not converge
// an impact (3.2 mm measured): it is held to 5 mm.
TEST(Articulation, ALimpHumanLandsAndRestsOnTheGround) {
  Tumbling h(1.0);
  const PlaneShape ground;
  double worst_sink = 0.0, landing_sink = 0.0, worst_limit = 0.0;
  const Rig& r = *h.rig;
  std::vector<ArticulationContact> contacts;
  for (int k = 0; k < 240 * 4; ++k) {
    contacts.clear();
    plane_contacts(h.a, {&ground, 1}, contacts);
    h.a.step(1.0 / 240.0, ArticulationSettings{}, {}, contacts);
    for (int b = 0; b < h.a.bone_count(); ++b) {
      const double low = std::min(h.a.start(b).y, h.a.end(b).y) - h.a.radius(b);
      double& sink = k < 240 ? landing_sink : worst_sink;
      sink = std::max(sink, -low);
    }
    for (int t = 0; t < h.a.tendon_count(); ++t) {
      worst_limit = std::max({worst_limit, min_flexion(r, t) - h.a.flexion(t),
                              h.a.flexion(t) - max_flexion(r, t)});
    }
  }
  EXPECT_LT(worst_sink, 1e-3);
  EXPECT_LT(landing_sink, 5e-3);
  EXPECT_LT(worst_limit * kRadToDeg, 1.0);
  EXPECT_LT(h.a.kinetic_energy(), 1e-3);
  EXPECT_LT(h.a.center_of_mass().y, 0.3);
}

// Articulations that share their working arrays (share_work(), as a world's characters do)
// step exactly as each does alone, whatever their sizes: a tumbling human landing on the ground
// (its contact rows come and go) stepped after a rod falling over onto the ground (a smaller
// tree, which has more rows while the human is still in the air) and before an arm held up by
// a drive on a fixed root. The shared ones are copies, whose work has no room reserved.
TEST(Articulation, ArticulationsSharingTheirWorkStepAsEachAlone) {
  Tumbling alone_human(1.0);
  Articulation shared_human = alone_human.a;
  const auto rod_rig = rig_from(kPendulumXml), arm_rig = rig_from(kArmXml);
  ASSERT_NE(rod_rig, nullptr);
  ASSERT_NE(arm_rig, nullptr);
  Articulation alone_rod = build(*rod_rig), alone_arm = build(*arm_rig);
  // The rod upright on its tip, 5 cm above the ground, tipping over.
  alone_rod.set_pose(alone_rod.center(0) + Vec3(0, 1.05, 0), alone_rod.rotation(0), std::vector<double>{0.0});
  alone_rod.set_velocity(Vec3(0.0), Vec3(0, 0, 1.0), std::vector<double>{0.0});
  alone_arm.set_fixed_root(true);
  Articulation shared_rod = alone_rod, shared_arm = alone_arm;
  shared_rod.share_work(shared_human);
  shared_arm.share_work(shared_rod);
  const JointDrive drive{0.0, 40.0, 20.0, 20.0, 2.0};
  const PlaneShape ground;
  std::vector<ArticulationContact> contacts;
  int most_rod_contacts = 0, human_airborne_steps = 0;
  auto step = [&](Articulation& a, std::span<const JointDrive> drives, bool on_ground) {
    contacts.clear();
    if (on_ground) plane_contacts(a, {&ground, 1}, contacts, 0.01);
    a.step(1.0 / 240.0, ArticulationSettings{}, drives, contacts);
    return static_cast<int>(contacts.size());
  };
  auto same = [](const Articulation& x, const Articulation& y) {
    for (int b = 0; b < x.bone_count(); ++b) {
      if (x.center(b) != y.center(b) || x.rotation(b) != y.rotation(b) || x.velocity(b) != y.velocity(b)) return false;
    }
    return true;
  };
  for (int k = 0; k < 480; ++k) {
    step(alone_rod, {}, true);
    step(alone_human.a, {}, true);
    step(alone_arm, {&drive, 1}, false);
    const int rod_contacts = step(shared_rod, {}, true);
    const int human_contacts = step(shared_human, {}, true);
    step(shared_arm, {&drive, 1}, false);
    most_rod_contacts = std::max(most_rod_contacts, rod_contacts);
    if (human_contacts == 0 && rod_contacts > 0) ++human_airborne_steps;
    ASSERT_TRUE(same(alone_human.a, shared_human)) << "step " << k;
    ASSERT_TRUE(same(alone_rod, shared_rod)) << "step " << k;
    ASSERT_TRUE(same(alone_arm, shared_arm)) << "step " << k;
  }
  EXPECT_GE(most_rod_contacts, 2);    // the rod touched down while the human was in the air,
  EXPECT_GT(human_airborne_steps, 0);
  EXPECT_LT(shared_human.center_of_mass().y, 0.3);  // and the human landed
}

TEST(Articulation, BuildRefusesASecondRoot) {
  const auto rig = rig_from(R"(<skeleton name="two" version="1">
  <bone id="a" start="0 0 0" end="1 0 0"/>
  <bone id="b" start="0 1 0" end="1 1 0"/>
</skeleton>)");
  ASSERT_NE(rig, nullptr);
  const auto bodies = capsule_bodies(*rig, 1.0, capsule_radii(*rig, {}, 1.0).value(), 1000.0);
  const auto a = Articulation::build(*rig, 1.0, bodies);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.errors()[0].message.find("second root"), std::string::npos);
}

}  // namespace
}  // namespace sinew
