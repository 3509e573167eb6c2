// `sinew pose` prints what the library computes: its JSON is compared with the same update loop
// run in-process, and with closed forms.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sinew/core/skeleton.hpp"
#include "sinew/io/xml.hpp"

#include "cli_run.hpp"

namespace sinew {
namespace {

const std::string kModels = SINEW_MODELS_DIR;
const std::string kBallArm = SINEW_BALL_ARM;  // tests/export/data/ball_arm.xml

using test::CliRun;

CliRun run(const std::string& args) { return test::run_sinew(args); }

nlohmann::json pose(const std::string& args) {
  const CliRun r = run("pose " + args);
  EXPECT_EQ(r.status, 0) << args;
  return nlohmann::json::parse(r.out);
}

Vec3 vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
Quat quat(const nlohmann::json& j) {  // [w, x, y, z]
  return Quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
}
double quat_distance(const Quat& a, const Quat& b) {  // q and -q are one rotation
  return std::min(glm::length(glm::dvec4(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z)),
                  glm::length(glm::dvec4(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z)));
}

TEST(CliPose, SchemaInDocumentOrder) {
  const CliRun r = run("pose " + kModels + "/arm.xml");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"skeleton", "bones", "tendons", "muscles"}));
  std::vector<std::string> bone_keys;
  for (const auto& [k, v] : j["bones"][0].items()) bone_keys.push_back(k);
  EXPECT_EQ(bone_keys, (std::vector<std::string>{"id", "parent", "start", "end", "length", "rotation"}));
  std::vector<std::string> tendon_keys;
  for (const auto& [k, v] : j["tendons"][0].items()) tendon_keys.push_back(k);
  EXPECT_EQ(tendon_keys, (std::vector<std::string>{"id", "kind", "length", "target", "rest", "angle"}));
  const auto rig = load_rig(kModels + "/arm.xml");
  ASSERT_TRUE(rig.ok());
  ASSERT_EQ(j["bones"].size(), static_cast<std::size_t>(rig.value()->bone_count()));
  for (int b = 0; b < rig.value()->bone_count(); ++b) EXPECT_EQ(j["bones"][b]["id"], rig.value()->bone_id[b]);
  for (const char* k : {"id", "start", "end", "length"}) EXPECT_TRUE(j["bones"][0].contains(k)) << k;
  for (const char* k : {"id", "kind", "length", "target", "rest", "angle"}) EXPECT_TRUE(j["tendons"][0].contains(k)) << k;
  for (const char* k : {"id", "bone", "contraction", "activation", "center", "rotation", "radii"})
    EXPECT_TRUE(j["muscles"][0].contains(k)) << k;
  EXPECT_EQ(j["muscles"][0]["rotation"].size(), 4u);
}

