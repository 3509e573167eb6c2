#include "sinew/core/rig.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

using test::kArmXml;
using test::kChainXml;
using test::rig_from;

TEST(Rig, FlatHierarchyParentsFirst) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  ASSERT_EQ(rig->bone_count(), 4);
  EXPECT_EQ(rig->bone_parent, (std::vector<int>{-1, 0, 1, 1}));
  for (int b = 0; b < rig->bone_count(); ++b) EXPECT_LT(rig->bone_parent[b], b);
  EXPECT_EQ(rig->bone_tendon, (std::vector<int>{-1, 0, 1, 2}));
  EXPECT_DOUBLE_EQ(rig->bone_length[1], 1.0);
  EXPECT_EQ(rig->bone_index.find("c"), 2);
  EXPECT_EQ(rig->bone_index.find("nope"), -1);
}

TEST(Rig, RestAngleAndLengthsFromTheLawOfCosines) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  // ab: u = (0,-1,0), v = (0.6,0.8,0): cos = -0.8.
  EXPECT_NEAR(rig->tendon_rest_angle[0], std::acos(-0.8), 1e-12);
  const double a = 0.5 * 1.0, b = 0.5 * 1.0;  // midpoints, as the paper's text says
  EXPECT_DOUBLE_EQ(rig->tendon_a[0], a);
  EXPECT_DOUBLE_EQ(rig->tendon_b[0], b);
  EXPECT_NEAR(rig->tendon_rest_length[0], std::sqrt(a * a + b * b + 2 * a * b * 0.8), 1e-12);
  EXPECT_NEAR(rig->tendon_min_length[0], side_by_angle(a, b, 20 * kDegToRad), 1e-15);
  EXPECT_NEAR(rig->tendon_max_length[0], a + b, 1e-15);
  // bd: origin 0.2 on b (length 1), insertion 0.9 on d (length 0.8).
  EXPECT_DOUBLE_EQ(rig->tendon_a[2], 0.8);
  EXPECT_DOUBLE_EQ(rig->tendon_b[2], 0.9 * 0.8);
}

TEST(Rig, BentJointAxisDefaultsToContinueTheBend) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  // ab: -normalise(u x v) with u = (0,-1,0), v = (0.6,0.8,0): u x v = (0,0,0.6) -> (0,0,-1).
  EXPECT_NEAR(glm::length(rig->tendon_axis[0] - Vec3(0, 0, -1)), 0.0, 1e-15);
  for (int t = 0; t < rig->tendon_count(); ++t) {
    const int s = rig->tendon_start[t], e = rig->tendon_end[t];
    const Vec3 u = rig->bone_rest_start[s] - rig->bone_rest_start[e];
    const Vec3 v = rig->bone_rest_end[e] - rig->bone_rest_start[e];
    EXPECT_NEAR(glm::dot(rig->tendon_axis[t], glm::normalize(u)), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(rig->tendon_axis[t], glm::normalize(v)), 0.0, 1e-12);
    // A small turn about the axis reduces the angle between u and v: flexion.
    const Vec3 v2 = axis_angle(rig->tendon_axis[t], 1e-3) * v;
    const double before = std::acos(glm::dot(glm::normalize(u), glm::normalize(v)));
    const double after = std::acos(glm::dot(glm::normalize(u), glm::normalize(v2)));
    EXPECT_NEAR(before - after, 1e-3, 1e-9);
  }
}

TEST(Rig, StraightJointTakesTheGivenAxis) {
  const auto rig = rig_from(kArmXml);
  ASSERT_TRUE(rig);
  EXPECT_NEAR(rig->tendon_rest_angle[0], kPi, 1e-12);
  EXPECT_NEAR(glm::length(rig->tendon_axis[0] - Vec3(-1, 0, 0)), 0.0, 1e-15);
}

TEST(Rig, AgreeingAxisOnABentJointIsAccepted) {
  const std::string xml = R"(<skeleton name="s" version="1">
    <bone id="a" start="0 0 0" end="0 1 0"/>
    <bone id="b" parent="a" end="0.6 1.8 0"/>
    <tendon id="ab" start="a" end="b" axis="0 0 -3"/>
  </skeleton>)";
  const auto rig = rig_from(xml);
  ASSERT_TRUE(rig);
  EXPECT_NEAR(glm::length(rig->tendon_axis[0] - Vec3(0, 0, -1)), 0.0, 1e-15);
}

TEST(Rig, MusclesGroupedByTendon) {
  const auto rig = rig_from(kChainXml);
  ASSERT_TRUE(rig);
  EXPECT_EQ(rig->tendon_muscle_count, (std::vector<int>{2, 2, 1}));
  for (int t = 0; t < rig->tendon_count(); ++t) {
    for (int k = 0; k < rig->tendon_muscle_count[t]; ++k) {
      EXPECT_EQ(rig->muscle_tendon[rig->tendon_muscles[rig->tendon_muscle_start[t] + k]], t);
    }
  }
  EXPECT_EQ(rig->muscle_sign, (std::vector<double>{1, -1, 1, -1, 1}));
  EXPECT_DOUBLE_EQ(rig->muscle_radius[0], 0.05);  // default
  EXPECT_DOUBLE_EQ(rig->muscle_bulge[4], 2.0);
  EXPECT_DOUBLE_EQ(rig->muscle_deactivation_time[2], 0.3);
}

TEST(Rig, SeveralRootsAndChildren) {
  const std::string xml = R"(<skeleton name="s" version="1">
    <bone id="r1" start="0 0 0" end="0 1 0"/>
    <bone id="r2" start="5 0 0" end="5 1 0"/>
    <bone id="k1" parent="r1" start="0 1 0" end="1 1 0"/>
    <bone id="k2" parent="r1" end="-1 1 0"/>
  </skeleton>)";
  const auto rig = rig_from(xml);
  ASSERT_TRUE(rig);
  EXPECT_EQ(rig->bone_parent, (std::vector<int>{-1, -1, 0, 0}));
}

}  // namespace
}  // namespace sinew
