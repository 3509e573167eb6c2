// sinew export MODEL.xml ... -o OUT.gltf|OUT.glb|OUT.bvh: samples the pose or a clip and writes
// it for other tools (docs/export.md).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "posing.hpp"
#include "progress.hpp"
#include "render_scene.hpp"
#include "sinew/io/export.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/scene.hpp"
#include "work.hpp"

namespace sinew::cli {
namespace {

struct ExportArgs {
  PoseArgs pose;
  std::string output;
  std::string start, end;
  std::string character;  // scenes: the character exported, by id
  bool quiet = false;
};

enum class Format { gltf, glb, bvh };

Format format_of(const std::string& out) {
  std::string ext = std::filesystem::path(out).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".gltf") return Format::gltf;
  if (ext == ".glb") return Format::glb;
  if (ext == ".bvh") return Format::bvh;
  throw UsageError("-o '" + out + "': write a .gltf (glTF 2.0, buffer embedded), a .glb (binary glTF) or a .bvh");
}

Result<std::string> write_format(const Recording& rec, Format format) {
  return format == Format::bvh ? export_bvh(rec)
                               : export_gltf(rec, format == Format::glb ? GltfContainer::glb : GltfContainer::gltf);
}

// A physics scene: simulated as `sinew simulate` runs it (advance_scene, at the scene's own step
// rate), one character's bones and muscles sampled from --start to --end at --fps.
// A writer's errors are the input's (too many frames, a name BVH cannot hold: exit 2), but an
// internal one (a non-finite value the writer refused) exits 1, as the JSON writers' do.
[[noreturn]] void export_failed(const Diagnostics& errors) {
  const std::string& message = errors.front().message;
  if (message.rfind("internal error", 0) == 0) throw std::runtime_error(message);
  throw UsageError(message);
}

int run_export_scene(const ExportArgs& a, Format format) {
  const PoseArgs& pose = a.pose;
  reject_pose_options_for_scene(pose, "export MODEL.xml to use it");
  const bool range = pose.given("--start") || pose.given("--end");
  if (range && pose.given("--time")) throw UsageError("--time exports one frame; with --start and --end leave it out");
  const double fps = pose.given("--fps") ? number_arg("--fps", pose.fps, 0.0, 1e6, true) : 60.0;
  double start = pose.given("--start") ? number_arg("--start", a.start, 0.0, 3600.0) : 0.0;
  double end = -1.0;  // < 0: the scene's duration, known once it is read
  if (pose.given("--end")) {
    end = number_arg("--end", a.end, 0.0, 3600.0);
    if (end < start) throw UsageError("--end " + a.end + " comes before --start " + a.start + ": give T0 <= T1");
  }
  if (pose.given("--time")) start = end = number_arg("--time", pose.time, 0.0, 3600.0);
  const double cap = max_work(pose.cmd, pose.max_work);
  check_output_writable("-o", a.output);
  Result<std::unique_ptr<Scene>> loaded = load_scene(pose.model);
  if (!loaded) throw InputError(loaded.errors());
  Scene& scene = *loaded.value();
  World& w = scene.world;
  if (w.character_count() == 0) throw UsageError("scene '" + scene.name + "' has no character to export");
  int c = 0;
  if (pose.cmd->count("--character") > 0) {
    const auto& ids = scene.character_id;
    const auto it = std::find(ids.begin(), ids.end(), a.character);
    if (it == ids.end()) {
      std::vector<std::string> quoted;
      for (const std::string& id : ids) quoted.push_back("'" + id + "'");
      throw UsageError("--character '" + a.character + "': scene '" + scene.name + "' has no such character" +
                       did_you_mean(a.character, ids) + "; its characters are " + text::join(quoted));
    }
    c = static_cast<int>(it - ids.begin());
  }
  if (end < 0) end = std::max(start, scene.duration);
  const long long frames = frame_count(start, end, fps);
  check_scene_work(scene, end, cap, pose.given("--time") ? "lower --time" : "lower --end");
  Recording rec(w.skeleton(c).shared_rig(), fps);
  rec.clip = scene.name;
  Progress progress("step", scene_steps(scene, end), !a.quiet);
  for (long long i = 0; i < frames; ++i) {
    // Frame i at start + i / fps, as `sinew render SCENE.xml` samples, the last clamped to --end;
    // each shows the world after the step that reaches that time, as `sinew simulate --time`.
    const double t = std::min(end, start + static_cast<double>(i) / fps);
    run_scene_to(scene, t, pose.model, progress);
    rec.add(w.character_state(c), w.character_body(c), t);
  }
  progress.erase();
  Result<std::string> bytes = write_format(rec, format);
  if (!bytes) export_failed(bytes.errors());
  if (Status st = write_file(a.output, bytes.value()); !st) throw std::runtime_error(st.errors().front().message);
  std::printf("wrote %s: character '%s' of scene '%s', %s at %g fps, %s\n", a.output.c_str(),
              scene.character_id[c].c_str(), scene.name.c_str(), count(frames, "frame").c_str(), fps,
              count(w.skeleton(c).rig().bone_count(), "bone").c_str());
  return kExitOk;
}

int run_export(const ExportArgs& a) {
  const PoseArgs& pose = a.pose;
  if (a.output.empty()) throw UsageError("give the output file: -o OUT.gltf, OUT.glb or OUT.bvh");
  const Format format = format_of(a.output);
  if (is_scene_file(pose.model)) return run_export_scene(a, format);
  if (pose.cmd->count("--character") > 0) {
    throw UsageError("--character picks a character of a scene; '" + pose.model + "' is a skeleton, not a scene");
  }
  const bool animated = pose.given("--animation");
  const bool range = pose.given("--start") || pose.given("--end");
  if (range && !animated) throw UsageError("--start and --end play a clip: give --animation CLIP.xml too");
  if (range && pose.given("--time")) throw UsageError("--time exports one frame; with --start and --end leave it out");
  if (!animated && pose.given("--fps")) throw UsageError("--fps samples a clip: give --animation CLIP.xml too");
  double fps = 60.0;
  if (pose.given("--fps")) fps = number_arg("--fps", pose.fps, 0.0, 1e6, true);
  // Argument checks that need no file come first, and the output's folder must take a file.
  double start = 0.0, end = -1.0;  // end < 0: the clip's duration, known once it is read
  if (pose.given("--start")) start = number_arg("--start", a.start, 0.0, 1e9);
  if (pose.given("--end")) {
    end = number_arg("--end", a.end, 0.0, 1e9);
    if (end < start) throw UsageError("--end " + a.end + " comes before --start " + a.start + ": give T0 <= T1");
  }
  if (pose.given("--time")) start = end = number_arg("--time", pose.time, 0.0, 1e9);
  if (end >= 0) (void)frame_count(start, end, fps);
  check_output_writable("-o", a.output);

  std::optional<std::string> first_time;
  if (animated) {
    // --time stands for the first frame's time when posed_skeleton() runs up to it.
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", start);
    first_time = text;
  }
  // The frames after the first, once the clip (and so a defaulted --end) is known.
  const auto later = [&](const Clip* clip) {
    if (clip == nullptr) return 0LL;
    if (end < 0) end = std::max(start, clip->duration);
    return frame_count(start, end, fps) - 1;
  };
  Skeleton sk = posed_skeleton(pose, first_time, later);
  const long long frames = animated ? frame_count(start, end, fps) : 1;
  Recording rec(sk.shared_rig(), fps);
  if (sk.clip() != nullptr) rec.clip = sk.clip()->name;
  rec.add(sk);
  for (long long i = 1; i < frames; ++i) {
    // Frame i at start + i / fps, as `sinew render` samples, the last clamped to --end.
    sk.advance_to(std::min(end, start + static_cast<double>(i) / fps));
    rec.add(sk);
  }
  Result<std::string> bytes = write_format(rec, format);
  if (!bytes) export_failed(bytes.errors());
  if (Status st = write_file(a.output, bytes.value()); !st) throw std::runtime_error(st.errors().front().message);
  std::printf("wrote %s: %s at %g fps, %s\n", a.output.c_str(), count(frames, "frame").c_str(), fps,
              count(sk.rig().bone_count(), "bone").c_str());
  return kExitOk;
}

}  // namespace

