// A program outside sinew, built against it the three ways tests/package checks (an installed
// prefix, add_subdirectory, FetchContent): loads the arm, poses it and drops it in a world.
#include <cstdio>
#include <memory>
#include <string>

#include "sinew/io.hpp"
#include "sinew/io/scene.hpp"
#include "sinew/physics.hpp"
#include "sinew/render.hpp"
#include "sinew/version.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sinew_consumer MODELS_DIR\n");
    return 2;
  }
  const std::string path = std::string(argv[1]) + "/arm.xml";
  sinew::Result<std::shared_ptr<const sinew::Rig>> rig = sinew::load_rig(path);
  if (!rig) {
    for (const sinew::Diagnostic& d : rig.errors()) std::fprintf(stderr, "%s\n", sinew::format(d).c_str());
    return 2;
  }
  std::printf("sinew %s\n", SINEW_VERSION_STRING);

  // The core: the biceps fully contracted bends the elbow to its limit.
  sinew::Skeleton arm(rig.value());
  if (!arm.contract("biceps", 1.0)) return 1;
  arm.update(1.0 / 60);
  std::printf("elbow at %.1f degrees\n", arm.joint_angle(0) * sinew::kRadToDeg);

  // Physics: the arm let go of 2 m above the ground falls freely. The default (articulated)
  // solver steps by semi-implicit Euler, so n steps of h fall g h^2 n (n + 1) / 2: 0.0511 m for
  // 24 steps of 1/240 s (g t^2 / 2 = 0.049 m in the limit of small steps).
  sinew::World world;
  sinew::CharacterDef def;
  def.body.translation = sinew::Vec3{0.0, 2.0, 0.0};
  sinew::Result<int> c = world.add_character(rig.value(), def);
  if (!c) return 1;
  const double y0 = world.bone_center(c.value(), 0).y;
  for (int i = 0; i < 24; ++i) {
    if (!world.step()) return 1;
  }
  const double y1 = world.bone_center(c.value(), 0).y;
  std::printf("after %.2f s the upper arm fell %.3f m\n", world.time(), y0 - y1);

  // Scenes (sinew::scene): the bundled cliff scene read with its model and clip, run 0.1 s.
  sinew::Result<std::unique_ptr<sinew::Scene>> scene = sinew::load_scene(std::string(argv[1]) + "/scenes/cliff.xml");
  if (!scene) {
    for (const sinew::Diagnostic& d : scene.errors()) std::fprintf(stderr, "%s\n", sinew::format(d).c_str());
    return 1;
  }
  if (!sinew::advance_scene(*scene.value(), 0.1)) return 1;
  std::printf("scene '%s': %d character at %.2f s\n", scene.value()->name.c_str(),
              scene.value()->world.character_count(), scene.value()->world.time());

  // The renderer (sinew::render) links; drawing needs an OpenGL context, which this program
  // does not make.
  static auto* volatile make_renderer = &sinew::Renderer::create;
  return y1 < y0 && make_renderer != nullptr ? 0 : 1;
}