TEST(CliPose, MatchesTheLibraryPlayingAClip) {
  const double T = 1.3, fps = 30;
  const nlohmann::json j = pose(kModels + "/human.xml --animation " + kModels + "/clips/wave.xml --time 1.3 --fps 30");
  Result<Skeleton> sk = load_skeleton(kModels + "/human.xml");
  ASSERT_TRUE(sk.ok());
  const auto clip = load_clip(kModels + "/clips/wave.xml", sk->rig());
  ASSERT_TRUE(clip.ok());
  ASSERT_TRUE(sk->play(clip.value()).ok());
  // A viewer's loop at fps: update i at i / fps, the last one at T.
  const int n = static_cast<int>(std::ceil(T * fps - 1e-9));
  for (int i = 1; i <= n; ++i) sk->advance_to(i == n ? T : i / fps);
  EXPECT_EQ(sk->time(), T);
  double moved = 0.0;
  for (int b = 0; b < sk->rig().bone_count(); ++b) {
    EXPECT_NEAR(glm::length(vec(j["bones"][b]["end"]) - sk->bones()[b].end), 0.0, 1e-12);
    moved = std::max(moved, glm::length(sk->bones()[b].end - sk->rig().bone_rest_end[b]));
  }
  EXPECT_GT(moved, 0.1);  // the wave clip moves the body by more than 10 cm at 1.3 s
  for (int m = 0; m < sk->rig().muscle_count(); ++m) {
    EXPECT_NEAR(j["muscles"][m]["activation"].get<double>(), sk->state().activation[m], 1e-15);
    EXPECT_NEAR(j["muscles"][m]["contraction"].get<double>(), sk->state().command[m], 1e-15);
  }
  // Every tendon sits at its target, but the two bends of a joint that its cone holds back: those
  // lie on the cone's edge (docs/format.md, "Joints"). A bend that shares its joint sits at its
  // target's angle (the law of cosines), not at its length.
  const Rig& rig = sk->rig();
  std::vector<char> held(rig.tendon_count(), 0);
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    const int first = rig.bone_dof_start[rig.cone_bone[c]];
    const int t1 = rig.bone_dofs[first], t2 = rig.bone_dofs[first + 1];
    const double swing = std::hypot(sk->state().flexion[t1], sk->state().flexion[t2]);
    EXPECT_LE(swing, rig.cone_angle[c] + 1e-12);
    if (swing > rig.cone_angle[c] - 1e-12) {
      held[t1] = held[t2] = 1;
      EXPECT_NEAR(swing, rig.cone_angle[c], 1e-12);
    }
  }
  for (int t = 0; t < rig.tendon_count(); ++t) {
    if (held[t]) continue;
    const nlohmann::json& jt = j["tendons"][t];
    if (rig.tendon_kind[t] == DofKind::bend && rig.bone_dof_count[rig.tendon_end[t]] > 1) {
      const double a = rig.tendon_a[t], b = rig.tendon_b[t], d = jt["target"].get<double>();
      const double angle = std::acos(std::clamp((a * a + b * b - d * d) / (2 * a * b), -1.0, 1.0)) * kRadToDeg;
      EXPECT_NEAR(jt["angle"].get<double>(), angle, 1e-4) << rig.tendon_id[t];
      continue;
    }
    EXPECT_NEAR(jt["length"].get<double>(), jt["target"].get<double>(), 1e-9) << rig.tendon_id[t];
  }
}

// A step key exactly at T, and a looping clip at T = its duration: the last update must sample the
// clip at T itself, whatever the frame rate.
TEST(CliPose, LastUpdateSamplesTheClipAtT) {
  const std::string dir = ::testing::TempDir();
  const std::string step = dir + "/sinew_step.xml", loop = dir + "/sinew_loop.xml";
  std::FILE* f = std::fopen(step.c_str(), "w");
  std::fputs(R"(<animation name="s"><track muscle="biceps" interpolation="step">
    <key time="0" value="0"/><key time="1" value="1"/></track></animation>)", f);
  std::fclose(f);
  f = std::fopen(loop.c_str(), "w");
  std::fputs(R"(<animation name="l" loop="true"><track muscle="biceps">
    <key time="0" value="0.25"/><key time="0.7" value="1"/></track></animation>)", f);
  std::fclose(f);
  for (const char* fps : {"7", "10", "30", "60", "1000"}) {
    const nlohmann::json a = pose(kModels + "/arm.xml --animation " + step + " --time 1 --fps " + fps);
    EXPECT_EQ(a["muscles"][0]["contraction"].get<double>(), 1.0) << "fps " << fps;
    const nlohmann::json b = pose(kModels + "/arm.xml --animation " + loop + " --time 0.7 --fps " + fps);
    EXPECT_EQ(b["muscles"][0]["contraction"].get<double>(), 0.25) << "fps " << fps;  // wrapped to 0
  }
  std::remove(step.c_str());
  std::remove(loop.c_str());
}

TEST(CliPose, SetFlexesTheArmToItsLimit) {
  const nlohmann::json j = pose(kModels + "/arm.xml --set biceps=1");
  const auto rig = load_rig(kModels + "/arm.xml");
  ASSERT_TRUE(rig.ok());
  const double min_deg = rig.value()->tendon_min_angle[0] * kRadToDeg;
  EXPECT_NEAR(j["tendons"][0]["angle"].get<double>(), min_deg, 1e-9);
  EXPECT_NEAR(j["tendons"][0]["length"].get<double>(), rig.value()->tendon_min_length[0], 1e-9);
  EXPECT_EQ(j["muscles"][0]["contraction"].get<double>(), 1.0);
}

