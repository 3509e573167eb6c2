// sinew export MODEL.xml ... -o OUT.gltf|OUT.glb|OUT.bvh: samples the pose or a clip and writes
// it for other tools (docs/export.md).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>  // getpid

#include "posing.hpp"
#include "sinew/export.hpp"

namespace sinew::cli {
namespace {

constexpr double kMaxFrames = 100000;

struct ExportArgs {
  PoseArgs pose;
  std::string output;
  std::string start, end;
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

// The temporary file beside path that an export is written to before it is renamed.
std::string temp_name(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
}

// Writes to a temporary file beside path, then renames it: a failed export leaves no partial file.
void write_atomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = temp_name(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int err = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err != 0 ? err : EIO));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + ec.message());
  }
}

int run_export(const ExportArgs& a) {
  const PoseArgs& pose = a.pose;
  if (a.output.empty()) throw UsageError("give the output file: -o OUT.gltf, OUT.glb or OUT.bvh");
  const Format format = format_of(a.output);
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
  if (end >= 0 && std::floor((end - start) * fps + 1e-9) + 1 > kMaxFrames) {
    throw UsageError("that is more than 100000 frames; lower --fps or shorten --start..--end");
  }
  const std::filesystem::path out(a.output);
  const std::filesystem::path dir = out.parent_path().empty() ? "." : out.parent_path();
  if (!std::filesystem::is_directory(dir)) {
    throw UsageError("-o '" + a.output + "': the folder '" + dir.string() + "' does not exist");
  }
  if (std::filesystem::is_directory(out)) throw UsageError("-o '" + a.output + "' is a folder; name a file in it");
  // Try the temporary file now, so an unwritable place fails before any work.
  const std::string tmp = temp_name(a.output);
  if (std::FILE* probe = std::fopen(tmp.c_str(), "wb")) {
    std::fclose(probe);
    std::remove(tmp.c_str());
  } else {
    throw UsageError("-o '" + a.output + "': cannot write in '" + dir.string() + "': " + std::strerror(errno));
  }

  std::optional<std::string> first_time;
  if (animated) {
    // --time stands for the first frame's time when posed_skeleton() runs up to it.
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", start);
    first_time = text;
  }
  Skeleton sk = posed_skeleton(pose, first_time);
  if (animated && end < 0) end = std::max(start, sk.clip()->duration);
  long long frames = 1;
  if (animated) {
    const double n = std::floor((end - start) * fps + 1e-9) + 1;
    if (n > kMaxFrames) throw UsageError("that is " + std::to_string(static_cast<long long>(n)) + " frames; at most 100000");
    frames = static_cast<long long>(n);
  }
  Recording rec(sk.shared_rig(), fps);
  if (sk.clip() != nullptr) rec.clip = sk.clip()->name;
  rec.add(sk);
  for (long long i = 1; i < frames; ++i) {
    // Frame i at start + i / fps, as `sinew render` samples, the last clamped to --end.
    sk.advance_to(std::min(end, start + static_cast<double>(i) / fps));
    rec.add(sk);
  }
  Result<std::string> bytes = format == Format::bvh ? export_bvh(rec)
                                                    : export_gltf(rec, format == Format::glb ? GltfContainer::glb : GltfContainer::gltf);
  if (!bytes) throw UsageError(bytes.errors().front().message);
  write_atomic(a.output, bytes.value());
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
      "transform options apply. See docs/export.md.");
  add_pose_options(cmd, a->pose);
  // The shared options read a little differently here: a clip is sampled over a range.
  cmd->get_option("--animation")->description("Animation clip XML file to sample from --start to --end");
  cmd->get_option("--time")->description("Export the one frame at this play time, in [0, 1e9] seconds, instead of a range");
  cmd->get_option("--fps")->description("Frames (and updates) per second while sampling a clip, in (0, 1e6] (default 60)");
  cmd->add_option("-o,--output", a->output, "Output: OUT.gltf, OUT.glb or OUT.bvh (written atomically)")
      ->type_name("OUT")
      ->required();
  cmd->add_option("--start", a->start, "First frame's play time in seconds (default 0), with --animation")->type_name("T0");
  cmd->add_option("--end", a->end, "Last frame's play time in seconds (default the clip's duration); frames "
                                   "come at --fps (default 60)")
      ->type_name("T1");
  cmd->footer("At most 2e8 element updates and 100000 frames are run; more is refused. "
              "With --animation, --time T exports the one frame at T. Without a clip, one frame of "
              "the pose --set, --steps and --dt give. Physics scenes (SCENE.xml) are not exported yet.");
  return [a] { return run_export(*a); };
}

}  // namespace sinew::cli
