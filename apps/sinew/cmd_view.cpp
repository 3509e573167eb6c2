// sinew view [MODEL.xml] [--animation CLIP.xml]: the live viewer (apps/viewer).
#include <cstdio>

#include "cli.hpp"
#include "session.hpp"
#include "viewer.hpp"

namespace sinew::cli {

Runner add_view(CLI::App& app) {
  auto o = std::make_shared<viewer::ViewerOptions>();
  auto size = std::make_shared<std::string>("1280x720");
  auto frames = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Open a window on a skeleton: contract and release its muscles by ID with sliders and keys, "
      "click a muscle to select it, play, pause and scrub a clip, record what you do into a clip, "
      "and edit the files: they reload when they change. Ragdoll physics (T) keeps the muscles "
      "pulling: go limp, throw balls (B), pull a limb (Ctrl+drag). With no MODEL it opens the bundled human "
      "playing its wave clip. Needs a display (or xvfb-run); without one use `sinew render`.");
  cmd->add_option("model", o->model, "Skeleton XML file (default: the bundled human, waving)")->type_name("MODEL.xml");
  CLI::Option* clip = cmd->add_option("--animation", o->clip, "Animation clip XML file to play")->type_name("CLIP.xml");
  cmd->add_option("--frames", *frames, "Close after N frames, stepping exactly 1/60 s each (for scripts and tests)")
      ->type_name("N");
  cmd->add_option("--script", o->script, "Run a viewer script: timed contract, click, record, screenshot... steps "
                                         "(see the footer)")
      ->type_name("FILE");
  cmd->add_option("--size", *size, "Window size in pixels (default 1280x720)")->type_name("WxH");
  cmd->footer(viewer::kScriptHelp);
  return [o, size, frames, clip] {
    if (!frames->empty()) {
      const double n = number_arg("--frames", *frames, 1.0, 1e9);
      if (n != static_cast<double>(static_cast<long long>(n))) throw UsageError("--frames '" + *frames + "' is not a whole number");
      o->frames = static_cast<long long>(n);
    }
    const std::size_t x = size->find('x');
    const double w = x == std::string::npos ? 0 : number_arg("--size width", size->substr(0, x), 64, 8192);
    const double h = x == std::string::npos ? 0 : number_arg("--size height", size->substr(x + 1), 64, 8192);
    if (x == std::string::npos || w != static_cast<int>(w) || h != static_cast<int>(h)) {
      throw UsageError("--size '" + *size + "' must be WxH, whole numbers of pixels from 64 to 8192 (e.g. 1280x720)");
    }
    o->width = static_cast<int>(w);
    o->height = static_cast<int>(h);
    if (o->model.empty()) {
      o->model = bundled_model("human.xml");
      if (clip->count() == 0) o->clip = bundled_model("clips/wave.xml");
    }
    return viewer::run_viewer(*o);
  };
}

}  // namespace sinew::cli
