#include "sinew/core/solver.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/core/skeleton.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using test::kArmXml;
using test::kChainXml;
using test::random_activations;
using test::rig_from;
using test::set_activations;

// A straight rest pose that may fold completely: paths through 0 and 180 degrees.
const char* kFoldXml = R"(<skeleton name="fold" version="1">
  <bone id="a" start="0 0 0" end="1 0 0"/>
  <bone id="b" parent="a" end="2 0 0"/>
  <bone id="c" parent="b" end="2.5 0 0"/>
  <tendon id="ab" start="a" end="b" axis="0 0 1" min_angle="0" max_angle="180"/>
  <tendon id="bc" start="b" end="c" axis="0 1 0" min_angle="0" max_angle="180" origin="0" insertion="1"/>
  <muscle id="f1" bone="a" tendon="ab"/>
  <muscle id="f2" bone="c" tendon="bc"/>
  <muscle id="e2" bone="b" tendon="bc" action="extend"/>
</skeleton>)";

// Forearms a hair off straight (under the 1e-3 tolerance), on either side of the given axis.
std::string nearly_straight(const char* bend_z, const char* axis) {
  return std::string(R"(<skeleton name="near" version="1">
  <bone id="upper" start="0 1.5 0" end="0 1.2 0"/>
  <bone id="fore" parent="upper" end="0 0.9 )") + bend_z + R"("/>
  <bone id="hand" parent="fore" end="0 0.7 0.05"/>
  <tendon id="elbow" start="upper" end="fore" axis=")" + axis + R"(" min_angle="30"/>
  <tendon id="wrist" start="fore" end="hand" min_angle="100"/>
  <muscle id="biceps" bone="upper" tendon="elbow"/>
  <muscle id="flexor" bone="fore" tendon="wrist"/>
  <muscle id="extensor" bone="fore" tendon="wrist" action="extend"/>
</skeleton>)";
}

std::vector<std::shared_ptr<const Rig>> all_rigs() {
  std::vector<std::shared_ptr<const Rig>> rigs = {rig_from(kArmXml), rig_from(kChainXml), rig_from(kFoldXml),
                                                  rig_from(nearly_straight("0.00027", "1 0 0")),
                                                  rig_from(nearly_straight("0.00027", "-1 0 0")),
                                                  rig_from(nearly_straight("-0.00027", "1 0 0")),
                                                  rig_from(test::kBallXml)};
  for (const std::string& path : test::bundled_models()) rigs.push_back(test::load_or_fail(path));
  return rigs;
}

