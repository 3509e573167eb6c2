// The compiled rig: an immutable, flat, validated form of a SkeletonDesc that the solver trusts.
// One rig serves any number of characters; per-character data lives in State (solver.hpp).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"

namespace sinew {

// Maps IDs to indices, once, at the edge.
class IdIndex {
 public:
  void add(const std::string& id, int index) { map_.emplace(id, index); }
  // The index of id, or -1. Looks up a string_view without copying it.
  int find(std::string_view id) const {
    const auto it = map_.find(id);
    return it == map_.end() ? -1 : it->second;
  }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, int, Hash, std::equal_to<>> map_;
};

struct Rig {
  std::string name;

  // Bones, in declaration order: parent[i] < i, so a forward loop visits parents first.
  std::vector<std::string> bone_id;       // (bones)
  std::vector<int> bone_parent;           // (bones) parent bone, -1 for a root
  std::vector<int> bone_tendon;           // (bones) its joint's first degree of freedom, or -1 (rigid)
  // (bones) each bone's joint: the tendons whose end bone it is, in the order they turn it
  // (bends and swings as declared, the twist last): bone_dofs[bone_dof_start[b] + k], k <
  // bone_dof_count[b] (0 to 3). bone_tendon[b] is the first of them.
  std::vector<int> bone_dof_start;        // (bones)
  std::vector<int> bone_dof_count;        // (bones)
  std::vector<int> bone_dofs;             // (tendons)
  std::vector<Vec3> bone_rest_start;      // (bones) model units
  std::vector<Vec3> bone_rest_end;        // (bones) model units
  std::vector<double> bone_length;        // (bones) model units, > 0
  std::vector<double> bone_radius;        // (bones) given capsule radius, model units; 0: none
  std::vector<Quat> bone_rest_frame;      // (bones) shortest arc from +x to the rest direction

  // Tendons, in declaration order.
  std::vector<std::string> tendon_id;     // (tendons)
  std::vector<int> tendon_start;          // (tendons) parent bone
  std::vector<int> tendon_end;            // (tendons) child bone, rotated by this tendon
  std::vector<DofKind> tendon_kind;       // (tendons) bend (law of cosines), swing or twist
  std::vector<Vec3> tendon_axis;          // (tendons) unit turning axis, rest pose, model frame
  std::vector<double> tendon_a;           // (tendons) joint to origin, model units
  std::vector<double> tendon_b;           // (tendons) joint to insertion, model units
  std::vector<double> tendon_origin;      // (tendons) attachment fraction on the start bone
  std::vector<double> tendon_insertion;   // (tendons) attachment fraction on the end bone
  // A bend's angles are joint angles between the bones (rest - flexion); a swing's and a twist's
  // are turns from the rest pose (= flexion, rest 0). Use joint_angle(), min_flexion() and
  // max_flexion() (solver.hpp) to be kind-blind.
  std::vector<double> tendon_rest_angle;  // (tendons) radians, in [min, max]; 0 unless a bend
  std::vector<double> tendon_min_angle;   // (tendons) radians
  std::vector<double> tendon_max_angle;   // (tendons) radians
  // A bend's lengths, model units (the law of cosines); a swing's or twist's "length" is its
  // flexion, radians: rest 0, min_length = max_angle (full flex), max_length = min_angle.
  std::vector<double> tendon_rest_length; // (tendons) d(rest angle)
  std::vector<double> tendon_min_length;  // (tendons) d(min angle): full flex
  std::vector<double> tendon_max_length;  // (tendons) d(max angle): full extension
  std::vector<int> tendon_muscle_start;   // (tendons) range into tendon_muscles
  std::vector<int> tendon_muscle_count;   // (tendons)
  std::vector<int> tendon_muscles;        // (muscles) muscle indices grouped by tendon

  // Muscles, in declaration order.
  std::vector<std::string> muscle_id;     // (muscles)
  std::vector<int> muscle_bone;           // (muscles) the bone it is drawn over
  std::vector<int> muscle_tendon;         // (muscles) the tendon it pulls
  std::vector<double> muscle_sign;        // (muscles) +1 flexes, -1 extends
  std::vector<double> muscle_radius;      // (muscles) relaxed radius, model units
  std::vector<double> muscle_bulge;       // (muscles) radius gain per unit activation
  std::vector<double> muscle_activation_time;    // (muscles) seconds, 0 = instant
  std::vector<double> muscle_deactivation_time;  // (muscles) seconds, 0 = instant
  std::vector<Vec3> muscle_side;          // (muscles) unit vector in the bone's rest frame (x along
                                          // the bone) toward the side the muscle lies on: a flexor
                                          // inside its joint's bend, an extensor outside

  // Cones: a joint whose two bends (its first two degrees of freedom) share a swing limit:
  // their flexions f1, f2 are held to f1^2 + f2^2 <= cone_angle^2 (docs/format.md, "Joints").
  std::vector<int> cone_bone;             // (cones) the joint's end bone
  std::vector<double> cone_angle;         // (cones) radians, in (0, pi]

  IdIndex bone_index, tendon_index, muscle_index;

  int bone_count() const { return static_cast<int>(bone_id.size()); }
  int tendon_count() const { return static_cast<int>(tendon_id.size()); }
  int muscle_count() const { return static_cast<int>(muscle_id.size()); }
};

// Checks every rule of the format and builds the rig, or returns every error found.
Result<std::shared_ptr<const Rig>> compile(const SkeletonDesc& desc);

}  // namespace sinew
