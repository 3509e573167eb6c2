// The bundled models and clips: all valid, every clip bound to the skeleton it animates, and the
// human's joints doing what issue 20 asks of them (no connector bones, a head that turns 70
// degrees each way, a forearm that turns 80, an arm that reaches overhead and across the chest),
// measured on the core's pose.
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <utility>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sinew/core/skeleton.hpp"
#include "sinew/core/solver.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using Commands = std::initializer_list<std::pair<const char*, double>>;

std::shared_ptr<const Rig> human() { return test::load_or_fail(test::models_dir() + "/human.xml"); }

// The pose the core settles on with these commands held (every other muscle relaxed): one update
// long enough for every activation to reach its command.
State pose(const Rig& rig, Commands commands) {
  State s = make_state(rig);
  for (const auto& [id, c] : commands) {
    const int m = rig.muscle_index.find(id);
    EXPECT_GE(m, 0) << id;
    if (m >= 0) s.command[m] = c;
  }
  update(rig, s, 100.0);
  return s;
}

int bone(const Rig& rig, const char* id) {
  const int b = rig.bone_index.find(id);
  EXPECT_GE(b, 0) << id;
  return b;
}

double degrees(double radians) { return radians * 180.0 / kPi; }

// The signed angle (degrees) from a to b about axis, after projecting both square to it.
double turn_about(const Vec3& axis, const Vec3& a, const Vec3& b) {
  const Vec3 n = glm::normalize(axis);
  const Vec3 pa = a - glm::dot(a, n) * n, pb = b - glm::dot(b, n) * n;
  return degrees(std::atan2(glm::dot(glm::cross(pa, pb), n), glm::dot(pa, pb)));
}

TEST(Models, EveryBundledSkeletonCompiles) {
  const auto models = test::bundled_models();
  ASSERT_GE(models.size(), 3u);
  for (const std::string& path : models) EXPECT_TRUE(test::load_or_fail(path)) << path;
}

TEST(Models, HumanIsAWholeBody) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  EXPECT_GE(rig->bone_count(), 20);
  for (const char* id : {"pelvis", "spine", "chest", "neck", "head", "clavicle_l", "clavicle_r", "upper_arm_l",
                         "upper_arm_r", "forearm_l", "forearm_r", "hand_l", "hand_r", "hip_l", "hip_r", "thigh_l",
                         "thigh_r", "shin_l", "shin_r", "foot_l", "foot_r"}) {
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

// Every bone is an anatomical part: none is under 5 cm (the shortest, the pelvis, is the 6 cm
// sacrum), so there is no exception to list; the connector bones of the hinge-only human
// (shoulder_*, hip_socket_*, 3 to 4 cm) are gone.
TEST(Models, HumanHasNoConnectorBones) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  for (int b = 0; b < rig->bone_count(); ++b) EXPECT_GE(rig->bone_length[b], 0.05) << rig->bone_id[b];
  for (const char* id : {"shoulder_l", "shoulder_r", "hip_socket_l", "hip_socket_r"}) {
    EXPECT_LT(rig->bone_index.find(id), 0) << id;
  }
}

// Shoulders and hips turn three ways inside a cone, the spine and neck three ways, the head,
// clavicles, forearms, wrists and ankles two, the elbows and knees one.
TEST(Models, HumanJointsHaveTheirDegreesOfFreedom) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  struct Want {
    const char* bone;
    int dofs;
    bool twist, cone;
  };
  for (const char* s : {"_l", "_r"}) {
    const std::string side = s;
    for (const Want& w : {Want{"upper_arm", 3, true, true}, Want{"thigh", 3, true, true},
                          Want{"clavicle", 2, false, false}, Want{"forearm", 2, true, false},
                          Want{"hand", 2, false, false}, Want{"foot", 2, false, false},
                          Want{"shin", 1, false, false}}) {
      const std::string id = w.bone + side;
      const int b = rig->bone_index.find(id);
      ASSERT_GE(b, 0) << id;
      EXPECT_EQ(rig->bone_dof_count[b], w.dofs) << id;
      const int last = rig->bone_dofs[rig->bone_dof_start[b] + rig->bone_dof_count[b] - 1];
      EXPECT_EQ(rig->tendon_kind[last] == DofKind::twist, w.twist) << id;
      bool cone = false;
      for (int c : rig->cone_bone) cone |= c == b;
      EXPECT_EQ(cone, w.cone) << id;
    }
  }
  for (const char* id : {"spine", "chest", "neck"}) EXPECT_EQ(rig->bone_dof_count[bone(*rig, id)], 3) << id;
  EXPECT_EQ(rig->bone_dof_count[bone(*rig, "head")], 2);
}

