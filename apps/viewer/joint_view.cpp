#include "joint_view.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace sinew::viewer {

JointView joint_view(const Rig& rig, const State& state, const BodyTransform& body, int muscle) {
  JointView v;
  if (muscle < 0 || muscle >= rig.muscle_count()) return v;
  const int b = rig.tendon_end[rig.muscle_tendon[muscle]];
  v.bone = b;
  v.parent = rig.bone_parent[b];
  v.apex = body.point(state.start[b]);
  const int first = rig.bone_dof_start[b], n = rig.bone_dof_count[b];
  // The turn so far: the parent's, then each dof's in order, as update_bones composes them.
  const Quat parent = v.parent < 0 ? Quat(1, 0, 0, 0) : state.rotation[v.parent];
  Quat q = parent;
  for (int k = 0; k < n; ++k) {
    const int t = rig.bone_dofs[first + k];
    DofView d;
    d.tendon = t;
    d.kind = rig.tendon_kind[t];
    d.axis = glm::normalize(body.rotation * (q * rig.tendon_axis[t]));
    d.angle = joint_angle(rig, state, t) * kRadToDeg;
    d.min = rig.tendon_min_angle[t] * kRadToDeg;
    d.max = rig.tendon_max_angle[t] * kRadToDeg;
    v.dofs.push_back(d);
    q = glm::normalize(q * axis_angle(rig.tendon_axis[t], state.flexion[t]));
  }
  for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
    if (rig.cone_bone[c] != b) continue;
    const double cone = rig.cone_angle[c];
    v.cone = cone * kRadToDeg;
    const int t1 = rig.bone_dofs[first], t2 = rig.bone_dofs[first + 1];
    v.swing = std::hypot(state.flexion[t1], state.flexion[t2]) * kRadToDeg;
    const Vec3 rest = rig.bone_rest_end[b] - rig.bone_rest_start[b];
    for (int k = 0; k < kConeOutlinePoints; ++k) {
      const double phi = 2.0 * kPi * k / kConeOutlinePoints;
      const Quat edge = glm::normalize(parent * axis_angle(rig.tendon_axis[t1], cone * std::cos(phi)) *
                                       axis_angle(rig.tendon_axis[t2], cone * std::sin(phi)));
      v.cone_outline.push_back(body.point(state.start[b] + edge * rest));
    }
  }
  return v;
}

void cone_guides(const JointView& j, std::vector<DrawSegment>& out) {
  out.clear();
  const std::size_t n = j.cone_outline.size();
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back({j.cone_outline[k], j.cone_outline[(k + 1) % n], j.bone});
    if (k % (n / 8) == 0) out.push_back({j.apex, j.cone_outline[k], j.bone});
  }
}

}  // namespace sinew::viewer
