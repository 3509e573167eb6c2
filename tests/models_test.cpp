// The bundled models and clips: all valid, every clip bound to the skeleton it animates.
#include <filesystem>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

TEST(Models, EveryBundledSkeletonCompiles) {
  const auto models = test::bundled_models();
  ASSERT_GE(models.size(), 3u);
  for (const std::string& path : models) EXPECT_TRUE(test::load_or_fail(path)) << path;
}

TEST(Models, HumanIsAWholeBody) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(rig);
  EXPECT_GE(rig->bone_count(), 20);
  for (const char* id : {"pelvis", "spine", "neck", "head", "clavicle_l", "clavicle_r", "upper_arm_l",
                         "upper_arm_r", "forearm_l", "forearm_r", "hand_l", "hand_r", "thigh_l", "thigh_r",
                         "shin_l", "shin_r", "foot_l", "foot_r"}) {
    EXPECT_GE(rig->bone_index.find(id), 0) << id;
  }
  // Every tendon has a flexor and an extensor.
  for (int t = 0; t < rig->tendon_count(); ++t) {
    bool flex = false, extend = false;
    for (int k = 0; k < rig->tendon_muscle_count[t]; ++k) {
      const int m = rig->tendon_muscles[rig->tendon_muscle_start[t] + k];
      (rig->muscle_sign[m] > 0 ? flex : extend) = true;
    }
    EXPECT_TRUE(flex && extend) << rig->tendon_id[t];
  }
  // An adult: 1.6 to 1.95 m from the soles to the top of the head.
  double lo = 1e9, hi = -1e9;
  for (int b = 0; b < rig->bone_count(); ++b) {
    for (const Vec3& p : {rig->bone_rest_start[b], rig->bone_rest_end[b]}) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  }
  EXPECT_GT(hi - lo, 1.6);
  EXPECT_LT(hi - lo, 1.95);
}

TEST(Models, EveryClipBindsToItsSkeleton) {
  const auto clips = test::bundled_clips();
  ASSERT_GE(clips.size(), 6u);
  const auto human = test::load_or_fail(test::models_dir() + "/human.xml");
  const auto dog = test::load_or_fail(test::models_dir() + "/dog.xml");
  ASSERT_TRUE(human && dog);
  for (const std::string& path : clips) {
    const bool for_dog = std::filesystem::path(path).filename().string().rfind("dog", 0) == 0;
    const auto clip = load_clip(path, for_dog ? *dog : *human);
    EXPECT_TRUE(clip.ok()) << path << ": " << (clip.ok() ? "" : format(clip.errors().front()));
  }
}

}  // namespace
}  // namespace sinew