TEST(CliPose, BodyTransformFlags) {
  const std::string base = kModels + "/human.xml --set biceps_l=0.7";
  const nlohmann::json plain = pose(base);
  const nlohmann::json moved = pose(base + " --translate 1,2,3 --rotate 0,1,0,90 --scale 2");
  const Quat r = axis_angle(Vec3(0, 1, 0), kPi / 2);
  for (std::size_t b = 0; b < plain["bones"].size(); ++b) {
    const Vec3 expected = Vec3(1, 2, 3) + r * (2.0 * vec(plain["bones"][b]["end"]));
    EXPECT_NEAR(glm::length(vec(moved["bones"][b]["end"]) - expected), 0.0, 1e-12);
    EXPECT_NEAR(moved["bones"][b]["length"].get<double>(), 2 * plain["bones"][b]["length"].get<double>(), 1e-12);
  }
  for (std::size_t m = 0; m < plain["muscles"].size(); ++m) {
    EXPECT_NEAR(glm::length(vec(moved["muscles"][m]["radii"]) - 2.0 * vec(plain["muscles"][m]["radii"])), 0.0, 1e-12);
  }
  EXPECT_NEAR(moved["tendons"][0]["rest"].get<double>(), 2 * plain["tendons"][0]["rest"].get<double>(), 1e-12);
}

TEST(CliPose, ZeroStepsIsTheRestPose) {
  const nlohmann::json rest = pose(kModels + "/dog.xml --steps 0");
  const auto rig = load_rig(kModels + "/dog.xml");
  ASSERT_TRUE(rig.ok());
  for (int b = 0; b < rig.value()->bone_count(); ++b) {
    EXPECT_NEAR(glm::length(vec(rest["bones"][b]["end"]) - rig.value()->bone_rest_end[b]), 0.0, 1e-15);
  }
}

