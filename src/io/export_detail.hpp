// Pieces shared by the glTF and BVH writers (not public).
#pragma once

#include <glm/gtc/quaternion.hpp>

#include "sinew/export.hpp"

namespace sinew::detail {

// Bone b's rotation relative to its parent in frame f: the body rotation for a root, since the
// writers put the body transform on the root bones.
inline Quat local_rotation(const Recording& rec, int f, int b) {
  const Rig& rig = *rec.rig;
  const std::size_t at = static_cast<std::size_t>(f) * rig.bone_count();
  const int p = rig.bone_parent[b];
  const Quat q = p < 0 ? rec.body.rotation * rec.rotation[at + b]
                       : glm::conjugate(rec.rotation[at + p]) * rec.rotation[at + b];
  return glm::normalize(q);
}

// Where a root bone starts in the world (every frame: roots do not move in the model).
inline Vec3 root_position(const Recording& rec, int b) { return rec.body.point(rec.rig->bone_rest_start[b]); }

}  // namespace sinew::detail
