// Scenes (docs/format.md, "Scene files"): a physics world described in XML, with characters
// loaded from their own model files, projectiles, colliders and timed events.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/diagnostics.hpp"
#include "sinew/physics.hpp"

namespace sinew {

// Something a scene does at a time: a hit, a tone change, a mode switch, a muscle command.
struct SceneEvent {
  enum class Kind { hit, tone, mode, contract } kind = Kind::hit;
  double time = 0.0;          // s
  int character = 0;
  int bone = 0;               // hit
  bool at_point = false;      // hit: at point, else at the bone's centre
  Vec3 point{0.0};            // hit: world point, m
  Vec3 impulse{0.0};          // hit: N s
  double value = 0.0;         // tone in [0, 1], or contraction in [0, 1]
  double fade = 0.0;          // tone: seconds
  Mode mode = Mode::physics;  // mode
  int muscle = 0;             // contract
};

struct Scene {
  std::string name;
  std::string source;                      // the scene file, for messages
  double duration = 2.0;                   // s: how long the scene means to run
  World world;
  std::vector<std::string> character_id;   // (characters)
  std::vector<std::string> projectile_id;  // (projectiles)
  std::vector<SceneEvent> events;          // by time, ties in file order
  std::size_t next_event = 0;

  explicit Scene(const PhysicsSettings& settings) : world(settings) {}
};

// Reads a scene; model and clip paths are relative to the scene file's folder (base_dir for
// parse_scene). All errors of the scene and of the files it names, in file order. A rate > 0
// replaces the scene's steps a second, and a solver the scene's.
Result<std::unique_ptr<Scene>> load_scene(const std::string& path, double rate = 0.0,
                                          std::optional<Solver> solver = std::nullopt);
Result<std::unique_ptr<Scene>> parse_scene(std::string_view text, const std::string& source,
                                           const std::string& base_dir, double rate = 0.0,
                                           std::optional<Solver> solver = std::nullopt);

// Steps the world until its time reaches t (s), applying each event before the first step that
// starts at or after the event's time. Returns the first runaway the world reported, if any.
Status advance_scene(Scene& scene, double t);

}  // namespace sinew
