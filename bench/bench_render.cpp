// One 1280x720 frame of the bundled human, headless on this machine's OpenGL: drawing and
// reading back, and the same plus PNG encoding (what `sinew render -o x.png` does per frame).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "headless.hpp"
#include "sinew/core/draw.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

namespace {

struct Scene {
  std::unique_ptr<sinew::cli::HeadlessGl> gl;
  std::unique_ptr<sinew::Renderer> renderer;
  sinew::DrawList list;
  sinew::OrbitCamera camera;
};

bool make_scene(Scene& s, benchmark::State& bench) {
  auto rig = sinew::load_rig(std::string(SINEW_MODELS_DIR) + "/human.xml");
  auto gl = sinew::cli::HeadlessGl::create(1280, 720);
  if (!rig || !gl) {
    bench.SkipWithError("no human model or no headless OpenGL");
    return false;
  }
  s.gl = std::move(gl.value());
  auto renderer = sinew::Renderer::create();
  if (!renderer) {
    bench.SkipWithError("the renderer does not build here");
    return false;
  }
  s.renderer = std::move(renderer.value());
  sinew::State state = sinew::make_state(*rig.value());
  state.command.assign(state.command.size(), 0.3);
  sinew::update(*rig.value(), state, 1.0);
  sinew::build_draw_list(*rig.value(), state, sinew::BodyTransform{}, s.list);
  s.camera = sinew::frame(s.list.bounds, 1280.0 / 720.0);
  bench.SetLabel(s.gl->renderer_name());
  return true;
}

// Argument: 1 with ground shadows (the default look), 0 without, to price them in one run.
void BM_RenderFrame(benchmark::State& bench) {
  Scene s;
  if (!make_scene(s, bench)) return;
  sinew::RenderOptions options;
  options.layers.shadows = bench.range(0) != 0;
  for (auto _ : bench) {
    s.renderer->draw(s.list, s.camera, 1280, 720, options);
    benchmark::DoNotOptimize(s.gl->read_rgb().data());  // waits for the frame
  }
}

void BM_RenderFramePng(benchmark::State& bench) {
  Scene s;
  if (!make_scene(s, bench)) return;
  const std::string path = (std::filesystem::temp_directory_path() / "sinew_bench.png").string();
  for (auto _ : bench) {
    s.renderer->draw(s.list, s.camera, 1280, 720);
    if (!sinew::cli::write_png(path, 1280, 720, s.gl->read_rgb())) bench.SkipWithError("cannot write the PNG");
  }
  std::filesystem::remove(path);
}

}  // namespace

BENCHMARK(BM_RenderFrame)->ArgName("shadows")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();  // Mesa draws on its own threads
BENCHMARK(BM_RenderFramePng)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
