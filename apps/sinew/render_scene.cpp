#include "render_scene.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli.hpp"
#include "headless.hpp"
#include "progress.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/scene.hpp"
#include "work.hpp"

namespace sinew::cli {
namespace {

// Collider edges as segments (drawn as bones: a wireframe) and spheres as round ellipsoids
// (relaxed colour for static ones, contracted for projectiles, so that they stand out).
void add_box(DrawList& list, const Vec3& center, const Quat& rot, const Vec3& half) {
  Vec3 corner[8];
  for (int k = 0; k < 8; ++k) {
    const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    corner[k] = center + rot * (s * half);
    list.bounds.add(corner[k]);
  }
  for (int k = 0; k < 8; ++k) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((k & bit) == 0) list.bones.push_back({corner[k], corner[k | bit], -1});
    }
  }
}

void add_sphere(DrawList& list, const Vec3& center, const Quat& rot, double r, double activation) {
  Ellipsoid e;
  e.center = center;
  e.rotation = rot;
  e.radii = Vec3(r);
  list.muscles.push_back({e, activation, -1});
  list.bounds.add(center - Vec3(r));
  list.bounds.add(center + Vec3(r));
}

void scene_draw_list(const Scene& scene, DrawList& all, DrawList& one) {
  const World& w = scene.world;
  all.muscles.clear();
  all.bones.clear();
  all.joints.clear();
  all.tendons.clear();
  all.bounds = Bounds{};
  for (int c = 0; c < w.character_count(); ++c) {
    build_draw_list(w.skeleton(c).rig(), w.character_state(c), w.character_body(c), one);
    all.muscles.insert(all.muscles.end(), one.muscles.begin(), one.muscles.end());
    all.bones.insert(all.bones.end(), one.bones.begin(), one.bones.end());
    all.joints.insert(all.joints.end(), one.joints.begin(), one.joints.end());
    all.tendons.insert(all.tendons.end(), one.tendons.begin(), one.tendons.end());
    all.bounds.add(one.bounds);
  }
  for (const BoxShape& b : w.boxes()) add_box(all, b.center, b.rotation, b.half);
  for (const SphereShape& s : w.spheres()) add_sphere(all, s.center, Quat(1, 0, 0, 0), s.radius, 0.0);
  for (int p = 0; p < w.projectile_count(); ++p) {
    const World::ProjectileView v = w.projectile(p);
    if (v.kind == BodyDef::Kind::sphere) {
      add_sphere(all, v.position, v.rotation, v.radius, 1.0);
    } else {
      add_box(all, v.position, v.rotation, v.half);
    }
  }
}


}  // namespace

bool is_scene_file(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  return text && is_scene_text(text.value());
}

bool is_scene_text(std::string_view s) {
  // The first element's name, past the declaration, comments and whitespace.
  for (std::size_t at = s.find('<'); at != std::string_view::npos; at = s.find('<', at + 1)) {
    // Skip a comment whole (it may hold a '<scene>' of its own), a declaration or a DOCTYPE.
    if (s.compare(at, 4, "<!--") == 0) {
      at = s.find("-->", at + 4);
      if (at == std::string_view::npos) return false;
      continue;
    }
    if (at + 1 < s.size() && (s[at + 1] == '?' || s[at + 1] == '!')) continue;
    return s.compare(at + 1, 5, "scene") == 0 &&
           (at + 6 >= s.size() || s[at + 6] == ' ' || s[at + 6] == '>' || s[at + 6] == '\t' ||
            s[at + 6] == '\n' || s[at + 6] == '\r' || s[at + 6] == '/');
  }
  return false;
}

int render_scene(const SceneRenderArgs& a) {
  const bool sequence = a.start != nullptr || a.end != nullptr;
  if (sequence != a.frames || (!a.frames && !a.png)) {
    throw UsageError(sequence ? "--start and --end make many frames of a scene: write them to a pattern "
                                "such as frames/%04d.png"
                              : "a scene renders one frame to a .png, or frames from --start to --end "
                                "to a pattern such as frames/%04d.png (not .mp4 or .gif)");
  }
  if (sequence && (a.start == nullptr || a.end == nullptr)) throw UsageError("give both --start and --end");
  if (sequence && a.time != nullptr) throw UsageError("--time is one frame; with --start and --end leave it out");
  Result<std::unique_ptr<Scene>> loaded = load_scene(a.scene);
  if (!loaded) throw InputError(loaded.errors());
  Scene& scene = *loaded.value();
  double start = a.time ? number_arg("--time", a.time, 0.0, 3600.0) : scene.duration, end = start;
  double fps = 60.0;
  if (sequence) {
    start = number_arg("--start", a.start, 0.0, 3600.0);
    end = number_arg("--end", a.end, start, 3600.0);
    if (a.fps) fps = number_arg("--fps", a.fps, 0.0, 1e6, true);
  }
  const long long frames = frame_count(start, end, fps);
  check_scene_work(scene, end, a.max_work, sequence ? "lower --end" : a.time ? "lower --time" : "give a shorter --time");

  Progress progress("step", scene_steps(scene, end), a.progress);
  const auto advance = [&](double t) { run_scene_to(scene, t, a.scene, progress); };
  advance(start);
  DrawList list, one;
  scene_draw_list(scene, list, one);
  OrbitCamera cam = frame(list.bounds, double(a.width) / a.height, a.yaw, a.pitch);
  if (a.distance > 0) cam.distance = a.distance;
  Result<std::unique_ptr<HeadlessGl>> gl = HeadlessGl::create(a.width, a.height);
  if (!gl) throw std::runtime_error(gl.errors().front().message);
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  if (!renderer) throw std::runtime_error(renderer.errors().front().message);
  for (long long i = 0; i < frames; ++i) {
    if (i > 0) {
      advance(std::min(end, start + static_cast<double>(i) / fps));
      scene_draw_list(scene, list, one);
    }
    renderer.value()->draw(list, cam, a.width, a.height, a.options);
    const std::string path = a.frames ? frame_path(a.output, i) : a.output;
    if (Status st = write_png(path, a.width, a.height, gl.value()->read_rgb()); !st) {
      throw std::runtime_error(st.errors().front().message);
    }
  }
  return kExitOk;
}

}  // namespace sinew::cli
