// The options that pose a skeleton (muscle commands, a clip and a time, the body transform) and
// the update loop that applies them: shared by `sinew pose` and `sinew render`.
#include "posing.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "sinew/core/limits.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"
#include "work.hpp"

namespace sinew::cli {
namespace {

// What one update of a skeleton costs, in units of work: 1 + its bones, tendons, muscles and
// clip tracks.
long long elements_of(const Rig& rig, const Clip* clip) {
  return 1LL + rig.bone_count() + rig.tendon_count() + rig.muscle_count() + (clip ? clip->track_count() : 0);
}

void check_updates(long long updates, long long elements, double cap, const std::string& lower) {
  check_work(static_cast<double>(updates) * static_cast<double>(elements), cap,
             std::to_string(updates) + " updates x " + std::to_string(elements) +
                 " elements: 1 + bones, tendons, muscles and clip tracks",
             lower);
}

}  // namespace

void add_pose_options(CLI::App* cmd, PoseArgs& a, bool model_optional) {
  a.cmd = cmd;
  CLI::Option* model = cmd->add_option(
      "model", a.model,
      model_optional ? "Skeleton XML file (default: the bundled human, waving at 1.25 s)" : "Skeleton XML file");
  model->type_name("MODEL.xml");
  if (!model_optional) model->required();
  cmd->add_option("--set", a.sets, "Contraction command C in [0, 1] for a muscle; overrides the "
                                    "clip for that muscle (repeatable)")
      ->type_name("MUSCLE=C");
  cmd->add_option("--animation", a.animation, "Animation clip XML file to play; needs --time")
      ->type_name("CLIP.xml");
  cmd->add_option("--time", a.time, "Play time in seconds, in [0, 1e9], of the pose")
      ->type_name("T");
  cmd->add_option("--fps", a.fps, "Updates per second while playing a clip, in (0, 1e6] (default 60)")
      ->type_name("F");
  cmd->add_option("--translate", a.translate, "Body translation (world units)")->type_name("X,Y,Z");
  cmd->add_option("--rotate", a.rotate, "Body rotation: axis and angle in degrees")->type_name("X,Y,Z,DEG");
  cmd->add_option("--scale", a.scale, "Uniform body scale, in [0.001, 1000]")->type_name("S");
  cmd->add_option("--steps", a.steps, "Updates to run without a clip (default 1)")->type_name("N");
  cmd->add_option("--dt", a.dt, "Seconds per update without a clip, in [0, 1e6] (default 1/60)")
      ->type_name("S");
  add_max_work_option(cmd, a.max_work);
  cmd->footer("Work over the cap of --max-work (default 2e8 units; docs/format.md, \"Work caps\") is refused "
              "before it starts: a skeleton's is its updates x (1 + bones + tendons + muscles + clip tracks), a "
              "scene's its steps x substeps x iterations x bodies.");
}

void reject_pose_options_for_scene(const PoseArgs& a, const std::string& how) {
  for (const char* o : {"--set", "--animation", "--translate", "--rotate", "--scale", "--steps", "--dt"}) {
    if (a.cmd->count(o) > 0) {
      throw UsageError(std::string(o) + " poses a skeleton; a scene file sets its own characters" +
                       (how.empty() ? "" : " (" + how + ")"));
    }
  }
}

void use_bundled_defaults(PoseArgs& a, bool one_frame) {
  if (!a.model.empty()) return;
  a.model = bundled_model("human.xml");
  if (a.given("--animation") || !a.sets.empty()) return;
  a.animation = bundled_model("clips/wave.xml");
  a.defaulted.push_back("--animation");
  if (one_frame && !a.given("--time")) {
    a.time = "1.25";  // the arm high, biceps contracted: docs/images/human-wave.png
    a.defaulted.push_back("--time");
  }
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
    if (!(std::abs(r[3]) <= limits::kMaxAngle)) throw UsageError("--rotate angle must lie in [-1e6, 1e6] degrees");
    body.rotation = axis_angle(*axis, r[3] * kDegToRad);
  }
  if (a.given("--scale")) body.scale = number_arg("--scale", a.scale, limits::kScale.lo, limits::kScale.hi);
  return body;
}

Skeleton posed_skeleton(const PoseArgs& a, const std::optional<std::string>& time, const LaterUpdates& later) {
  const bool has_time = time.has_value() || a.given("--time");
  const std::string& time_text = time ? *time : a.time;
  // Arguments first, so that a bad one fails before any file is read.
  const bool animated = a.given("--animation");
  if (!animated && (has_time || a.given("--fps"))) {
    throw UsageError("--time and --fps play a clip: give --animation CLIP.xml too");
  }
  if (animated && (a.given("--steps") || a.given("--dt"))) {
    throw UsageError("--steps and --dt apply without a clip; with --animation use --time and --fps");
  }
  if (animated && !has_time) throw UsageError("--animation needs --time T (seconds)");
  const BodyTransform body = body_from(a);
  const double cap = max_work(a.cmd, a.max_work);
  long long updates = 1;
  double dt = 1.0 / 60.0, fps = 60.0, end_time = 0.0;
  if (animated) {
    end_time = number_arg("--time", time_text, 0.0, 1e9);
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
  const long long later_updates = later ? later(clip.get()) : 0;
  check_updates(updates + later_updates, elements_of(rig, clip.get()), cap,
                later_updates > 0 ? "lower --start, --end or --fps" : animated ? "lower --time or --fps" : "lower --steps");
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
  return sk;
}

}  // namespace sinew::cli
