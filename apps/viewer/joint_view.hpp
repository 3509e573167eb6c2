// What the viewer shows of a muscle's joint: each degree of freedom (kind, world axis, current
// angle, limits) and the joint's cone, with its outline to draw. Computed from the rig and a
// state alone, so tests check it without a window.
#pragma once

#include <optional>
#include <vector>

#include "sinew/core/draw.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"

namespace sinew::viewer {

// One degree of freedom as the panel lists it. Angles are degrees in the kind's terms
// (docs/format.md, "Joints"): a bend's joint angle (180 straight), a swing's or twist's turn from
// the rest pose.
struct DofView {
  int tendon = -1;
  DofKind kind = DofKind::bend;
  Vec3 axis{0.0};      // unit, world space: where the parent and the earlier turns carry it now
  double angle = 0.0;  // degrees
  double min = 0.0;    // degrees
  double max = 0.0;    // degrees
};

inline constexpr int kConeOutlinePoints = 48;

struct JointView {
  int bone = -1;                  // the joint's end bone; -1: no joint (nothing selected)
  int parent = -1;                // its parent bone
  std::vector<DofView> dofs;      // in the order they turn the bone (rig.bone_dofs)
  std::optional<double> cone;     // degrees: the bound on the first two dofs' combined swing
  double swing = 0.0;             // degrees: hypot of the first two dofs' flexions (with a cone)
  Vec3 apex{0.0};                 // world: the joint, where the bone starts
  // With a cone: kConeOutlinePoints world points, a closed loop: where the bone's end lies with
  // the first two dofs' flexions on the cone's edge, (cone cos phi, cone sin phi) at phi = 2 pi
  // k / n, the parent as it is now (and no twist, which does not move the end).
  std::vector<Vec3> cone_outline;
};

// The joint that muscle's tendon turns (its end bone's), in the state and body given.
JointView joint_view(const Rig& rig, const State& state, const BodyTransform& body, int muscle);

// The cone as lines to draw: its outline's edges (a closed loop) and eight spokes from the joint
// to it; none without a cone. Reuses out's storage.
void cone_guides(const JointView& joint, std::vector<DrawSegment>& out);

}  // namespace sinew::viewer
