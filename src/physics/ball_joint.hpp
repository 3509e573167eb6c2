// A joint of two or three degrees of freedom as the xpbd solver holds it: the bones' relative
// rotation decomposed into the joint's turns in their order (docs/format.md, "The physics").
#pragma once

#include <array>

#include "sinew/core/rig.hpp"

namespace sinew {

// Three turns, one a slot: Q(a1, f1) Q(a2, f2) Q(a3, f3), axes in the rest pose's model frame,
// each carried by the earlier ones. Slot 0 is the joint's first bend or swing, slot 1 its second
// (or, lacking one, a turn about v x a1 held at 0), slot 2 its twist about the end bone's rest
// direction v (or, lacking one, the twist held at 0).
using Turns = std::array<double, 3>;

struct BallJoint {
  int bone = -1;                       // the end bone
  std::array<int, 3> tendon{-1, -1, -1};  // (slots) the degree of freedom, -1: a turn it lacks
  std::array<Vec3, 3> axis{};          // (slots) unit axes, rest model frame
  Turns lo{}, hi{};                    // (slots) flexion limits, rad ([0, 0]: a turn it lacks)
  Turns mid{};                         // (slots) (lo + hi) / 2, rad
  double cone = 0.0;                   // rad, holding slots 0 and 1; 0: none
};

// Bone b's joint when it has two or three degrees of freedom; false for a rigid joint or a hinge.
bool ball_joint(const Rig& rig, int bone, BallJoint& out);

// Each slot's turn Q(a_k, f_k), which compose() and carried_axes() share.
using TurnQuats = std::array<Quat, 3>;
TurnQuats turn_quats(const BallJoint& j, const Turns& f);

// The relative rotation of turns f: Q(a1, f1) Q(a2, f2) Q(a3, f3).
Quat compose(const TurnQuats& q);
inline Quat compose(const BallJoint& j, const Turns& f) { return compose(turn_quats(j, f)); }

// The turns whose composition is rel (the end bone's rotation relative to its parent's, in the
// rest model frame), each angle within pi of its slot's mid. Of the two solutions the one with
// the smaller total excess past the limits and the cone is taken, then the one nearer the mids
// (or, given near, nearer those turns: the articulated solver's flexions of the step before).
Turns decompose(const BallJoint& j, const Quat& rel, const Turns* near = nullptr);

// f held within the joint: each slot clamped to its limits (a lacking turn to 0), then slots 0
// and 1 scaled onto the cone if they leave it (as the core's solve_tendons does).
Turns held(const BallJoint& j, const Turns& f);

// Turns within the joint whose rotation lies nearest f's, to first order (the least turn of the
// end bone that brings it within its limits, lacking turns at 0), then held to the cone: what
// the solver corrects a joint toward. f itself when it lies within.
Turns nearest_held(const BallJoint& j, const Turns& f);

// Each slot's axis as turns f carry it (rest model frame): a_k turned by the slots before it.
// A small turn of the end bone relative to its parent is sum_k df_k w_k.
std::array<Vec3, 3> carried_axes(const BallJoint& j, const TurnQuats& q);
inline std::array<Vec3, 3> carried_axes(const BallJoint& j, const Turns& f) {
  return carried_axes(j, turn_quats(j, f));
}

// Each slot's gradient: the dual basis g^k of the carried axes (g^k . w_j = 1 if j = k, else 0),
// so that turn k changes at g^k . (relative spin), and a torque along g^k works on turn k alone
// (a muscle's). Near gimbal lock, where the axes are nearly dependent and the gradients grow
// without bound, their determinant is held at kGimbalFloor in size.
constexpr double kGimbalFloor = 0.05;
std::array<Vec3, 3> turn_gradients(const std::array<Vec3, 3>& carried);
inline std::array<Vec3, 3> turn_gradients(const BallJoint& j, const Turns& f) {
  return turn_gradients(carried_axes(j, f));
}

}  // namespace sinew
