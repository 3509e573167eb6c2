// The scene driver: steps a scene's world, applying its events at their times.
#include "sinew/physics/scene.hpp"

namespace sinew {
namespace {

// The world's runaway report placed at the element of the body that ran away and naming it by
// its scene id: the world's own text names it by index ("bone 'B' of character 0 ran away at").
Status place_runaway(const Scene& scene, const Status& s) {
  const World::Runaway r = scene.world.last_runaway();
  const std::string& message = s.errors()[0].message;
  const std::size_t rest = message.find(" ran away");
  if (rest == std::string::npos || (r.character < 0 && r.projectile < 0)) return s;
  auto at = [](const std::vector<SourceLoc>& locs, int k) {
    return k >= 0 && static_cast<std::size_t>(k) < locs.size() ? locs[k] : SourceLoc{};
  };
  auto id = [](const std::vector<std::string>& ids, int k, const char* fallback) {
    return k >= 0 && static_cast<std::size_t>(k) < ids.size() ? ids[k] : fallback + std::to_string(k);
  };
  std::string what;
  SourceLoc loc;
  if (r.character >= 0) {
    const Rig& rig = scene.world.skeleton(r.character).rig();
    what = "bone '" + rig.bone_id[r.bone] + "' of character '" + id(scene.character_id, r.character, "") + "'";
    loc = at(scene.character_loc, r.character);
  } else {
    what = "projectile '" + id(scene.projectile_id, r.projectile, "projectile") + "'";
    loc = at(scene.projectile_loc, r.projectile);
  }
  return Diagnostic{scene.source, loc, what + message.substr(rest)};
}

}  // namespace

Status advance_scene(Scene& scene, double t) {
  World& w = scene.world;
  Status first;
  // Steps are counted, not summed, so that long runs land on t without drift.
  const double dt = w.settings().step;
  while (w.time() + 0.5 * dt <= t) {
    while (scene.next_event < scene.events.size() &&
           scene.events[scene.next_event].time <= w.time() + 1e-9) {
      const SceneEvent& e = scene.events[scene.next_event++];
      switch (e.kind) {
        case SceneEvent::Kind::hit: {
          const Vec3 at = e.at_point ? e.point : w.bone_center(e.character, e.bone);
          const Status s = w.apply_impulse(e.character, e.bone, at, e.impulse);
          if (!s && first) first = s;
          break;
        }
        case SceneEvent::Kind::tone: {
          const Status s = w.set_tone(e.character, e.value, e.fade);
          if (!s && first) first = s;
          break;
        }
        case SceneEvent::Kind::mode:
          w.set_mode(e.character, e.mode);
          break;
        case SceneEvent::Kind::contract: {
          const Status s = w.skeleton(e.character).contract(e.muscle, e.value);
          if (!s && first) first = s;
          break;
        }
      }
    }
    const Status s = w.step();
    if (!s && first) first = place_runaway(scene, s);
  }
  return first;
}

}  // namespace sinew
