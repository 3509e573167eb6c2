// `sinew render SCENE.xml`: a physics scene simulated and drawn, its characters with their
// colliders and projectiles, through the same draw list and renderer as a single skeleton.
#pragma once

#include <string>
#include <string_view>

#include "sinew/render/renderer.hpp"

namespace sinew::cli {

// Whether the file's root element is <scene> (false for anything else, even unreadable files:
// the skeleton path then reports them).
bool is_scene_file(const std::string& path);
// Whether an XML text's first element is <scene>.
bool is_scene_text(std::string_view text);

struct SceneRenderArgs {
  std::string scene, output;
  bool frames = false;       // output is a frame pattern
  bool png = false;          // output is one .png
  int width = 0, height = 0;
  RenderOptions options;
  double yaw = 35.0, pitch = 15.0, distance = 0.0;
  const char* time = nullptr;  // --time, or null: the scene's duration (one frame)
  const char* start = nullptr; // --start/--end/--fps: many frames (with a frame pattern)
  const char* end = nullptr;
  const char* fps = nullptr;
  double max_work = 0.0;       // the work cap (work.hpp)
  bool progress = true;        // a progress bar on a terminal
};

int render_scene(const SceneRenderArgs& args);

}  // namespace sinew::cli