// Head turn: the neck turns and the head turns on it; the face's direction relative to the
// chest swings at least 70 degrees to each side, and the head stays upright.
TEST(Models, HumanHeadTurns70DegreesEachWay) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  const int head = bone(*rig, "head"), chest = bone(*rig, "chest");
  for (const bool left : {true, false}) {
    const State s = left ? pose(*rig, {{"sternocleidomastoid_r", 1.0}, {"obliquus_capitis_l", 1.0}})
                         : pose(*rig, {{"sternocleidomastoid_l", 1.0}, {"obliquus_capitis_r", 1.0}});
    const Vec3 face = glm::conjugate(s.rotation[chest]) * s.rotation[head] * Vec3(0, 0, 1);
    const double yaw = degrees(std::atan2(face.x, face.z));  // toward +x is the body's left
    if (left) {
      EXPECT_GE(yaw, 70.0);
    } else {
      EXPECT_LE(yaw, -70.0);
    }
    EXPECT_NEAR(glm::length(glm::normalize(s.end[head] - s.start[head]) - Vec3(0, 1, 0)), 0.0, 1e-9);
  }
}

// Forearm turn: pronation and supination turn the hand about the forearm's line at least 80
// degrees each way (the hand leans 10 degrees off that line at rest, so its turn is seen).
TEST(Models, HumanForearmTurns80DegreesEachWay) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  for (const char* s : {"_l", "_r"}) {
    const std::string side = s;
    const int forearm = bone(*rig, ("forearm" + side).c_str()), hand = bone(*rig, ("hand" + side).c_str());
    const Vec3 axis = rig->bone_rest_end[forearm] - rig->bone_rest_start[forearm];
    const Vec3 rest = rig->bone_rest_end[hand] - rig->bone_rest_start[hand];
    const std::string pronator = "pronator_teres" + side, supinator = "supinator" + side;
    const State p = pose(*rig, {{pronator.c_str(), 1.0}});
    const State q = pose(*rig, {{supinator.c_str(), 1.0}});
    // The forearm itself stays put: the turn is about its own line.
    EXPECT_LT(glm::length(p.end[forearm] - rig->bone_rest_end[forearm]), 1e-9);
    const double pronation = turn_about(axis, rest, p.end[hand] - p.start[hand]);
    const double supination = turn_about(axis, rest, q.end[hand] - q.start[hand]);
    // Pronation turns the palm (forward at rest) in toward the body: about the forearm's line,
    // which points down, that is positive on the left and negative on the right.
    // (80 degrees is pronation's limit: allow its round-off through the turn and atan2.)
    const double inward = side == "_l" ? 1.0 : -1.0;
    EXPECT_GE(inward * pronation, 80.0 - 1e-9) << side;
    EXPECT_LE(inward * supination, -80.0) << side;
  }
}

// Overhead: the shoulder's flexion alone, or its abduction alone, raises the straight arm's hand
// at least 25 cm above the crown; the hand stays on its own side of the body.
TEST(Models, HumanArmReachesOverhead) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  const int head = bone(*rig, "head");
  for (const char* s : {"_l", "_r"}) {
    const std::string side = s;
    const int hand = bone(*rig, ("hand" + side).c_str());
    const double out = side == "_l" ? 1.0 : -1.0;
    for (const std::string& raise : {"anterior_deltoid" + side, "deltoid" + side}) {
      const std::string triceps = "triceps" + side;
      const State st = pose(*rig, {{raise.c_str(), 1.0}, {triceps.c_str(), 1.0}});
      EXPECT_GT(st.end[hand].y, st.end[head].y + 0.25) << raise;
      EXPECT_GT(out * st.end[hand].x, 0.0) << raise;
    }
  }
}

