// A scene: a physics world with named characters and projectiles and timed events, and the
// driver that steps it (advance_scene). Read from XML by sinew/io/scene.hpp.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/physics/world.hpp"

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
  // (characters, projectiles) each one's element in the scene file, for messages (unknown: 0:0)
  std::vector<SourceLoc> character_loc, projectile_loc;
  std::vector<SceneEvent> events;          // by time, ties in file order
  std::size_t next_event = 0;

  explicit Scene(const PhysicsSettings& settings) : world(settings) {}
};

// Steps the world until its time reaches t (s), applying each event before the first step that
// starts at or after the event's time. Returns the first runaway the world reported, if any, at
// the scene file's place of the element of the body that ran away, naming it by its id (and
// its bone's): "SCENE:LINE:COL: error: bone 'B' of character 'ID' ran away at t = ...".
Status advance_scene(Scene& scene, double t);

}  // namespace sinew
