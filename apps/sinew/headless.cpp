#include "headless.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <png.h>

#include "sinew/io/file.hpp"

namespace sinew::cli {

struct HeadlessGl::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

Result<std::unique_ptr<HeadlessGl>> HeadlessGl::create(int width, int height) {
  std::unique_ptr<HeadlessGl> h(new HeadlessGl());
  h->egl_ = std::make_unique<Egl>();
  Egl& e = *h->egl_;
  const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display != nullptr) e.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (e.display == EGL_NO_DISPLAY || !eglInitialize(e.display, nullptr, nullptr)) {
    return Diagnostic{"", {}, "no headless OpenGL here: EGL's surfaceless platform is missing "
                              "(install Mesa's libegl-mesa0 and libgl1-mesa-dri; scripts/install-deps.sh does)"};
  }
  eglBindAPI(EGL_OPENGL_API);
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(e.display, config_attributes, &config, 1, &count) || count == 0) {
    return Diagnostic{"", {}, "no headless OpenGL here: EGL offers no configuration for desktop OpenGL"};
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  e.context = eglCreateContext(e.display, config, EGL_NO_CONTEXT, context_attributes);
  if (e.context == EGL_NO_CONTEXT || !eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context)) {
    return Diagnostic{"", {}, "no headless OpenGL here: an OpenGL 3.3 core context could not be made"};
  }
  h->width_ = width;
  h->height_ = height;
  glGenRenderbuffers(1, &h->msaa_color_);
  glBindRenderbuffer(GL_RENDERBUFFER, h->msaa_color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &h->msaa_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, h->msaa_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &h->msaa_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, h->msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, h->msaa_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, h->msaa_depth_);
  const bool msaa_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glGenRenderbuffers(1, &h->color_);
  glBindRenderbuffer(GL_RENDERBUFFER, h->color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &h->fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, h->fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, h->color_);
  if (!msaa_ok || glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Diagnostic{"", {}, "no headless OpenGL here: the offscreen framebuffer is incomplete"};
  }
  glBindFramebuffer(GL_FRAMEBUFFER, h->msaa_fbo_);
  return h;
}

HeadlessGl::~HeadlessGl() {
  if (!egl_ || egl_->context == EGL_NO_CONTEXT) {
    if (egl_ && egl_->display != EGL_NO_DISPLAY) eglTerminate(egl_->display);
    return;
  }
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &msaa_color_);
  glDeleteRenderbuffers(1, &msaa_depth_);
  glDeleteRenderbuffers(1, &color_);
  eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl_->display, egl_->context);
  eglTerminate(egl_->display);
}

std::vector<std::uint8_t> HeadlessGl::read_rgb() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width_) * height_ * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  // OpenGL's rows run bottom to top; images run top to bottom.
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(rgb.begin() + y * row, rgb.begin() + (y + 1) * row, rgb.begin() + (height_ - 1 - y) * row);
  }
  return rgb;
}

std::string HeadlessGl::renderer_name() const {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", OpenGL " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

namespace {

// libpng's own handlers print to stderr; sinew reports the failure itself (errors still longjmp).
void png_quiet_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void png_quiet_warning(png_structp, png_const_charp) {}

}  // namespace

Status write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  PendingFile out(path);
  Result<std::FILE*> f = out.open();
  if (!f) return f.errors();
  errno = 0;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_quiet_error, png_quiet_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  volatile bool ok = png != nullptr && info != nullptr;  // volatile: it outlives a longjmp
  if (ok && setjmp(png_jmpbuf(png)) != 0) ok = false;  // libpng reports errors by longjmp
  if (ok) {
    png_init_io(png, f.value());
    png_set_compression_level(png, 1);  // fast: encoding dominates a frame otherwise
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) {
      png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(y) * width * 3));
    }
    png_write_end(png, nullptr);
  }
  const int err = errno != 0 ? errno : EIO;  // a failed write's, before anything else sets it
  png_destroy_write_struct(&png, &info);
  if (!ok) return out.fail(std::string("the PNG could not be written: ") + std::strerror(err), err);
  return out.commit();
}

}  // namespace sinew::cli
