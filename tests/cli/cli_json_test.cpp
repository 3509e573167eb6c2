// `sinew pose` prints what the library computes: its JSON is compared with the same update loop
// run in-process, and with closed forms.
#include <sys/wait.h>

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

using test::CliRun;

CliRun run(const std::string& args) { return test::run_sinew(args); }

nlohmann::json pose(const std::string& args) {
  const CliRun r = run("pose " + args);
  EXPECT_EQ(r.status, 0) << args;
  return nlohmann::json::parse(r.out);
}

Vec3 vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

TEST(CliPose, SchemaInDocumentOrder) {
  const CliRun r = run("pose " + kModels + "/arm.xml");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"skeleton", "bones", "tendons", "muscles"}));
  std::vector<std::string> bone_keys;
  for (const auto& [k, v] : j["bones"][0].items()) bone_keys.push_back(k);
  EXPECT_EQ(bone_keys, (std::vector<std::string>{"id", "start", "end", "length"}));
  const auto rig = load_rig(kModels + "/arm.xml");
  ASSERT_TRUE(rig.ok());
  ASSERT_EQ(j["bones"].size(), static_cast<std::size_t>(rig.value()->bone_count()));
  for (int b = 0; b < rig.value()->bone_count(); ++b) EXPECT_EQ(j["bones"][b]["id"], rig.value()->bone_id[b]);
  for (const char* k : {"id", "start", "end", "length"}) EXPECT_TRUE(j["bones"][0].contains(k)) << k;
  for (const char* k : {"id", "length", "target", "rest", "angle"}) EXPECT_TRUE(j["tendons"][0].contains(k)) << k;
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
  for (int t = 0; t < sk->rig().tendon_count(); ++t) {
    EXPECT_NEAR(j["tendons"][t]["length"].get<double>(), j["tendons"][t]["target"].get<double>(), 1e-9);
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

}  // namespace
}  // namespace sinew
