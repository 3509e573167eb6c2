// `sinew simulate` prints what the library computes: its JSON and hash are compared with the
// same scene run in-process.
#include <sys/wait.h>

#include <cinttypes>
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sinew/io/scene.hpp"

#include "cli_run.hpp"

namespace sinew {
namespace {

const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";

using test::CliRun;

CliRun run(const std::string& args) { return test::run_sinew(args); }

std::unique_ptr<Scene> in_process(const std::string& name, double t,
                                  std::optional<Solver> solver = std::nullopt) {
  Result<std::unique_ptr<Scene>> s = load_scene(kScenes + name, 0.0, solver);
  EXPECT_TRUE(s);
  if (!s) return nullptr;
  EXPECT_TRUE(advance_scene(*s.value(), t).ok());
  return std::move(s.value());
}

TEST(CliSimulate, JsonHoldsTheLibrarysState) {
  const CliRun r = run("simulate " + kScenes + "projectile_light.xml --time 0.5");
  ASSERT_EQ(r.status, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto s = in_process("projectile_light.xml", 0.5);
  ASSERT_TRUE(s);
  EXPECT_EQ(j["scene"], "projectile_light");
  EXPECT_DOUBLE_EQ(j["time"].get<double>(), s->world.time());
  ASSERT_EQ(j["characters"].size(), 1u);
  const nlohmann::json& c = j["characters"][0];
  EXPECT_EQ(c["id"], "target");
  EXPECT_EQ(c["mode"], "physics");
  const Rig& rig = s->world.skeleton(0).rig();
  ASSERT_EQ(c["bones"].size(), static_cast<std::size_t>(rig.bone_count()));
  for (int b = 0; b < rig.bone_count(); ++b) {
    const nlohmann::json& jb = c["bones"][b];
    EXPECT_EQ(jb["id"], rig.bone_id[b]);
    for (int k = 0; k < 3; ++k) {  // printed with round-trip precision: exact
      EXPECT_EQ(jb["start"][k].get<double>(), s->world.bones(0)[b].start[k]);
      EXPECT_EQ(jb["end"][k].get<double>(), s->world.bones(0)[b].end[k]);
    }
  }
  EXPECT_EQ(c["tendons"].size(), static_cast<std::size_t>(rig.tendon_count()));
  EXPECT_EQ(c["muscles"].size(), static_cast<std::size_t>(rig.muscle_count()));
  ASSERT_EQ(j["projectiles"].size(), 1u);
  EXPECT_EQ(j["projectiles"][0]["id"], "ball");
  EXPECT_EQ(j["projectiles"][0]["position"][0].get<double>(), s->world.projectile(0).position.x);
}

TEST(CliSimulate, HashIsTheLibrarysAndTheSameOnEveryRun) {
  const CliRun a = run("simulate " + kScenes + "wall.xml --time 0.75 --hash");
  const CliRun b = run("simulate " + kScenes + "wall.xml --time 0.75 --hash");
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);  // two processes, the same bits
  const auto s = in_process("wall.xml", 0.75);
  ASSERT_TRUE(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016" PRIx64 "\n", s->world.state_hash());
  EXPECT_EQ(a.out, buf);
  // A different run is a different hash.
  EXPECT_NE(run("simulate " + kScenes + "wall.xml --time 0.75 --fps 480 --hash").out, a.out);
}

TEST(CliSimulate, SolverChoosesTheLibrarysSolver) {
  const CliRun a = run("simulate " + kScenes + "wall.xml --time 0.75 --solver articulated --hash");
  const CliRun b = run("simulate " + kScenes + "wall.xml --time 0.75 --solver articulated --hash");
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  const auto s = in_process("wall.xml", 0.75, Solver::articulated);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->world.settings().solver, Solver::articulated);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016" PRIx64 "\n", s->world.state_hash());
  EXPECT_EQ(a.out, buf);
  // The scene's own solver (xpbd) is another run, and a solver that does not exist a usage error.
  EXPECT_NE(run("simulate " + kScenes + "wall.xml --time 0.75 --solver xpbd --hash").out, a.out);
  EXPECT_EQ(run("simulate " + kScenes + "wall.xml --solver featherstone").status, 2);
}

}  // namespace
}  // namespace sinew
