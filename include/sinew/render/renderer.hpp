// The OpenGL 3.3 core renderer: draws a DrawList into the framebuffer bound in the caller's
// current context. It makes no context and opens no window; apps do (see apps/sinew/headless.hpp).
#pragma once

#include <memory>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/draw.hpp"

namespace sinew {

// Which parts of a character to draw.
struct RenderLayers {
  bool muscles = true;
  bool bones = true;
  bool joints = true;
  bool tendons = true;
  bool grid = true;
  bool shadows = true;  // soft blob shadows on the ground
};

struct RenderOptions {
  RenderLayers layers;
  Vec3 background{0.93, 0.94, 0.96};  // linear RGB in [0, 1]
  // Extra world-space lines drawn over the character (the viewer's selected joint's cone), in
  // guide_color, whatever the layers.
  std::vector<DrawSegment> guides;
  Vec3 guide_color{0.20, 0.55, 0.95};
};

class Renderer {
 public:
  // Compiles the shaders and builds the meshes; needs a current OpenGL 3.3 core context.
  static Result<std::unique_ptr<Renderer>> create();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears and draws one frame of width x height pixels into the bound framebuffer. The ground
  // (grid and shadows) is the plane y = 0, or y = the list's lowest point when that is lower.
  void draw(const DrawList& list, const OrbitCamera& camera, int width, int height,
            const RenderOptions& options = {});

  struct Gl;  // the OpenGL objects, private to src/render

 private:
  Renderer() = default;
  std::unique_ptr<Gl> gl_;
};

}  // namespace sinew
