// Joints of several degrees of freedom (docs/format.md, "Joints"): the documented rules written
// again here from the doc, in 3x3 matrices rather than the core's quaternions, and held against
// the core; the worked example's figures; cones, twists and swings.
#include <array>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/core/solver.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using Mat = std::array<std::array<double, 3>, 3>;

Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
Vec3 times(const Mat& m, const Vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
// Rodrigues' rotation matrix: the turn by t about unit axis a.
Mat turn(const Vec3& a, double t) {
  const double c = std::cos(t), s = std::sin(t), k = 1.0 - c;
  return {{{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s},
           {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s},
           {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k}}};
}
const Mat kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

// The doc's rules from activations to bone end points, given the compiled rest pose and axes.
std::vector<Vec3> documented_pose(const Rig& rig, const std::vector<double>& activation) {
  const int nt = rig.tendon_count();
  std::vector<double> f(nt, 0.0);
  for (int t = 0; t < nt; ++t) {
    double net = 0.0;
    for (int m = 0; m < rig.muscle_count(); ++m)
      if (rig.muscle_tendon[m] == t) net += rig.muscle_sign[m] * activation[m];
    const double n = std::min(std::abs(net), 1.0);
    const double lo = rig.tendon_min_angle[t], hi = rig.tendon_max_angle[t];
    if (rig.tendon_kind[t] != DofKind::bend) {
      f[t] = net >= 0 ? n * hi : n * lo;
      continue;
    }
    if (net == 0.0) continue;
    const double a = rig.tendon_a[t], b = rig.tendon_b[t];
    auto d = [&](double th) { return std::sqrt(a * a + b * b - 2 * a * b * std::cos(th)); };
    const double rest = d(rig.tendon_rest_angle[t]);
    const double len = net >= 0 ? rest - n * (rest - d(lo)) : rest + n * (d(hi) - rest);
    const double c = std::clamp((a * a + b * b - len * len) / (2 * a * b), -1.0, 1.0);
    f[t] = rig.tendon_rest_angle[t] - std::clamp(std::acos(c), lo, hi);
  }
  std::vector<Mat> rot(rig.bone_count());
  std::vector<Vec3> end(rig.bone_count());
  for (int b = 0; b < rig.bone_count(); ++b) {
    const int p = rig.bone_parent[b];
    // This joint's degrees of freedom: bends and swings in file order, then the twist.
    std::vector<int> dofs;
    for (int pass = 0; pass < 2; ++pass)
      for (int t = 0; t < nt; ++t)
        if (rig.tendon_end[t] == b && (rig.tendon_kind[t] == DofKind::twist) == (pass == 1)) dofs.push_back(t);
    std::vector<double> fj;
    for (int t : dofs) fj.push_back(f[t]);
    for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
      if (rig.cone_bone[c] != b) continue;
      const double swing = std::sqrt(fj[0] * fj[0] + fj[1] * fj[1]);
      if (swing > rig.cone_angle[c]) {
        fj[0] *= rig.cone_angle[c] / swing;
        fj[1] *= rig.cone_angle[c] / swing;
      }
    }
    Mat r = p < 0 ? kIdentity : rot[p];
    for (std::size_t k = 0; k < dofs.size(); ++k) r = mul(r, turn(rig.tendon_axis[dofs[k]], fj[k]));
    rot[b] = r;
    const Vec3 start = p < 0 ? rig.bone_rest_start[b] : end[p];
    end[b] = start + times(r, rig.bone_rest_end[b] - rig.bone_rest_start[b]);
  }
  return end;
}

using test::random_activations;

TEST(Joints, AnImplementationFromTheDocsReproducesThePoses) {
  std::mt19937 rng(2026);
  std::vector<std::shared_ptr<const Rig>> rigs = {test::rig_from(test::kBallXml),
                                                  test::load_or_fail(std::string(SINEW_TEST_DATA_DIR) + "/shoulder.xml")};
  for (const std::string& path : test::bundled_models()) rigs.push_back(test::load_or_fail(path));
  for (const auto& rig : rigs) {
    ASSERT_TRUE(rig);
    double size = 0.0;
    for (double l : rig->bone_length) size += l;
    State s = make_state(*rig);
    for (int trial = 0; trial < 300; ++trial) {
      const std::vector<double> a = random_activations(*rig, rng);
      test::set_activations(*rig, s, a);
      const std::vector<Vec3> want = documented_pose(*rig, a);
      for (int b = 0; b < rig->bone_count(); ++b) {
        ASSERT_LT(glm::length(s.end[b] - want[b]), 1e-6 * size) << rig->name << " " << rig->bone_id[b];
      }
    }
  }
}