// The ball-jointed arm: each bone's rotation relative to its parent is the library's
// local_rotation() (a root's, the body rotation), and composing them from the root down rebuilds
// every bone's end from its start and rest vector; each tendon reports its kind, and a swing's
// or twist's length, target and angle are its turn in degrees.
TEST(CliPose, BallJointRotationsRebuildThePose) {
  const std::string sets = " --set deltoid=0.6 --set pectoralis=0.8 --set subscapularis=0.9 --set biceps=0.5"
                           " --set pronator=1 --set wrist_flexor=0.7 --set ulnar_deviator=0.4";
  const std::string body = " --translate 0.5,-1,2 --rotate 1,2,3,70 --scale 1.5";
  const nlohmann::json j = pose(kBallArm + sets + body);
  Result<Skeleton> sk = load_skeleton(kBallArm);
  ASSERT_TRUE(sk.ok());
  for (const char* m : {"deltoid=0.6", "pectoralis=0.8", "subscapularis=0.9", "biceps=0.5", "pronator=1",
                        "wrist_flexor=0.7", "ulnar_deviator=0.4"}) {
    const std::string s = m;
    ASSERT_TRUE(sk->contract(s.substr(0, s.find('=')), std::stod(s.substr(s.find('=') + 1))).ok());
  }
  const BodyTransform bt{Vec3(0.5, -1, 2), axis_angle(glm::normalize(Vec3(1, 2, 3)), 70 * kDegToRad), 1.5};
  ASSERT_TRUE(sk->set_body_transform(bt).ok());
  sk->update(1.0 / 60);
  const Rig& rig = sk->rig();
  ASSERT_EQ(j["bones"].size(), static_cast<std::size_t>(rig.bone_count()));
  std::vector<Quat> world(rig.bone_count());
  double turned = 0.0;
  for (int b = 0; b < rig.bone_count(); ++b) {
    const nlohmann::json& jb = j["bones"][b];
    const int p = rig.bone_parent[b];
    EXPECT_EQ(jb["parent"], p < 0 ? nlohmann::json(nullptr) : nlohmann::json(rig.bone_id[p]));
    const Quat q = quat(jb["rotation"]);
    EXPECT_NEAR(glm::length(glm::dvec4(q.w, q.x, q.y, q.z)), 1.0, 1e-12) << rig.bone_id[b];
    const Quat want = p < 0 ? bt.rotation * sk->state().rotation[b] : local_rotation(rig, sk->state(), b);
    EXPECT_LT(quat_distance(q, want), 1e-12) << rig.bone_id[b];
    world[b] = p < 0 ? q : world[p] * q;
    const Vec3 rebuilt = vec(jb["start"]) + world[b] * (1.5 * (rig.bone_rest_end[b] - rig.bone_rest_start[b]));
    EXPECT_LT(glm::length(rebuilt - vec(jb["end"])), 1e-12) << rig.bone_id[b];
    if (p >= 0) {
      EXPECT_LT(glm::length(vec(jb["start"]) - vec(j["bones"][p]["end"])), 1e-12) << rig.bone_id[b];
      turned = std::max(turned, 2 * std::acos(std::min(1.0, std::abs(q.w))));
    }
  }
  EXPECT_GT(turned, 0.5);  // the commands turn some joint by more than 30 degrees
  int swings = 0, twists = 0;
  for (int t = 0; t < rig.tendon_count(); ++t) {
    const nlohmann::json& jt = j["tendons"][t];
    const DofKind kind = rig.tendon_kind[t];
    EXPECT_EQ(jt["kind"], kind == DofKind::bend ? "bend" : kind == DofKind::swing ? "swing" : "twist");
    if (kind == DofKind::bend) {
      EXPECT_NEAR(jt["length"].get<double>(), 1.5 * tendon_length(rig, sk->state(), t), 1e-12);
      EXPECT_NEAR(jt["rest"].get<double>(), 1.5 * rig.tendon_rest_length[t], 1e-12);
      continue;
    }
    (kind == DofKind::swing ? swings : twists) += 1;
    const double turn = sk->state().flexion[t] * kRadToDeg;
    EXPECT_NE(turn, 0.0) << rig.tendon_id[t];
    EXPECT_NEAR(jt["length"].get<double>(), turn, 1e-12);
    EXPECT_NEAR(jt["angle"].get<double>(), turn, 1e-12);
    EXPECT_NEAR(jt["target"].get<double>(), sk->state().target[t] * kRadToDeg, 1e-12);
    EXPECT_EQ(jt["rest"].get<double>(), 0.0);
  }
  EXPECT_EQ(swings, 2);
  EXPECT_EQ(twists, 2);
}

// A twist alone turns its bone about its own rest direction: the bone's end stays, the child's
// moves, and the bone's rotation is that turn about that axis.
TEST(CliPose, TwistTurnsAboutTheBonesOwnAxis) {
  const nlohmann::json rest = pose(kBallArm + " --steps 0");
  const nlohmann::json j = pose(kBallArm + " --set pronator=1");
  const auto rig = load_rig(kBallArm);
  ASSERT_TRUE(rig.ok());
  const int forearm = rig.value()->bone_index.find("forearm");
  const int hand = rig.value()->bone_index.find("hand");
  const int t = rig.value()->tendon_index.find("pronation");
  const double turn = rig.value()->tendon_max_angle[t];  // full flexion of the twist: 80 degrees
  EXPECT_NEAR(j["tendons"][t]["angle"].get<double>(), turn * kRadToDeg, 1e-9);
  const Vec3 axis = glm::normalize(rig.value()->bone_rest_end[forearm] - rig.value()->bone_rest_start[forearm]);
  EXPECT_LT(quat_distance(quat(j["bones"][forearm]["rotation"]), axis_angle(axis, turn)), 1e-12);
  EXPECT_LT(glm::length(vec(j["bones"][forearm]["end"]) - vec(rest["bones"][forearm]["end"])), 1e-12);
  EXPECT_GT(glm::length(vec(j["bones"][hand]["end"]) - vec(rest["bones"][hand]["end"])), 0.01);
}

}  // namespace
}  // namespace sinew
