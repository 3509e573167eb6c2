// Pieces shared by the glTF and BVH writers (not public).
#pragma once

#include <glm/gtc/quaternion.hpp>

#include "sinew/io/export.hpp"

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

// Where a root bone starts in the world in frame f (it moves only in physics).
inline Vec3 root_position(const Recording& rec, int f, int b) {
  return rec.body.point(rec.start[static_cast<std::size_t>(f) * rec.rig->bone_count() + b]);
}

// Where a child bone starts in frame f, in its parent's frame of the rest pose (model units): its
// rest offset from the parent's start while the joint holds, off it where physics let it give.
inline Vec3 joint_offset(const Recording& rec, int f, int b) {
  const Rig& rig = *rec.rig;
  const std::size_t at = static_cast<std::size_t>(f) * rig.bone_count();
  const int p = rig.bone_parent[b];
  return glm::conjugate(rec.rotation[at + p]) * (rec.start[at + b] - rec.start[at + p]);
}

// Whether a child bone's start moves off its rest offset in some frame, by more than rounding
// (1e-9 model units): then its position is keyed too. Never for a clip, which keeps joints whole.
inline bool joint_moves(const Recording& rec, int b) {
  const Rig& rig = *rec.rig;
  const Vec3 rest = rig.bone_rest_start[b] - rig.bone_rest_start[rig.bone_parent[b]];
  for (int f = 0; f < rec.frame_count(); ++f) {
    if (glm::length(joint_offset(rec, f, b) - rest) > 1e-9) return true;
  }
  return false;
}

}  // namespace sinew::detail