// Across the chest: raised forward to shoulder height and drawn in, the hand reaches past the
// other shoulder, in front of the chest and at about its height.
TEST(Models, HumanArmReachesAcrossTheChest) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  const int chest = bone(*rig, "chest");
  for (const char* s : {"_l", "_r"}) {
    const std::string side = s, other = side == "_l" ? "_r" : "_l";
    const int hand = bone(*rig, ("hand" + side).c_str());
    const int far_shoulder = bone(*rig, ("clavicle" + other).c_str());
    const double out = side == "_l" ? 1.0 : -1.0;
    const std::string flexor = "anterior_deltoid" + side, adductor = "pectoralis" + side;
    const int t = rig->tendon_index.find("shoulder_flexion" + side);
    ASSERT_GE(t, 0);
    // The flexion that brings the arm level: 90 degrees of its max_angle.
    const State st = pose(*rig, {{flexor.c_str(), (kPi / 2) / max_flexion(*rig, t)}, {adductor.c_str(), 1.0}});
    const Vec3 h = st.end[hand];
    EXPECT_LT(out * h.x, out * st.end[far_shoulder].x) << side;  // past the other shoulder
    EXPECT_GT(h.z, 0.2) << side;                                  // in front of the chest
    EXPECT_GT(h.y, st.start[chest].y) << side;                    // at chest height
    EXPECT_LT(h.y, st.end[chest].y + 0.2) << side;
  }
}

TEST(Models, EveryClipBindsToItsSkeleton) {
  const auto clips = test::bundled_clips();
  ASSERT_GE(clips.size(), 8u);
  const auto human = test::load_or_fail(test::models_dir() + "/human.xml");
  const auto dog = test::load_or_fail(test::models_dir() + "/dog.xml");
  ASSERT_TRUE(human && dog);
  for (const char* name : {"look_around.xml", "throw.xml", "wave.xml"}) {
    EXPECT_TRUE(std::filesystem::exists(test::models_dir() + "/clips/" + name)) << name;
  }
  for (const std::string& path : clips) {
    const bool for_dog = std::filesystem::path(path).filename().string().rfind("dog", 0) == 0;
    const auto clip = load_clip(path, for_dog ? *dog : *human);
    EXPECT_TRUE(clip.ok()) << path << ": " << (clip.ok() ? "" : format(clip.errors().front()));
  }
}

// The clips that show what only ball joints can do do it: look_around turns the head past 60
// degrees to each side, throw turns the shoulder and twists the trunk, wave turns the forearm.
TEST(Models, NewClipsUseTheNewJoints) {
  const auto rig = human();
  ASSERT_TRUE(rig);
  auto play = [&](const char* name, auto&& each_frame) {
    const auto clip = load_clip(test::models_dir() + "/clips/" + name, *rig);
    ASSERT_TRUE(clip.ok()) << name;
    Skeleton sk(rig);
    ASSERT_TRUE(sk.play(clip.value()).ok());
    for (int f = 0; f < 60 * 5; ++f) {
      sk.update(1.0 / 60);
      each_frame(sk.state());
    }
  };
  auto angle = [&](const State& s, const char* tendon) {
    const int t = rig->tendon_index.find(tendon);
    EXPECT_GE(t, 0) << tendon;
    return t >= 0 ? degrees(joint_angle(*rig, s, t)) : 0.0;
  };
  const int head = bone(*rig, "head"), chest = bone(*rig, "chest");
  double left = 0, right = 0;
  play("look_around.xml", [&](const State& s) {
    const Vec3 face = glm::conjugate(s.rotation[chest]) * s.rotation[head] * Vec3(0, 0, 1);
    const double yaw = degrees(std::atan2(face.x, face.z));
    left = std::max(left, yaw), right = std::min(right, yaw);
  });
  EXPECT_GT(left, 60.0);
  EXPECT_LT(right, -60.0);
  double outward = 0, inward = 0, twist_lo = 0, twist_hi = 0;
  play("throw.xml", [&](const State& s) {
    const double r = angle(s, "shoulder_rotation_r"), t = angle(s, "thoracic_rotation");
    outward = std::max(outward, r), inward = std::min(inward, r);
    twist_lo = std::min(twist_lo, t), twist_hi = std::max(twist_hi, t);
  });
  EXPECT_GT(outward, 60.0);   // cocked: turned outward (positive on the right)
  EXPECT_LT(inward, -40.0);   // the throw: turned inward
  EXPECT_LT(twist_lo, -15.0); // the trunk turns right in the wind-up ...
  EXPECT_GT(twist_hi, 5.0);   // ... and through to the left
  double pro = 0, sup = 0;
  play("wave.xml", [&](const State& s) {
    const double f = angle(s, "forearm_rotation_l");
    pro = std::max(pro, f), sup = std::min(sup, f);
  });
  EXPECT_GT(pro, 30.0);
  EXPECT_LT(sup, -30.0);
}

}  // namespace
}  // namespace sinew
