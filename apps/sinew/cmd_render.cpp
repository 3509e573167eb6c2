// sinew render MODEL.xml ... -o OUT.png: poses a skeleton and draws it headless to a PNG.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>


#include "encoder.hpp"
#include "headless.hpp"
#include "posing.hpp"
#include "progress.hpp"
#include "render_scene.hpp"
#include "sinew/core/draw.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"
#include "work.hpp"

namespace sinew::cli {
namespace {

struct RenderArgs {
  PoseArgs pose;
  std::string output = "sinew.png";
  std::string size = "1280x720";
  std::string camera;
  std::string layers;
  std::string start, end;
  bool verbose = false;
  bool quiet = false;
};

enum class Output { png, frames, mp4, gif };

// What -o asks for: a .png, a frame pattern with one %d or %0Nd, an .mp4 or a .gif.
Output output_kind(const std::string& out) {
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext == ".mp4") return Output::mp4;
  if (ext == ".gif") return Output::gif;
  if (ext != ".png") {
    throw UsageError("-o '" + out + "': write a .png, a frame pattern such as frames/%04d.png, an .mp4 or a .gif");
  }
  const std::size_t pct = out.find('%');
  if (pct == std::string::npos) return Output::png;
  std::size_t i = pct + 1;
  while (i < out.size() && std::isdigit(static_cast<unsigned char>(out[i]))) ++i;
  if (i >= out.size() || out[i] != 'd' || out.find('%', i) != std::string::npos) {
    throw UsageError("-o '" + out + "': a frame pattern takes one %d or %0Nd, as frames/%04d.png");
  }
  return Output::frames;
}


void parse_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find('x');
  const auto w = x == std::string::npos ? std::nullopt : text::parse_number(text.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : text::parse_number(text.substr(x + 1));
  if (!w || !h || *w != std::floor(*w) || *h != std::floor(*h) || *w < 16 || *h < 16 || *w > 8192 || *h > 8192) {
    throw UsageError("--size '" + text + "' must be WxH, whole numbers of pixels from 16 to 8192 (e.g. 1280x720)");
  }
  width = static_cast<int>(*w);
  height = static_cast<int>(*h);
}

RenderLayers parse_layers(const std::string& text) {
  RenderLayers l{false, false, false, false, false, false};
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string name = text.substr(at, comma - at);
    if (name == "muscles") l.muscles = true;
    else if (name == "bones") l.bones = true;
    else if (name == "joints") l.joints = true;
    else if (name == "tendons") l.tendons = true;
    else if (name == "grid") l.grid = true;
    else if (name == "shadows") l.shadows = true;
    else {
      const std::vector<std::string> names = {"muscles", "bones", "joints", "tendons", "grid", "shadows"};
      throw UsageError("--layers: unknown layer '" + name + "'" + did_you_mean(name, names) +
                       "; the layers are " + text::join(names));
    }
    at = comma + 1;
  }
  return l;
}