TEST(Joints, AxesAreSettledAsDocumented) {
  const auto rig = test::load_or_fail(std::string(SINEW_TEST_DATA_DIR) + "/shoulder.xml");
  ASSERT_TRUE(rig);
  const int abd = rig->tendon_index.find("abduction"), flex = rig->tendon_index.find("flexion"),
            twist = rig->tendon_index.find("rotation"), arm = rig->bone_index.find("arm");
  EXPECT_LT(glm::length(rig->tendon_axis[abd] - Vec3(0, 0, -1)), 1e-15);
  EXPECT_LT(glm::length(rig->tendon_axis[flex] - Vec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(rig->tendon_axis[twist] - Vec3(0, -1, 0)), 1e-15);
  EXPECT_EQ(rig->tendon_kind[abd], DofKind::bend);
  EXPECT_EQ(rig->tendon_kind[flex], DofKind::swing);
  EXPECT_EQ(rig->tendon_kind[twist], DofKind::twist);
  ASSERT_EQ(rig->bone_dof_count[arm], 3);
  EXPECT_EQ(rig->bone_dofs[rig->bone_dof_start[arm]], abd);
  EXPECT_EQ(rig->bone_dofs[rig->bone_dof_start[arm] + 2], twist);
  EXPECT_NEAR(rig->tendon_rest_angle[abd], kPi / 2, 1e-15);
  ASSERT_EQ(rig->cone_bone.size(), 1u);
  EXPECT_NEAR(rig->cone_angle[0], 100 * kDegToRad, 1e-15);
  // A swing's given axis is made square to its bone; a twist's follows its bone.
  const auto tilted = test::rig_from(R"(<skeleton name="t" version="1">
    <bone id="a" start="0 0 0" end="0 1 0"/>
    <bone id="b" parent="a" end="0 2 0"/>
    <tendon id="s" start="a" end="b" kind="swing" axis="2 0.02 0"/>
    <tendon id="w" start="a" end="b" kind="twist"/>
  </skeleton>)");
  ASSERT_TRUE(tilted);
  EXPECT_LT(glm::length(tilted->tendon_axis[0] - Vec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(tilted->tendon_axis[1] - Vec3(0, 1, 0)), 1e-15);
}

// The worked example of docs/format.md, figures computed by hand from its rules.
TEST(Joints, TheWorkedExampleOfTheDocs) {
  const auto rig = test::load_or_fail(std::string(SINEW_TEST_DATA_DIR) + "/shoulder.xml");
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  const int arm = rig->bone_index.find("arm"), abd = rig->tendon_index.find("abduction"),
            flex = rig->tendon_index.find("flexion");
  s.command[rig->muscle_index.find("deltoid")] = 0.5;
  s.command[rig->muscle_index.find("front")] = 0.5;
  update(*rig, s, 0.0);
  EXPECT_NEAR(s.target[abd], 0.2151388, 1e-7);
  EXPECT_NEAR(joint_angle(*rig, s, abd) * kRadToDeg, 117.3542, 1e-4);
  EXPECT_NEAR(joint_angle(*rig, s, flex) * kRadToDeg, 85.0, 1e-12);
  EXPECT_LT(glm::length(s.end[arm] - Vec3(0.2120142, 1.3767769, -0.2988584)), 1e-7);
  s.command[rig->muscle_index.find("front")] = 1.0;
  update(*rig, s, 0.0);
  EXPECT_NEAR(s.flexion[abd] * kRadToDeg, -15.8864, 1e-4);
  EXPECT_NEAR(s.flexion[flex] * kRadToDeg, 98.7301, 1e-4);
  EXPECT_NEAR(std::hypot(s.flexion[abd], s.flexion[flex]), 100 * kDegToRad, 1e-12);
  EXPECT_LT(glm::length(s.end[arm] - Vec3(0.1875360, 1.4437947, -0.2965243)), 1e-7);
}

TEST(Joints, ConesHoldTheSwingAndKeepItsDirection) {
  std::mt19937 rng(5);
  const auto rig = test::rig_from(test::kBallXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  int scaled = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const std::vector<double> a = random_activations(*rig, rng);
    test::set_activations(*rig, s, a);
    for (std::size_t c = 0; c < rig->cone_bone.size(); ++c) {
      const int first = rig->bone_dof_start[rig->cone_bone[c]];
      const int t1 = rig->bone_dofs[first], t2 = rig->bone_dofs[first + 1];
      const double f1 = s.flexion[t1], f2 = s.flexion[t2];
      EXPECT_LE(std::hypot(f1, f2), rig->cone_angle[c] * (1 + 1e-12));
      // Without the cone: each tendon's own target flexion, in the same direction.
      const double g1 = rig->tendon_kind[t1] == DofKind::bend
                            ? rig->tendon_rest_angle[t1] -
                                  std::clamp(angle_by_sides(rig->tendon_a[t1], rig->tendon_b[t1], s.target[t1]),
                                             rig->tendon_min_angle[t1], rig->tendon_max_angle[t1])
                            : s.target[t1];
      const double g2 = rig->tendon_kind[t2] == DofKind::bend
                            ? rig->tendon_rest_angle[t2] -
                                  std::clamp(angle_by_sides(rig->tendon_a[t2], rig->tendon_b[t2], s.target[t2]),
                                             rig->tendon_min_angle[t2], rig->tendon_max_angle[t2])
                            : s.target[t2];
      if (std::hypot(g1, g2) <= rig->cone_angle[c]) continue;
      ++scaled;
      EXPECT_NEAR(f1 * g2 - f2 * g1, 0.0, 1e-12);  // the same direction, shorter
      EXPECT_GE(f1 * g1 + f2 * g2, 0.0);
    }
  }
  EXPECT_GT(scaled, 50);  // the cones were reached, often
}

TEST(Joints, ATwistTurnsABoneAboutItselfAndMovesWhatHangsOffIt) {
  const auto rig = test::rig_from(test::kBallXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  const int fore = rig->bone_index.find("fore"), hand = rig->bone_index.find("hand"),
            thumb = rig->bone_index.find("thumb"), pron = rig->tendon_index.find("pronation");
  s.command[rig->muscle_index.find("pronator")] = 1.0;
  update(*rig, s, 0.0);
  EXPECT_NEAR(s.flexion[pron], 80 * kDegToRad, 1e-15);
  // The forearm and the hand on its line stay put; the thumb, off it, swings round the line.
  EXPECT_LT(glm::length(s.end[fore] - rig->bone_rest_end[fore]), 1e-12);
  EXPECT_LT(glm::length(s.end[hand] - rig->bone_rest_end[hand]), 1e-12);
  const Vec3 axis = glm::normalize(rig->bone_rest_end[fore] - rig->bone_rest_start[fore]);
  const Vec3 r0 = rig->bone_rest_end[thumb] - rig->bone_rest_end[hand], r1 = s.end[thumb] - s.end[hand];
  const Vec3 p0 = r0 - glm::dot(r0, axis) * axis, p1 = r1 - glm::dot(r1, axis) * axis;
  EXPECT_NEAR(glm::dot(r0, axis), glm::dot(r1, axis), 1e-12);
  const double turned = std::atan2(glm::dot(glm::cross(p0, p1), axis), glm::dot(p0, p1));
  EXPECT_NEAR(turned, 80 * kDegToRad, 1e-12);
  // A twist alone still leaves every bone's length.
  for (int b = 0; b < rig->bone_count(); ++b)
    EXPECT_NEAR(glm::length(s.end[b] - s.start[b]), rig->bone_length[b], 1e-12);
}

// A twist's muscles sit either side of their bone, on the start bone too, even where the end
// bone's any_perpendicular runs along the start bone (a spine along z, a leg hanging from it).
TEST(Joints, ATwistsMusclesSitEitherSideOfTheirBone) {
  const auto rig = test::rig_from(R"(<skeleton name="q" version="1">
    <bone id="spine" start="0 1 0" end="0 1 1"/>
    <bone id="leg" parent="spine" end="0 0.5 1"/>
    <tendon id="turn" start="spine" end="leg" kind="twist"/>
    <muscle id="in_spine" bone="spine" tendon="turn"/>
    <muscle id="out_spine" bone="spine" tendon="turn" action="extend"/>
    <muscle id="in_leg" bone="leg" tendon="turn"/>
    <muscle id="out_leg" bone="leg" tendon="turn" action="extend"/>
  </skeleton>)");
  ASSERT_TRUE(rig);
  for (int m = 0; m < rig->muscle_count(); ++m) {
    EXPECT_NEAR(glm::length(rig->muscle_side[m]), 1.0, 1e-12) << rig->muscle_id[m];
    EXPECT_NEAR(rig->muscle_side[m].x, 0.0, 1e-12) << rig->muscle_id[m];  // square to its bone
  }
  EXPECT_LT(glm::dot(rig->muscle_side[0], rig->muscle_side[1]), -0.999);
  EXPECT_LT(glm::dot(rig->muscle_side[2], rig->muscle_side[3]), -0.999);
}

TEST(Joints, LocalRotationsComposeToTheBoneRotations) {
  std::mt19937 rng(11);
  const auto rig = test::rig_from(test::kBallXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  for (int trial = 0; trial < 100; ++trial) {
    test::set_activations(*rig, s, random_activations(*rig, rng));
    for (int b = 0; b < rig->bone_count(); ++b) {
      const int p = rig->bone_parent[b];
      const Quat local = local_rotation(*rig, s, b);
      const Quat composed = p < 0 ? local : s.rotation[p] * local;
      EXPECT_NEAR(std::abs(glm::dot(composed, s.rotation[b])), 1.0, 1e-12);
      // The joint's own turns in order give its local rotation.
      Quat q(1, 0, 0, 0);
      for (int k = 0; k < rig->bone_dof_count[b]; ++k) {
        const int t = rig->bone_dofs[rig->bone_dof_start[b] + k];
        q = q * axis_angle(rig->tendon_axis[t], s.flexion[t]);
      }
      if (p >= 0) {
        EXPECT_NEAR(std::abs(glm::dot(q, local)), 1.0, 1e-12) << rig->bone_id[b];
      }
    }
  }
}

}  // namespace
}  // namespace sinew
