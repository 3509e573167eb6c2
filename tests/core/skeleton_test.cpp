#include "sinew/core/skeleton.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

std::shared_ptr<const Clip> curl_clip(const Rig& rig) {
  Result<ClipDesc> desc = parse_clip_xml(R"(<animation name="curl">
    <track muscle="biceps"><key time="0" value="0"/><key time="1" value="1"/></track>
  </animation>)", "curl.xml");
  EXPECT_TRUE(desc.ok());
  Result<std::shared_ptr<const Clip>> clip = compile_clip(desc.value(), rig);
  EXPECT_TRUE(clip.ok());
  return clip.value();
}

TEST(Skeleton, ParseContractUpdate) {
  Result<Skeleton> sk = parse_skeleton(test::kArmXml);
  ASSERT_TRUE(sk.ok()) << format(sk.errors().front());
  ASSERT_TRUE(sk->contract("biceps", 1.0).ok());
  sk->update(1.0 / 60);
  EXPECT_NEAR(sk->joint_angle(0) * kRadToDeg, 30.0, 1e-9);
  ASSERT_TRUE(sk->release("biceps").ok());
  sk->update(1.0 / 60);
  EXPECT_NEAR(sk->joint_angle(0) * kRadToDeg, 180.0, 1e-9);
}

TEST(Skeleton, UnknownMuscleSuggestsTheNearest) {
  Result<Skeleton> sk = parse_skeleton(test::kArmXml);
  ASSERT_TRUE(sk.ok());
  const Status st = sk->contract("bicep", 1.0);
  ASSERT_FALSE(st.ok());
  EXPECT_THAT(st.errors().front().message, ::testing::HasSubstr("did you mean 'biceps'"));
  EXPECT_FALSE(sk->contract("biceps", 1.5).ok());
  EXPECT_FALSE(sk->contract("biceps", std::nan("")).ok());
}

TEST(Skeleton, ClipDrivesAndContractOverridesUntilReleased) {
  Result<Skeleton> sk = parse_skeleton(test::kArmXml);
  ASSERT_TRUE(sk.ok());
  ASSERT_TRUE(sk->play(curl_clip(sk->rig())).ok());
  sk->update(0.5);  // the update samples the clip at the new play time
  EXPECT_DOUBLE_EQ(sk->time(), 0.5);
  EXPECT_DOUBLE_EQ(sk->state().command[0], 0.5);
  ASSERT_TRUE(sk->contract("biceps", 0.1).ok());
  sk->update(0.25);
  EXPECT_DOUBLE_EQ(sk->state().command[0], 0.1);
  sk->release(0);
  sk->update(0.25);
  EXPECT_DOUBLE_EQ(sk->state().command[0], 1.0);
  sk->stop();
  sk->update(0.1);
  EXPECT_DOUBLE_EQ(sk->state().command[0], 0.0);
}

TEST(Skeleton, HoldKeepsPlayTimeWhileMusclesMove) {
  // A biceps with a 0.1 s time constant: held play time, but its activation follows e^(-t/tau).
  Result<Skeleton> sk = parse_skeleton(R"(<skeleton name="arm" version="1">
    <bone id="upper" start="0 0 0" end="0 -0.3 0"/>
    <bone id="fore" parent="upper" end="0 -0.5659 0.0469"/>
    <tendon id="elbow" start="upper" end="fore" min_angle="35"/>
    <muscle id="biceps" bone="upper" tendon="elbow" activation_time="0.1"/>
  </skeleton>)");
  ASSERT_TRUE(sk.ok()) << format(sk.errors().front());
  ASSERT_TRUE(sk->play(curl_clip(sk->rig()), 0.5).ok());
  EXPECT_FALSE(sk->overridden(0));
  sk->hold(0.1);
  EXPECT_DOUBLE_EQ(sk->time(), 0.5);
  EXPECT_DOUBLE_EQ(sk->state().command[0], 0.5);  // the clip sampled at the held time
  EXPECT_NEAR(sk->state().activation[0], 0.5 * (1 - std::exp(-1.0)), 1e-12);
  ASSERT_TRUE(sk->contract("biceps", 0.8).ok());
  EXPECT_TRUE(sk->overridden(0));
  EXPECT_DOUBLE_EQ(sk->override_value(0), 0.8);
}

TEST(Skeleton, OutputsFollowTheBodyTransform) {
  Result<Skeleton> sk = parse_skeleton(test::kArmXml);
  ASSERT_TRUE(sk.ok());
  BodyTransform body;
  body.translation = Vec3(0, 0, 5);
  body.scale = 2.0;
  ASSERT_TRUE(sk->set_body_transform(body).ok());
  EXPECT_NEAR(glm::length(sk->bones()[0].start - Vec3(0, 3, 5)), 0.0, 1e-12);
  EXPECT_NEAR(sk->muscles()[0].radii.y, 0.08, 1e-15);
  body.scale = 0.0;
  EXPECT_FALSE(sk->set_body_transform(body).ok());
  body.scale = 1.0;
  body.rotation = Quat(2, 0, 0, 0);
  EXPECT_FALSE(sk->set_body_transform(body).ok());
}

