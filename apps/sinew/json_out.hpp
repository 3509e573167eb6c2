// The tool's JSON output policy: every number written is finite. A state that is not (a bug
// upstream: the readers' ranges keep every derived quantity finite) fails as an internal error,
// exit 1, naming where, before a byte is written; never printed as null.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/json_check.hpp"

namespace sinew::cli {

// Throws std::runtime_error (main() exits 1) unless every number in j is finite; what names the
// output ("the pose") in the message.
inline void require_finite(const nlohmann::ordered_json& j, const std::string& what) {
  if (const std::optional<std::string> at = first_non_finite(j)) {
    throw std::runtime_error("internal error (please report): " + what + " holds a non-finite number at " +
                             "JSON pointer '" + *at + "'; nothing was written");
  }
}

// A tendon's kind of degree of freedom as the skeleton file writes it.
inline const char* kind_name(DofKind kind) {
  return kind == DofKind::bend ? "bend" : kind == DofKind::swing ? "swing" : "twist";
}

// [w, x, y, z], the order of every quaternion sinew prints.
inline nlohmann::ordered_json quat_json(const Quat& q) { return {q.w, q.x, q.y, q.z}; }

// Bone b's rotation relative to its parent (docs/format.md, "The pose JSON"): its joint's turns,
// local_rotation(); a root's is its world rotation from the rest pose, the body rotation
// included, so that the product of the rotations from a root down to a bone is the bone's world
// rotation from its rest direction.
inline Quat json_bone_rotation(const Rig& rig, const State& state, const BodyTransform& body, int b) {
  return rig.bone_parent[b] < 0 ? glm::normalize(body.rotation * state.rotation[b]) : local_rotation(rig, state, b);
}

// One tendon of the pose JSON: a bend's length, target and rest length (world units, at body
// scale s) and joint angle; a swing's or twist's current turn, target turn and rest turn (0), all
// in degrees, since its muscles move the angle, not a length (its angle is its length).
inline nlohmann::ordered_json tendon_json(const Rig& rig, const State& state, double s, int t) {
  if (rig.tendon_kind[t] != DofKind::bend) {
    const double turn = state.flexion[t] * kRadToDeg;
    return {{"id", rig.tendon_id[t]},       {"kind", kind_name(rig.tendon_kind[t])},
            {"length", turn},               {"target", state.target[t] * kRadToDeg},
            {"rest", 0.0},                  {"angle", turn}};
  }
  return {{"id", rig.tendon_id[t]},
          {"kind", "bend"},
          {"length", s * tendon_length(rig, state, t)},
          {"target", s * state.target[t]},
          {"rest", s * rig.tendon_rest_length[t]},
          {"angle", joint_angle(rig, state, t) * kRadToDeg}};
}

}  // namespace sinew::cli