Runner add_export(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Pose a skeleton as `sinew pose` does, or sample a clip from --start to --end at --fps, and "
      "write it for other tools: glTF 2.0 (.gltf with the buffer embedded, or .glb) with a node per "
      "bone, a scaled sphere per muscle and an animation; or BVH (.bvh) motion capture. The body "
      "transform options apply. Given a physics scene (SCENE.xml) instead, simulates it as `sinew "
      "simulate` does and exports one of its characters (--character, default the first) from "
      "--start to --end (default 0 to the scene's duration). See docs/export.md.");
  add_pose_options(cmd, a->pose);
  cmd->get_option("model")->description("Skeleton XML file, or a physics scene XML file (<scene>)");
  // The shared options read a little differently here: a clip is sampled over a range.
  cmd->get_option("--animation")->description("Animation clip XML file to sample from --start to --end");
  cmd->get_option("--time")->description("Export the one frame at this play time, in [0, 1e9] seconds (a scene: [0, 3600]), "
                                     "instead of a range");
  cmd->get_option("--fps")->description("Frames per second, in (0, 1e6] (default 60): a clip also updates at "
                                    "this rate, a scene keeps its own physics rate");
  cmd->add_option("-o,--output", a->output, "Output: OUT.gltf, OUT.glb or OUT.bvh (written atomically)")
      ->type_name("OUT")
      ->required();
  cmd->add_option("--start", a->start, "First frame's play time in seconds (default 0), with --animation or a scene")->type_name("T0");
  cmd->add_option("--end", a->end, "Last frame's play time in seconds (default the clip's or scene's duration); frames "
                                   "come at --fps (default 60)")
      ->type_name("T1");
  cmd->add_option("--character", a->character, "Scenes: id of the character to export (default the first)")
      ->type_name("ID");
  cmd->add_flag("-q,--quiet", a->quiet, "Show no progress bar while a scene runs (one shows only when stderr is a terminal)");
  cmd->footer("At most 100000 frames, and work up to the cap of --max-work (docs/format.md, \"Work caps\"): "
              "more is refused before it starts. "
              "With --animation, --time T exports the one frame at T. Without a clip, one frame of "
              "the pose --set, --steps and --dt give. A scene runs at its own physics rate; --fps only samples "
              "it, and each frame shows the world as `sinew simulate --time` at that time. Scenes "
              "export their characters' skeletons, not their colliders or projectiles.");
  return [a] { return run_export(*a); };
}

}  // namespace sinew::cli