// The joint angle measured from bone positions alone, radians.
double measured_angle(const Rig& rig, const State& s, int t) {
  const Vec3 joint = s.start[rig.tendon_end[t]];
  const Vec3 u = s.start[rig.tendon_start[t]] - joint;
  const Vec3 v = s.end[rig.tendon_end[t]] - joint;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

double model_size(const Rig& rig) {
  double total = 0.0;
  for (double l : rig.bone_length) total += l;
  return total;
}

TEST(Solver, RestStateIsTheRestPose) {
  for (const auto& rig : all_rigs()) {
    ASSERT_TRUE(rig);
    State s = make_state(*rig);
    update(*rig, s, 1.0 / 60);
    for (int b = 0; b < rig->bone_count(); ++b) {
      EXPECT_NEAR(glm::length(s.end[b] - rig->bone_rest_end[b]), 0.0, 1e-12) << rig->bone_id[b];
    }
  }
}

TEST(Solver, EveryTendonSitsAtItsClampedTargetAfterOneUpdate) {
  std::mt19937 rng(7);
  for (const auto& rig : all_rigs()) {
    ASSERT_TRUE(rig);
    for (int trial = 0; trial < 200; ++trial) {
      State s = make_state(*rig);
      s.command = random_activations(*rig, rng);
      update(*rig, s, 1.0 / 60);  // activations follow their time constants; tendons must not lag
      for (int t = 0; t < rig->tendon_count(); ++t) {
        const double target = s.target[t];
        const double lo = std::min(rig->tendon_min_length[t], rig->tendon_max_length[t]);
        const double hi = std::max(rig->tendon_min_length[t], rig->tendon_max_length[t]);
        ASSERT_GE(target, lo - 1e-12);
        ASSERT_LE(target, hi + 1e-12);
        EXPECT_GE(s.flexion[t], min_flexion(*rig, t) - 1e-12);
        EXPECT_LE(s.flexion[t], max_flexion(*rig, t) + 1e-12);
        // A bend alone on its joint is measured from the bones; the others' geometry is
        // tests/core/joint_test.cpp's.
        if (rig->tendon_kind[t] != DofKind::bend || rig->bone_dof_count[rig->tendon_end[t]] != 1) continue;
        EXPECT_NEAR(tendon_length(*rig, s, t), target, 1e-9) << rig->name << " " << rig->tendon_id[t];
        const double angle = measured_angle(*rig, s, t);
        EXPECT_NEAR(angle, joint_angle(*rig, s, t), 1e-7) << rig->name << " " << rig->tendon_id[t];
        EXPECT_GE(angle, rig->tendon_min_angle[t] - 1e-7);
        EXPECT_LE(angle, rig->tendon_max_angle[t] + 1e-7);
      }
    }
  }
}

TEST(Solver, NearlyStraightJointsAreMadeExactlyStraight) {
  for (const double z : {0.00027, -0.00027}) {
    const auto rig = rig_from(nearly_straight(z > 0 ? "0.00027" : "-0.00027", "1 0 0"));
    ASSERT_TRUE(rig);
    EXPECT_DOUBLE_EQ(rig->tendon_rest_angle[0], kPi);
    // The forearm turned onto the line of the upper arm: by at most its bend, keeping its length.
    const Vec3 fore_end = rig->bone_rest_end[1];
    EXPECT_NEAR(fore_end.z, 0.0, 1e-15);
    EXPECT_NEAR(fore_end.y, 1.2 - std::hypot(0.3, 0.00027), 1e-12);
    // The hand kept its angle to the forearm: the wrist joint is unchanged.
    EXPECT_NEAR(rig->tendon_rest_angle[1],
                std::acos(glm::dot(glm::normalize(Vec3(0, 0.3, -z)), glm::normalize(Vec3(0, -0.2, 0.05 - z)))),
                1e-12);
  }
}

TEST(Solver, TargetRuleBetweenLimits) {
  const auto rig = rig_from(kArmXml);
  ASSERT_TRUE(rig);
  const double rest = rig->tendon_rest_length[0], lmin = rig->tendon_min_length[0];
  EXPECT_DOUBLE_EQ(tendon_target(*rig, 0, 0.0), rest);
  EXPECT_DOUBLE_EQ(tendon_target(*rig, 0, 0.25), rest - 0.25 * (rest - lmin));
  EXPECT_DOUBLE_EQ(tendon_target(*rig, 0, 1.0), lmin);
  EXPECT_DOUBLE_EQ(tendon_target(*rig, 0, 2.0), lmin);  // two flexors at full: still the limit
  EXPECT_DOUBLE_EQ(tendon_target(*rig, 0, -1.0), rig->tendon_max_length[0]);
}

TEST(Solver, FullFlexionReachesTheMinAngle) {
  const auto rig = rig_from(kArmXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  set_activations(*rig, s, {1.0, 0.0});
  EXPECT_NEAR(joint_angle(*rig, s, 0) * kRadToDeg, 30.0, 1e-9);
  // The forearm turned 150 degrees about -x from hanging down: it points up and forward.
  const Vec3 expected = Vec3(0, 1.2, 0) + 0.3 * Vec3(0, std::cos(30 * kDegToRad), std::sin(30 * kDegToRad));
  EXPECT_NEAR(glm::length(s.end[1] - expected), 0.0, 1e-12);
}

TEST(Solver, AntagonistsCancelAndSubtract) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  set_activations(*rig, s, {0.6, 0.6, 0.0, 0.0, 0.0});
  EXPECT_NEAR(joint_angle(*rig, s, 0), rig->tendon_rest_angle[0], 1e-12);
  set_activations(*rig, s, {0.7, 0.2, 0.0, 0.0, 0.0});
  EXPECT_NEAR(s.target[0], tendon_target(*rig, 0, 0.5), 1e-15);
  set_activations(*rig, s, {0.0, 1.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(joint_angle(*rig, s, 0) * kRadToDeg, 180.0, 1e-9);  // extension to the max limit
  set_activations(*rig, s, {0.0, 0.0, 0.0, 1.0, 0.0});
  EXPECT_NEAR(joint_angle(*rig, s, 1) * kRadToDeg, 175.0, 1e-9);
}

TEST(Solver, PathIndependence) {
  std::mt19937 rng(11);
  for (const auto& rig : all_rigs()) {
    ASSERT_TRUE(rig);
    const double tol = 1e-5 * model_size(*rig);
    State walked = make_state(*rig);
    for (int round = 0; round < 20; ++round) {
      std::vector<double> last;
      for (int step = 0; step < 50; ++step) {
        last = random_activations(*rig, rng);
        set_activations(*rig, walked, last);
      }
      State fresh = make_state(*rig);
      set_activations(*rig, fresh, last);
      for (int b = 0; b < rig->bone_count(); ++b) {
        ASSERT_NEAR(glm::length(walked.end[b] - fresh.end[b]), 0.0, tol) << rig->name << " " << rig->bone_id[b];
      }
    }
  }
}

// The same through the public update loop: random commands and step sizes, then the last
// commands held long enough for every activation to settle, against a fresh skeleton.
TEST(Solver, PathIndependenceThroughUpdate) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto& rig : all_rigs()) {
    ASSERT_TRUE(rig);
    double lo = 1e300, hi = -1e300;
    for (const Vec3& p : rig->bone_rest_end) lo = std::min({lo, p.x, p.y, p.z}), hi = std::max({hi, p.x, p.y, p.z});
    const double tol = 1e-5 * (hi - lo);
    Skeleton walked(rig), fresh(rig);
    std::vector<double> last;
    for (int step = 0; step < 300; ++step) {
      last = random_activations(*rig, rng);
      for (int m = 0; m < rig->muscle_count(); ++m) ASSERT_TRUE(walked.contract(m, last[m]).ok());
      walked.update(u(rng) * 0.05);
    }
    for (int m = 0; m < rig->muscle_count(); ++m) ASSERT_TRUE(fresh.contract(m, last[m]).ok());
    walked.update(1000.0);  // exp(-1000 / tau) underflows for every time constant of the models
    fresh.update(1000.0);
    for (int b = 0; b < rig->bone_count(); ++b) {
      ASSERT_NEAR(glm::length(walked.bones()[b].end - fresh.bones()[b].end), 0.0, tol) << rig->name;
    }
  }
}

TEST(Solver, BoneLengthsStayExactOverAMillionUpdates) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(rig);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  State s = make_state(*rig);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    s.command[static_cast<std::size_t>(i) % s.command.size()] = u(rng);
    update(*rig, s, 1.0 / 240);
    if (i % 100000 == 99999 || i == 999999) {
      for (int b = 0; b < rig->bone_count(); ++b) {
        const double rel = std::abs(glm::length(s.end[b] - s.start[b]) / rig->bone_length[b] - 1.0);
        worst = std::max(worst, rel);
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Solver, HingesStayInTheirPlane) {
  std::mt19937 rng(13);
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  for (int trial = 0; trial < 100; ++trial) {
    State s = make_state(*rig);
    set_activations(*rig, s, random_activations(*rig, rng));
    for (int t = 0; t < rig->tendon_count(); ++t) {
      const int p = rig->tendon_start[t], e = rig->tendon_end[t];
      const Vec3 carried = s.rotation[p] * rig->tendon_axis[t];
      EXPECT_NEAR(glm::dot(carried, glm::normalize(s.end[e] - s.start[e])), 0.0, 1e-12);
      EXPECT_NEAR(glm::dot(carried, glm::normalize(s.end[p] - s.start[p])), 0.0, 1e-12);
    }
  }
}

TEST(Solver, ActivationFollowsAFirstOrderResponse) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  s.command[2] = 1.0;  // bc_f: activation 0.1 s, deactivation 0.3 s
  for (int i = 0; i < 30; ++i) step_activations(*rig, s, 0.01);
  EXPECT_NEAR(s.activation[2], 1.0 - std::exp(-0.3 / 0.1), 1e-12);
  const double a0 = s.activation[2];
  s.command[2] = 0.0;
  step_activations(*rig, s, 0.45);  // one big step equals many small ones
  EXPECT_NEAR(s.activation[2], a0 * std::exp(-0.45 / 0.3), 1e-12);
  s.command[0] = 0.8;  // ab_f: instant, as in the paper
  step_activations(*rig, s, 0.0);
  EXPECT_EQ(s.activation[0], 0.8);
}

TEST(Solver, MuscleEllipsoidsCoverTheirBones) {
  std::mt19937 rng(17);
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  set_activations(*rig, s, random_activations(*rig, rng));
  std::vector<Ellipsoid> out(rig->muscle_count());
  muscle_ellipsoids(*rig, s, BodyTransform{}, out);
  for (int m = 0; m < rig->muscle_count(); ++m) {
    const int b = rig->muscle_bone[m];
    const Vec3 dir = glm::normalize(s.end[b] - s.start[b]);
    EXPECT_NEAR(glm::length(out[m].rotation * Vec3(1, 0, 0) - dir), 0.0, 1e-12);
    const double r = rig->muscle_radius[m] * (1 + rig->muscle_bulge[m] * s.activation[m]);
    // Half its radius off the bone's middle, square to the bone: the bone stays inside it.
    const Vec3 off = out[m].center - 0.5 * (s.start[b] + s.end[b]);
    EXPECT_NEAR(glm::length(off), 0.5 * r, 1e-12);
    EXPECT_NEAR(glm::dot(off, dir), 0.0, 1e-12);
    EXPECT_NEAR(out[m].radii.x, 0.5 * rig->bone_length[b], 1e-15);
    EXPECT_DOUBLE_EQ(out[m].radii.y, r);
    EXPECT_DOUBLE_EQ(out[m].radii.z, r);
  }
}

// Flexors lie inside their joint's bend and extensors outside, on either bone, so the two
// ellipsoids of a joint never coincide.
TEST(Solver, FlexorsSitInsideTheBendAndExtensorsOutside) {
  int checked = 0, extensors = 0;
  for (const auto& rig : all_rigs()) {
    ASSERT_TRUE(rig);
    for (int t = 0; t < rig->tendon_count(); ++t) {
      // Bend this joint alone, halfway, by its flexors.
      State s = make_state(*rig);
      std::vector<double> a(rig->muscle_count(), 0.0);
      for (int m = 0; m < rig->muscle_count(); ++m)
        if (rig->muscle_tendon[m] == t && rig->muscle_sign[m] > 0) a[m] = 0.5;
      set_activations(*rig, s, a);
      if (rig->tendon_kind[t] != DofKind::bend) continue;  // a swing or twist has no bend
      const double angle = measured_angle(*rig, s, t);
      if (angle < 0.02 || angle > kPi - 0.02) continue;  // no bend to be inside of
      const Vec3 joint = s.start[rig->tendon_end[t]];
      const int p = rig->tendon_start[t], c = rig->tendon_end[t];
      const Vec3 inside = glm::normalize(glm::normalize(s.start[p] - joint) + glm::normalize(s.end[c] - joint));
      std::vector<Ellipsoid> out(rig->muscle_count());
      muscle_ellipsoids(*rig, s, BodyTransform{}, out);
      for (int m = 0; m < rig->muscle_count(); ++m) {
        if (rig->muscle_tendon[m] != t) continue;
        const int b = rig->muscle_bone[m];
        const Vec3 off = out[m].center - 0.5 * (s.start[b] + s.end[b]);
        EXPECT_GT(rig->muscle_sign[m] * glm::dot(off, inside), 0.0)
            << rig->name << " muscle " << rig->muscle_id[m] << " on tendon " << rig->tendon_id[t];
        ++checked;
        extensors += rig->muscle_sign[m] < 0;
      }
    }
  }
  EXPECT_GT(checked, 90);  // every muscle of every rig here but a few on straight joints
  EXPECT_GT(extensors, 30);
}

TEST(Solver, BodyTransformAppliesToEveryOutput) {
  std::mt19937 rng(19);
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  set_activations(*rig, s, random_activations(*rig, rng));
  BodyTransform body;
  body.translation = Vec3(1, -2, 3);
  body.rotation = axis_angle(glm::normalize(Vec3(1, 2, 2)), 0.7);
  body.scale = 2.5;
  std::vector<BoneSegment> bones(rig->bone_count()), plain(rig->bone_count());
  bone_segments(*rig, s, body, bones);
  bone_segments(*rig, s, BodyTransform{}, plain);
  std::vector<Ellipsoid> m(rig->muscle_count()), m0(rig->muscle_count());
  muscle_ellipsoids(*rig, s, body, m);
  muscle_ellipsoids(*rig, s, BodyTransform{}, m0);
  for (int b = 0; b < rig->bone_count(); ++b) {
    const Vec3 expected = body.translation + rotate_about_axis(2.5 * plain[b].end, Vec3(1, 2, 2), 0.7);
    EXPECT_NEAR(glm::length(bones[b].end - expected), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(bones[b].end - bones[b].start), 2.5 * rig->bone_length[b], 1e-12);
  }
  for (int k = 0; k < rig->muscle_count(); ++k) {
    EXPECT_NEAR(glm::length(m[k].center - body.point(m0[k].center)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(m[k].radii - 2.5 * m0[k].radii), 0.0, 1e-12);
    const Vec3 dir = glm::normalize(bones[rig->muscle_bone[k]].end - bones[rig->muscle_bone[k]].start);
    EXPECT_NEAR(glm::length(m[k].rotation * Vec3(1, 0, 0) - dir), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace sinew
