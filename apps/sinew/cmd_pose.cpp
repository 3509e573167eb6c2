// sinew pose MODEL.xml ...: runs the update loop and prints the pose as JSON.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "sinew/skeleton.hpp"
#include "sinew/text.hpp"
#include "sinew/xml.hpp"

namespace sinew::cli {
namespace {

// Updates times the rig's elements (bones, tendons, muscles, clip tracks): a few seconds on one
// core of the development machine. More is refused rather than left to look hung.
constexpr double kMaxWork = 2e8;

struct PoseArgs {
  std::string model;
  std::vector<std::string> sets;
  std::string animation;
  std::string time, fps, translate, rotate, scale, steps, dt;
  CLI::App* cmd = nullptr;

  bool given(const char* option) const { return cmd->count(option) > 0; }
};

nlohmann::ordered_json vec(const Vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json pose_json(const Skeleton& sk) {
  const Rig& rig = sk.rig();
  const double s = sk.body_transform().scale;
  nlohmann::ordered_json out;
  out["skeleton"] = rig.name;
  nlohmann::ordered_json& bones = out["bones"] = nlohmann::ordered_json::array();
  for (int b = 0; b < rig.bone_count(); ++b) {
    const BoneSegment& seg = sk.bones()[b];
    bones.push_back({{"id", rig.bone_id[b]},
                     {"start", vec(seg.start)},
                     {"end", vec(seg.end)},
                     {"length", s * rig.bone_length[b]}});
  }
  nlohmann::ordered_json& tendons = out["tendons"] = nlohmann::ordered_json::array();
  for (int t = 0; t < rig.tendon_count(); ++t) {
    tendons.push_back({{"id", rig.tendon_id[t]},
                       {"length", s * sk.tendon_length(t)},
                       {"target", s * sk.state().target[t]},
                       {"rest", s * rig.tendon_rest_length[t]},
                       {"angle", sk.joint_angle(t) * kRadToDeg}});
  }
  nlohmann::ordered_json& muscles = out["muscles"] = nlohmann::ordered_json::array();
  for (int m = 0; m < rig.muscle_count(); ++m) {
    const Ellipsoid& e = sk.muscles()[m];
    muscles.push_back({{"id", rig.muscle_id[m]},
                       {"bone", rig.bone_id[rig.muscle_bone[m]]},
                       {"contraction", sk.state().command[m]},
                       {"activation", sk.state().activation[m]},
                       {"center", vec(e.center)},
                       {"rotation", {e.rotation.w, e.rotation.x, e.rotation.y, e.rotation.z}},
                       {"radii", vec(e.radii)}});
  }
  return out;
}

// Prints an object whose members are scalars or arrays of objects, one array element a line:
// valid JSON that stays readable for skeletons with many bones.
std::string json_table(const nlohmann::ordered_json& j) {
  // Text is valid UTF-8 by the readers' checks; replace rather than throw should one slip by.
  auto dump = [](const nlohmann::ordered_json& v) {
    return v.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  };
  std::ostringstream os;
  os << "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    os << (first ? "" : ",") << "\n " << dump(key) << ": ";
    first = false;
    if (!value.is_array() || value.empty()) {
      os << dump(value);
      continue;
    }
    os << "[";
    for (std::size_t i = 0; i < value.size(); ++i) os << (i ? ",\n  " : "\n  ") << dump(value[i]);
    os << "\n ]";
  }
  os << "\n}\n";
  return os.str();
}

BodyTransform body_from(const PoseArgs& a) {
  BodyTransform body;
  if (a.given("--translate")) {
    const std::optional<Vec3> t = text::parse_vec3(a.translate);
    if (!t) throw UsageError("--translate '" + a.translate + "' is not three finite numbers X,Y,Z");
    body.translation = *t;
  }
  if (a.given("--rotate")) {
    double r[4];
    if (!text::parse_numbers(a.rotate, r)) {
      throw UsageError("--rotate '" + a.rotate + "' is not four finite numbers X,Y,Z,DEGREES");
    }
    const std::optional<Vec3> axis = safe_normalize(Vec3(r[0], r[1], r[2]));
    if (!axis) throw UsageError("--rotate axis must not be zero");
    if (!(std::abs(r[3]) <= 1e6)) throw UsageError("--rotate angle must lie in [-1e6, 1e6] degrees");
    body.rotation = axis_angle(*axis, r[3] * kDegToRad);
  }
  if (a.given("--scale")) body.scale = number_arg("--scale", a.scale, 0.0, 1e12, true);
  return body;
}

int run_pose(const PoseArgs& a) {
  // Arguments first, so that a bad one fails before any file is read.
  const bool animated = a.given("--animation");
  if (!animated && (a.given("--time") || a.given("--fps"))) {
    throw UsageError("--time and --fps play a clip: give --animation CLIP.xml too");
  }
  if (animated && (a.given("--steps") || a.given("--dt"))) {
    throw UsageError("--steps and --dt apply without a clip; with --animation use --time and --fps");
  }
  if (animated && !a.given("--time")) throw UsageError("--animation needs --time T (seconds)");
  const BodyTransform body = body_from(a);
  long long updates = 1;
  double dt = 1.0 / 60.0, fps = 60.0, end_time = 0.0;
  if (animated) {
    end_time = number_arg("--time", a.time, 0.0, 1e9);
    if (a.given("--fps")) fps = number_arg("--fps", a.fps, 0.0, 1e6, true);
    updates = static_cast<long long>(std::max(1.0, std::ceil(std::min(end_time * fps, 1e15) - 1e-9)));
  } else {
    if (a.given("--steps")) {
      const double n = number_arg("--steps", a.steps, 0.0, 1e15);
      if (n != std::floor(n)) throw UsageError("--steps '" + a.steps + "' is not a whole number");
      updates = static_cast<long long>(n);
    }
    if (a.given("--dt")) dt = number_arg("--dt", a.dt, 0.0, 1e6);
  }
  std::vector<std::pair<std::string, double>> sets;
  for (const std::string& s : a.sets) {
    const std::size_t eq = s.rfind('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set '" + s + "' must be MUSCLE=C");
    sets.emplace_back(s.substr(0, eq), number_arg("--set " + s.substr(0, eq), s.substr(eq + 1), 0.0, 1.0));
  }

  Skeleton sk(load_rig_or_throw(a.model));
  const Rig& rig = sk.rig();
  std::shared_ptr<const Clip> clip;
  if (animated) {
    Result<std::shared_ptr<const Clip>> loaded = load_clip(a.animation, rig);
    if (!loaded) throw InputError(loaded.errors());
    clip = loaded.value();
  }
  const int elements = 1 + rig.bone_count() + rig.tendon_count() + rig.muscle_count() +
                       (clip ? clip->track_count() : 0);
  if (static_cast<double>(updates) * elements > kMaxWork) {
    throw UsageError("that is " + std::to_string(updates) + " updates of a rig of " +
                     std::to_string(elements) + " elements (bones, tendons, muscles, tracks), more "
                     "than 2e8 element updates; lower " + (animated ? "--time or --fps" : "--steps"));
  }
  if (clip) {
    if (Status st = sk.play(clip); !st) throw UsageError(st.errors().front().message);
  }
  for (const auto& [id, c] : sets) {
    if (Status st = sk.contract(id, c); !st) throw UsageError("--set: " + st.errors().front().message);
  }
  if (Status st = sk.set_body_transform(body); !st) throw UsageError(st.errors().front().message);
  if (animated) {
    // A viewer's loop at fps: update i lands on i / fps; the last lands on --time exactly.
    for (long long i = 1; i <= updates; ++i) {
      sk.advance_to(i == updates ? end_time : std::min(end_time, static_cast<double>(i) / fps));
    }
  } else {
    for (long long i = 0; i < updates; ++i) sk.update(dt);
  }
  // Built whole before any of it is written, so a failure leaves no half-written JSON.
  const std::string json = json_table(pose_json(sk));
  std::cout << json;
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("cannot write the pose to standard output");
  return kExitOk;
}

}  // namespace

Runner add_pose(CLI::App& app) {
  auto a = std::make_shared<PoseArgs>();
  CLI::App* cmd = a->cmd = app.add_subcommand(
      "pose",
      "Run the update loop and print the pose as JSON (world space; lengths in world units, "
      "angles in degrees). With --animation the clip plays from 0 to --time at --fps updates a "
      "second and the last update samples the clip at --time; otherwise --steps updates of --dt "
      "seconds run.");
  cmd->add_option("model", a->model, "Skeleton XML file")->required()->type_name("MODEL.xml");
  cmd->add_option("--set", a->sets, "Contraction command C in [0, 1] for a muscle; overrides the "
                                    "clip for that muscle (repeatable)")
      ->type_name("MUSCLE=C");
  cmd->add_option("--animation", a->animation, "Animation clip XML file to play; needs --time")
      ->type_name("CLIP.xml");
  cmd->add_option("--time", a->time, "Play time in seconds, in [0, 1e9], at which to print the pose")
      ->type_name("T");
  cmd->add_option("--fps", a->fps, "Updates per second while playing a clip, in (0, 1e6] (default 60)")
      ->type_name("F");
  cmd->add_option("--translate", a->translate, "Body translation (world units)")->type_name("X,Y,Z");
  cmd->add_option("--rotate", a->rotate, "Body rotation: axis and angle in degrees")->type_name("X,Y,Z,DEG");
  cmd->add_option("--scale", a->scale, "Uniform body scale, in (0, 1e12]")->type_name("S");
  cmd->add_option("--steps", a->steps, "Updates to run without a clip (default 1)")->type_name("N");
  cmd->add_option("--dt", a->dt, "Seconds per update without a clip, in [0, 1e6] (default 1/60)")
      ->type_name("S");
  cmd->footer("At most 2e8 element updates (updates times the rig's bones, tendons, muscles and "
              "clip tracks) are run; more is refused.");
  return [a] { return run_pose(*a); };
}

}  // namespace sinew::cli
