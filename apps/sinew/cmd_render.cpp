// sinew render MODEL.xml ... -o OUT.png: poses a skeleton and draws it headless to a PNG.
#include <cstdio>
#include <filesystem>

#include "headless.hpp"
#include "posing.hpp"
#include "sinew/draw.hpp"
#include "sinew/render.hpp"
#include "sinew/text.hpp"

namespace sinew::cli {
namespace {

struct RenderArgs {
  PoseArgs pose;
  std::string output = "sinew.png";
  std::string size = "1280x720";
  std::string camera;
  std::string layers;
};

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
  RenderLayers l{false, false, false, false, false};
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string name = text.substr(at, comma - at);
    if (name == "muscles") l.muscles = true;
    else if (name == "bones") l.bones = true;
    else if (name == "joints") l.joints = true;
    else if (name == "tendons") l.tendons = true;
    else if (name == "grid") l.grid = true;
    else {
      const std::vector<std::string> names = {"muscles", "bones", "joints", "tendons", "grid"};
      throw UsageError("--layers: unknown layer '" + name + "'" + did_you_mean(name, names) +
                       "; the layers are muscles, bones, joints, tendons, grid");
    }
    at = comma + 1;
  }
  return l;
}

int run_render(const RenderArgs& a) {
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
  if (std::filesystem::path(a.output).extension() != ".png") {
    throw UsageError("-o '" + a.output + "': this sinew writes .png images (frame sequences, .mp4 and .gif are to come)");
  }
  // Fail on an unwritable output before any work.
  const std::filesystem::path dir = std::filesystem::path(a.output).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw UsageError("-o '" + a.output + "': the folder '" + dir.string() + "' does not exist");
  }

  const Skeleton sk = posed_skeleton(a.pose);
  DrawList list;
  build_draw_list(sk.rig(), sk.state(), sk.body_transform(), list);
  OrbitCamera cam = frame(list.bounds, double(width) / height, camera[0], camera[1]);
  if (camera[2] > 0) cam.distance = camera[2];

  Result<std::unique_ptr<HeadlessGl>> gl = HeadlessGl::create(width, height);
  if (!gl) throw std::runtime_error(gl.errors().front().message);
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  if (!renderer) throw std::runtime_error(renderer.errors().front().message);
  renderer.value()->draw(list, cam, width, height, options);
  if (Status st = write_png(a.output, width, height, gl.value()->read_rgb()); !st) {
    throw std::runtime_error(st.errors().front().message);
  }
  return kExitOk;
}

}  // namespace

Runner add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Pose a skeleton as `sinew pose` does and draw it headless (OpenGL through EGL, no window "
      "or display needed) to a PNG image: muscles as ellipsoids coloured by activation, bones, "
      "joints, tendons and a ground grid, framed by an orbit camera.");
  add_pose_options(cmd, a->pose);
  cmd->add_option("-o,--output", a->output, "Image to write (.png; default sinew.png)")->type_name("OUT.png");
  cmd->add_option("--size", a->size, "Image size in pixels (default 1280x720)")->type_name("WxH");
  cmd->add_option("--camera", a->camera, "Orbit camera: yaw and pitch in degrees, distance in world units "
                                         "(0 frames the body; default 35,15,0)")
      ->type_name("YAW,PITCH,DIST");
  cmd->add_option("--layers", a->layers, "What to draw, of muscles,bones,joints,tendons,grid (default all)")
      ->type_name("LIST");
  return [a] { return run_render(*a); };
}

}  // namespace sinew::cli