TEST(Skeleton, OneRigServesManyCharacters) {
  Result<Skeleton> a = parse_skeleton(test::kArmXml);
  ASSERT_TRUE(a.ok());
  Skeleton b(a->shared_rig());
  ASSERT_TRUE(a->contract("biceps").ok());
  a->update(0.1);
  b.update(0.1);
  EXPECT_NEAR(a->joint_angle(0) * kRadToDeg, 30.0, 1e-9);
  EXPECT_NEAR(b.joint_angle(0) * kRadToDeg, 180.0, 1e-9);
}

// Updates that turn no joint skip posing the bones: what they leave is, to the bit, what the
// whole update (sinew::update on a copy of the state) gives, through phases of moving and of
// settled muscles; and pose_version() changes exactly when the pose does.
TEST(Skeleton, AnUpdateThatTurnsNoJointLeavesTheBonesAsTheWholeUpdateWould) {
  Result<Skeleton> sk = parse_skeleton(test::kChainXml);
  ASSERT_TRUE(sk.ok());
  const Rig& rig = sk->rig();
  BodyTransform body;
  body.translation = Vec3(1, 2, 3);
  ASSERT_TRUE(sk->set_body_transform(body).ok());
  State whole = sk->state();
  std::vector<BoneSegment> segments(rig.bone_count());
  int posed = 0, kept = 0;
  const double dt = 1.0 / 60.0;
  for (int k = 0; k < 600; ++k) {
    // Phases of 150 updates: the slow flexor pulls, then the others too, then all let go, then
    // one pulls again.
    if (k == 0) {
      ASSERT_TRUE(sk->contract("bc_f", 0.6).ok());
    } else if (k == 150) {
      ASSERT_TRUE(sk->contract("ab_f", 0.4).ok() && sk->contract("bd_f", 1.0).ok());
    } else if (k == 300) {
      sk->release_all();
    } else if (k == 450) {
      ASSERT_TRUE(sk->contract("bc_e", 0.5).ok());
    }
    const std::uint64_t before = sk->pose_version();
    const std::vector<double> flexion = sk->state().flexion;
    sk->update(dt);
    whole.command = sk->state().command;
    update(rig, whole, dt);
    bone_segments(rig, whole, body, segments);
    const State& s = sk->state();
    for (int b = 0; b < rig.bone_count(); ++b) {
      for (int e = 0; e < 3; ++e) {
        ASSERT_EQ(s.start[b][e], whole.start[b][e]) << "update " << k << ", bone " << b;
        ASSERT_EQ(s.end[b][e], whole.end[b][e]) << "update " << k << ", bone " << b;
        ASSERT_EQ(sk->bones()[b].end[e], segments[b].end[e]) << "update " << k << ", bone " << b;
      }
      ASSERT_EQ(s.rotation[b], whole.rotation[b]) << "update " << k << ", bone " << b;
    }
    ASSERT_EQ(s.flexion, whole.flexion) << "update " << k;
    ASSERT_EQ(s.activation, whole.activation) << "update " << k;
    const bool turned = s.flexion != flexion;
    EXPECT_EQ(sk->pose_version() != before, turned) << "update " << k;
    (turned ? posed : kept) += 1;
  }
  // Both kinds happened: the muscles moved the joints for a while, and then settled (the slow
  // flexor, 0.3 s to let go, settles to the bit only after hundreds of updates).
  EXPECT_GT(posed, 40);
  EXPECT_GT(kept, 50);
  // A new body transform is a new pose too.
  const std::uint64_t before = sk->pose_version();
  body.translation.x += 1.0;
  ASSERT_TRUE(sk->set_body_transform(body).ok());
  EXPECT_NE(sk->pose_version(), before);
}

// A pose version names one pose wherever it is found: two skeletons given the same calls hold
// different versions, and a copy holds its original's until either changes its pose. (A reader
// that keeps a version, as a physics world does its driver's, is not fooled by a skeleton
// assigned over the one it read.)
TEST(Skeleton, PoseVersionsAreUniqueAcrossSkeletonsAndKeptByACopy) {
  Result<Skeleton> a = parse_skeleton(test::kChainXml);
  Result<Skeleton> b = parse_skeleton(test::kChainXml);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->pose_version(), b->pose_version());
  BodyTransform body;
  body.translation = Vec3(1, 2, 3);
  for (Skeleton* sk : {&a.value(), &b.value()}) {
    ASSERT_TRUE(sk->set_body_transform(body).ok());
    ASSERT_TRUE(sk->contract("bc_f", 0.6).ok());
    sk->update(0.1);
  }
  EXPECT_NE(a->pose_version(), b->pose_version());
  Skeleton copy = a.value();
  EXPECT_EQ(copy.pose_version(), a->pose_version());
  body.translation.x += 1.0;
  ASSERT_TRUE(copy.set_body_transform(body).ok());
  EXPECT_NE(copy.pose_version(), a->pose_version());
  ASSERT_TRUE(a->set_body_transform(body).ok());  // the same pose, reached apart: a new version
  EXPECT_NE(copy.pose_version(), a->pose_version());
}

}  // namespace
}  // namespace sinew
