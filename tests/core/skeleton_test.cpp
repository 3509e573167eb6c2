#include "sinew/skeleton.hpp"

#include <cmath>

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

}  // namespace
}  // namespace sinew
