// sinew simulate SCENE.xml: runs a physics scene and prints its final state as JSON, or a hash.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "json_out.hpp"
#include "sinew/io/scene.hpp"
#include "sinew/io/text.hpp"
#include "work.hpp"

namespace sinew::cli {
namespace {

struct SimulateArgs {
  std::string scene, time, fps, solver, max_work;
  bool hash = false;
  bool quiet = false;
  CLI::App* cmd = nullptr;
};

nlohmann::ordered_json vec(const Vec3& v) { return {v.x, v.y, v.z}; }
nlohmann::ordered_json quat(const Quat& q) { return {q.w, q.x, q.y, q.z}; }

// One character in the schema of `sinew pose` (world space), plus its physics state.
nlohmann::ordered_json character_json(const Scene& scene, int c) {
  const World& w = scene.world;
  const Rig& rig = w.skeleton(c).rig();
  const State& st = w.character_state(c);
  const BodyTransform body = w.character_body(c);
  const double s = body.scale;
  nlohmann::ordered_json out;
  out["id"] = scene.character_id[c];
  out["skeleton"] = rig.name;
  out["mode"] = w.mode(c) == Mode::physics ? "physics" : "kinematic";
  out["tone"] = w.tone(c);
  out["asleep"] = w.asleep(c);
  nlohmann::ordered_json& bones = out["bones"] = nlohmann::ordered_json::array();
  for (int b = 0; b < rig.bone_count(); ++b) {
    const BoneSegment& seg = w.bones(c)[b];
    const int p = rig.bone_parent[b];
    bones.push_back({{"id", rig.bone_id[b]},
                     {"parent", p < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(rig.bone_id[p])},
                     {"start", vec(seg.start)},
                     {"end", vec(seg.end)},
                     {"length", s * rig.bone_length[b]},
                     {"rotation", quat_json(json_bone_rotation(rig, st, body, b))},
                     {"radius", w.bone_radius(c, b)},
                     {"velocity", vec(w.bone_velocity(c, b))}});
  }
  nlohmann::ordered_json& tendons = out["tendons"] = nlohmann::ordered_json::array();
  for (int t = 0; t < rig.tendon_count(); ++t) tendons.push_back(tendon_json(rig, st, s, t));
  nlohmann::ordered_json& muscles = out["muscles"] = nlohmann::ordered_json::array();
  for (int m = 0; m < rig.muscle_count(); ++m) {
    const Ellipsoid e = muscle_ellipsoid(rig, st, body, m);
    muscles.push_back({{"id", rig.muscle_id[m]},
                       {"bone", rig.bone_id[rig.muscle_bone[m]]},
                       {"contraction", st.command[m]},
                       {"activation", st.activation[m]},
                       {"center", vec(e.center)},
                       {"rotation", quat(e.rotation)},
                       {"radii", vec(e.radii)}});
  }
  return out;
}

nlohmann::ordered_json scene_json(const Scene& scene) {
  const World& w = scene.world;
  nlohmann::ordered_json out;
  out["scene"] = scene.name;
  out["time"] = w.time();
  out["characters"] = nlohmann::ordered_json::array();
  for (int c = 0; c < w.character_count(); ++c) out["characters"].push_back(character_json(scene, c));
  out["projectiles"] = nlohmann::ordered_json::array();
  for (int p = 0; p < w.projectile_count(); ++p) {
    const World::ProjectileView v = w.projectile(p);
    nlohmann::ordered_json j = {{"id", scene.projectile_id[p]},
                                {"shape", v.kind == BodyDef::Kind::sphere ? "sphere" : "box"}};
    if (v.kind == BodyDef::Kind::sphere) {
      j["radius"] = v.radius;
    } else {
      j["half"] = vec(v.half);
    }
    j["mass"] = v.mass;
    j["position"] = vec(v.position);
    j["rotation"] = quat(v.rotation);
    j["velocity"] = vec(v.velocity);
    j["angular_velocity"] = vec(v.angular_velocity * kRadToDeg);
    out["projectiles"].push_back(std::move(j));
  }
  return out;
}

int run_simulate(const SimulateArgs& a) {
  // Arguments first, so that a bad one costs no simulation.
  const double fps = a.cmd->count("--fps") > 0 ? number_arg("--fps", a.fps, 1.0, 1e5) : 0.0;
  const bool timed = a.cmd->count("--time") > 0;
  const double given = timed ? number_arg("--time", a.time, 0.0, 3600.0) : 0.0;
  std::optional<Solver> solver;
  if (a.solver == "xpbd") solver = Solver::xpbd;
  if (a.solver == "articulated") solver = Solver::articulated;
  if (!a.solver.empty() && !solver) {
    throw UsageError("--solver must be xpbd or articulated, not '" + a.solver + "'");
  }
  const double cap = max_work(a.cmd, a.max_work);
  Result<std::unique_ptr<Scene>> loaded = load_scene(a.scene, fps, solver);
  if (!loaded) throw InputError(loaded.errors());
  Scene& scene = *loaded.value();
  const double t = timed ? given : scene.duration;
  check_scene_work(scene, t, cap, timed ? "lower --time or --fps" : "give a shorter --time, or lower --fps");
  {
    Progress progress("step", scene_steps(scene, t), !a.quiet);
    run_scene_to(scene, t, a.scene, progress);
  }
  std::string text;
  if (a.hash) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016" PRIx64 "\n", scene.world.state_hash());
    text = buf;
  } else {
    // Built whole before any of it is written, so a failure leaves no half-written JSON.
    const nlohmann::ordered_json state = scene_json(scene);
    require_finite(state, "the scene's state");
    text = state.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  }
  std::cout << text;
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("cannot write the state to standard output");
  return kExitOk;
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run a physics scene (docs/format.md, scene files) and print its final state as JSON: each "
      "character in the schema of 'sinew pose' (world space, degrees) with its mode, tone and bone "
      "radii and velocities, then each projectile. --hash prints instead a 64-bit FNV-1a hash of "
      "the whole dynamic state (positions, rotations, velocities, tones and the step count, as "
      "raw doubles), equal across runs of the same scene on the same build.");
  a->cmd = cmd;
  cmd->add_option("SCENE", a->scene, "Scene file (XML)")->required();
  cmd->add_option("--time", a->time, "Simulated seconds, in [0, 3600]; default: the scene's duration")
      ->type_name("T");
  cmd->add_option("--fps", a->fps, "Physics steps a second, in [1, 100000]; default: the scene's rate")
      ->type_name("F");
  cmd->add_option("--solver", a->solver,
                  "Character solver, articulated or xpbd (docs/physics.md says which to pick); default: "
                  "the scene's, else articulated")
      ->type_name("S");
  cmd->add_flag("--hash", a->hash, "Print a hash of the final state instead of the JSON");
  add_max_work_option(cmd, a->max_work);
  cmd->add_flag("-q,--quiet", a->quiet, "Show no progress bar (one shows only when stderr is a terminal)");
  cmd->footer("Work is refused over the cap of --max-work (default 2e8 units): for a scene, steps x substeps "
              "x iterations x bodies (docs/format.md, \"Work caps\").");
  return [a] { return run_simulate(*a); };
}

}  // namespace sinew::cli
