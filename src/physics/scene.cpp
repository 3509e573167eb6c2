// The scene driver: steps a scene's world, applying its events at their times.
#include "sinew/physics/scene.hpp"

namespace sinew {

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
    if (!s && first) first = s;
  }
  return first;
}

}  // namespace sinew