int run_render(RenderArgs& a) {
  int width = 0, height = 0;
  parse_size(a.size, width, height);
  RenderOptions options;
  if (a.pose.cmd->count("--layers") > 0) options.layers = parse_layers(a.layers);
  double camera[3] = {35.0, 15.0, 0.0};
  if (a.pose.cmd->count("--camera") > 0 && !text::parse_numbers(a.camera, camera)) {
    throw UsageError("--camera '" + a.camera + "' must be YAW,PITCH,DISTANCE in degrees and world units");
  }
  if (!(camera[1] > -89.9 && camera[1] < 89.9) || camera[2] < 0) {
    throw UsageError("--camera pitch must lie in (-89.9, 89.9) degrees and the distance be >= 0 (0 frames the body)");
  }
  const Output kind = output_kind(a.output);
  if (is_scene_file(a.pose.model)) {  // a physics scene: simulated, then drawn
    reject_pose_options_for_scene(a.pose);
    const auto opt = [&](const char* name, const std::string& v) {
      return a.pose.cmd->count(name) > 0 ? v.c_str() : nullptr;
    };
    return render_scene({a.pose.model, a.output, kind == Output::frames, kind == Output::png, width, height, options,
                         camera[0], camera[1], camera[2], opt("--time", a.pose.time),
                         opt("--start", a.start), opt("--end", a.end), opt("--fps", a.pose.fps),
                         max_work(a.pose.cmd, a.pose.max_work), !a.quiet});
  }
  const bool sequence = a.pose.cmd->count("--start") > 0 || a.pose.cmd->count("--end") > 0;
  use_bundled_defaults(a.pose, !sequence);
  if (sequence != (kind != Output::png)) {
    throw UsageError(sequence ? "--start and --end make many frames: write them to a pattern such as "
                                "frames/%04d.png, an .mp4 or a .gif"
                              : "-o '" + a.output + "' takes many frames: give --start T0 --end T1 (and --animation)");
  }
  double start = 0.0, end = 0.0, fps = 60.0;
  long long frames = 1;
  if (sequence) {
    if (a.pose.cmd->count("--start") == 0 || a.pose.cmd->count("--end") == 0) throw UsageError("give both --start and --end");
    if (!a.pose.given("--animation")) throw UsageError("--start and --end play a clip: give --animation CLIP.xml");
    if (a.pose.cmd->count("--time") > 0) throw UsageError("--time is one frame; with --start and --end leave it out");
    start = number_arg("--start", a.start, 0.0, 1e9);
    end = number_arg("--end", a.end, start, 1e9);
    if (a.pose.cmd->count("--fps") > 0) fps = number_arg("--fps", a.pose.fps, 0.0, 1e6, true);
    frames = frame_count(start, end, fps);
  }
  if (kind == Output::mp4 && (width % 2 != 0 || height % 2 != 0)) {
    throw UsageError("--size " + a.size + ": an .mp4 needs an even width and height");
  }
  if ((kind == Output::mp4 || kind == Output::gif) && std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw std::runtime_error("ffmpeg is not installed, and it writes .mp4 and .gif: apt-get install ffmpeg "
                             "(scripts/install-deps.sh does), or write frames/%04d.png");
  }
  // Fail on an unwritable output before any work.
  check_output_writable("-o", kind == Output::frames ? frame_path(a.output, 0) : a.output);

  Skeleton sk = sequence ? posed_skeleton(a.pose, a.start, [&](const Clip*) { return frames - 1; }) : posed_skeleton(a.pose);
  DrawList list;
  build_draw_list(sk.rig(), sk.state(), sk.body_transform(), list);
  // One camera for the whole sequence, framing the first frame.
  OrbitCamera cam = frame(list.bounds, double(width) / height, camera[0], camera[1]);
  if (camera[2] > 0) cam.distance = camera[2];

  Result<std::unique_ptr<HeadlessGl>> gl = HeadlessGl::create(width, height);
  if (!gl) throw std::runtime_error(gl.errors().front().message);
  if (a.verbose) std::fprintf(stderr, "sinew: OpenGL: %s\n", gl.value()->renderer_name().c_str());
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  if (!renderer) throw std::runtime_error(renderer.errors().front().message);
  std::unique_ptr<Encoder> encoder;
  if (kind == Output::mp4 || kind == Output::gif) {
    encoder = std::make_unique<Encoder>(a.output, kind == Output::mp4 ? Encoder::Kind::mp4 : Encoder::Kind::gif, width,
                                        height, fps);
  }
  Progress progress("frame", frames > 1 ? frames : 0, !a.quiet);
  for (long long i = 0; i < frames; ++i) {
    if (i > 0) {
      sk.advance_to(std::min(end, start + static_cast<double>(i) / fps));
      build_draw_list(sk.rig(), sk.state(), sk.body_transform(), list);
    }
    renderer.value()->draw(list, cam, width, height, options);
    const std::vector<std::uint8_t> rgb = gl.value()->read_rgb();
    if (encoder) {
      encoder->add(rgb);
    } else {
      const std::string path = kind == Output::frames ? frame_path(a.output, i) : a.output;
      if (Status st = write_png(path, width, height, rgb); !st) throw std::runtime_error(st.errors().front().message);
    }
    progress.update(i + 1);
  }
  if (encoder) encoder->finish();
  return kExitOk;
}

}  // namespace

Runner add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Pose a skeleton as `sinew pose` does and draw it headless (OpenGL through EGL, no window "
      "or display needed): muscles as ellipsoids coloured by activation, bones, joints, tendons "
      "and a ground grid, framed by an orbit camera. One frame to a PNG, or a clip from --start "
      "to --end at --fps to PNG frames, an MP4 or a GIF (through ffmpeg, kept only when ffmpeg "
      "succeeded and the video holds every frame); a progress bar shows on a terminal. "
      "With no MODEL it draws the bundled human (waving at 1.25 s unless told otherwise). "
      "Given a scene file instead (docs/format.md, scene files), simulates it and draws its "
      "characters, boxes (static or thrown, as wireframes), static spheres and thrown ones "
      "(red), at --time (default: the scene's duration) to a PNG, or from --start to --end to "
      "PNG frames.");
  add_pose_options(cmd, a->pose, true);
  cmd->add_option("-o,--output", a->output,
                  "Output: a .png (one frame, default sinew.png), a frame pattern such as frames/%04d.png, "
                  "an .mp4 or a .gif (many frames, through ffmpeg)")
      ->type_name("OUT");
  cmd->add_option("--start", a->start, "First frame's play time in seconds, for many frames (with --end)")->type_name("T0");
  cmd->add_option("--end", a->end, "Last frame's play time in seconds; frames come at --fps (default 60)")->type_name("T1");
  cmd->add_option("--size", a->size, "Image size in pixels (default 1280x720)")->type_name("WxH");
  cmd->add_option("--camera", a->camera, "Orbit camera: yaw and pitch in degrees, distance in world units "
                                         "(0 frames the body; default 35,15,0)")
      ->type_name("YAW,PITCH,DIST");
  cmd->add_option("--layers", a->layers, "What to draw, of muscles,bones,joints,tendons,grid,shadows (default all)")
      ->type_name("LIST");
  cmd->add_flag("-v,--verbose", a->verbose, "Say which OpenGL renderer drew (GL_RENDERER, GL_VERSION) on stderr");
  cmd->add_flag("-q,--quiet", a->quiet, "Show no progress bar (one shows only when stderr is a terminal)");
  return [a] { return run_render(*a); };
}

}  // namespace sinew::cli
