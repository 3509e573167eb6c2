// Per-character state and the paper's update: activations, then tendons, then bones, then
// muscles. Every function here takes the rig and caller-owned storage and allocates nothing.
#pragma once

#include <span>
#include <vector>

#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"

namespace sinew {

// The whole-body transform the paper left out: world = translation + rotation * (scale * model).
struct BodyTransform {
  Vec3 translation{0.0};      // world units
  Quat rotation{1, 0, 0, 0};  // unit quaternion
  double scale = 1.0;         // uniform, > 0

  Vec3 point(const Vec3& model) const { return translation + rotation * (scale * model); }
};

// What one character is doing: owned by the caller, sized for one rig by make_state().
struct State {
  std::vector<double> command;     // (muscles) contraction command c in [0, 1]
  std::vector<double> activation;  // (muscles) in [0, 1], follows the command
  std::vector<double> target;      // (tendons) target length, model units
  std::vector<double> flexion;     // (tendons) radians turned from the rest angle, + flexes
  std::vector<Quat> rotation;      // (bones) model-space rotation from the rest pose
  std::vector<Vec3> start;         // (bones) model units
  std::vector<Vec3> end;           // (bones) model units
};

// A state at rest: all commands and activations zero, the bones in their rest pose.
State make_state(const Rig& rig);

// Moves each activation toward its command over dt seconds (exact first-order response).
void step_activations(const Rig& rig, State& state, double dt);

// Sets each tendon's target from its muscles and turns it to the target angle (clamped), then
// holds each cone's two bends inside it.
void solve_tendons(const Rig& rig, State& state);

// Forward kinematics: bone rotations and end points from the tendon angles, parents first; a
// joint's degrees of freedom turn it in the order of rig.bone_dofs.
void update_bones(const Rig& rig, State& state);

// One whole update: step_activations, solve_tendons, update_bones.
void update(const Rig& rig, State& state, double dt);

// Tendon target length for a net activation (flex minus extend), per the solver rules.
double tendon_target(const Rig& rig, int tendon, double net);

// Current angle of a tendon, radians: a bend's joint angle between its bones (180 degrees is
// straight), a swing's or twist's turn from the rest pose.
inline double joint_angle(const Rig& rig, const State& state, int tendon) {
  if (rig.tendon_kind[tendon] != DofKind::bend) return state.flexion[tendon];
  return rig.tendon_rest_angle[tendon] - state.flexion[tendon];
}

// A tendon's flexion limits, radians. A bend's flexion is the rest angle less the joint angle,
// so max_angle bounds it from below and min_angle from above; a swing's or twist's flexion is
// its angle.
inline double min_flexion(const Rig& rig, int tendon) {
  if (rig.tendon_kind[tendon] != DofKind::bend) return rig.tendon_min_angle[tendon];
  return rig.tendon_rest_angle[tendon] - rig.tendon_max_angle[tendon];
}
inline double max_flexion(const Rig& rig, int tendon) {
  if (rig.tendon_kind[tendon] != DofKind::bend) return rig.tendon_max_angle[tendon];
  return rig.tendon_rest_angle[tendon] - rig.tendon_min_angle[tendon];
}

// A joint's rotation relative to its parent bone (both in the rest pose's model frame): the
// product of its degrees of freedom's turns, identity for a rigid joint or a root.
inline Quat local_rotation(const Rig& rig, const State& state, int bone) {
  const int p = rig.bone_parent[bone];
  return p < 0 ? state.rotation[bone] : glm::normalize(glm::conjugate(state.rotation[p]) * state.rotation[bone]);
}

// Where a tendon attaches: on its start bone (origin) and its end bone (insertion), model units.
struct TendonPoints {
  Vec3 origin{0.0};
  Vec3 insertion{0.0};
};
TendonPoints tendon_attachments(const Rig& rig, const State& state, int tendon);

// Current tendon length measured between its attachment points, model units.
double tendon_length(const Rig& rig, const State& state, int tendon);

// A muscle drawn as an ellipsoid: local +x runs along the bone from start to end.
struct Ellipsoid {
  Vec3 center{0.0};           // world units
  Quat rotation{1, 0, 0, 0};  // takes local +x to the bone's world direction
  Vec3 radii{0.0};            // world units: (half the bone length, r, r)
};

// The ellipsoid of one muscle, in world space.
Ellipsoid muscle_ellipsoid(const Rig& rig, const State& state, const BodyTransform& body, int muscle);

// One ellipsoid a muscle, in world space. out.size() must equal rig.muscle_count().
void muscle_ellipsoids(const Rig& rig, const State& state, const BodyTransform& body,
                       std::span<Ellipsoid> out);

// A bone in world space.
struct BoneSegment {
  Vec3 start{0.0};  // world units
  Vec3 end{0.0};    // world units
};

// Bone end points in world space. out.size() must equal rig.bone_count().
void bone_segments(const Rig& rig, const State& state, const BodyTransform& body,
                   std::span<BoneSegment> out);

// Bone world rotation (from the rest pose) under the body transform.
inline Quat bone_world_rotation(const State& state, const BodyTransform& body, int bone) {
  return body.rotation * state.rotation[bone];
}

}  // namespace sinew
