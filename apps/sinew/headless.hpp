// A headless OpenGL 3.3 core context (EGL, surfaceless) with an offscreen framebuffer, and PNG
// output: what `sinew render` draws into. The app's edge: the library makes no contexts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sinew/core/diagnostics.hpp"

namespace sinew::cli {

class HeadlessGl {
 public:
  // A context current on this thread with a width x height framebuffer (4x multisampled,
  // resolved on read) bound for drawing.
  static Result<std::unique_ptr<HeadlessGl>> create(int width, int height);
  ~HeadlessGl();

  // Resolves the frame and returns it as RGB rows, top row first.
  std::vector<std::uint8_t> read_rgb();
  std::string renderer_name() const;  // GL_RENDERER and GL_VERSION, for logs
  int width() const { return width_; }
  int height() const { return height_; }

  struct Egl;

 private:
  HeadlessGl() = default;
  std::unique_ptr<Egl> egl_;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0, fbo_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;
};

// Writes RGB rows as a PNG file, atomically (a PendingFile of sinew/io/file.hpp): a failure
// never leaves a partial file under the name.
Status write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace sinew::cli
