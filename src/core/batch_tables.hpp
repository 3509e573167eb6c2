// The batch kernels' tables of a rig (BatchRig::tables): how make_batch_rig lays the rig out for
// the lane, one-character and level kernels of batch_kernel.inc. Private to src/core.
#pragma once

#include <vector>

#include "sinew/core/batch.hpp"

namespace sinew {

// The rig's constants in the form the batch kernels read: floats, one array a field.
struct BatchTables {
  int bones = 0, tendons = 0, muscles = 0;

  std::vector<int> bone_parent;        // (bones) -1 for a root
  std::vector<int> bone_tendon;        // (bones) tendon turning this bone, or -1 (rigid)
  std::vector<float> bone_offset;      // (bones x 3) rest end - rest start, model units
  std::vector<float> bone_root_start;  // (bones x 3) rest start, model units (used by roots)
  std::vector<float> bone_rest_frame;  // (bones x 4) w x y z, +x to the rest direction

  // Joint angle w from the target length c through the half-angle identities: cos^2(w/2) =
  // (a+b-c)(a+b+c)/4ab and sin^2(w/2) = (c-a+b)(c+a-b)/4ab. Each factor is linear in c and
  // c is linear in the activation k, so each is interpolated between its rest and limit value,
  // both >= 0: no cancellation near straight or folded joints, no trig.
  std::vector<float> tendon_factor_rest;  // (tendons x 4) the four factors at the rest length
  std::vector<float> tendon_factor_flex;  // (tendons x 4) min length (net >= 0, k = 1) - rest
  std::vector<float> tendon_factor_ext;   // (tendons x 4) max length (net < 0, k = 1) - rest
  // The flexion quaternion is sqrt(hi) * P + sqrt(lo) * Q: with r the rest angle, P = (cos r/2,
  // axis sin r/2) / 2 sqrt(ab) and Q = (sin r/2, -axis cos r/2) / 2 sqrt(ab).
  std::vector<float> tendon_p;            // (tendons x 4) w x y z
  std::vector<float> tendon_q;            // (tendons x 4) w x y z
  // 0, 1 or 2 when the tendon's axis is exactly the x, y or z axis (P and Q are zero but there,
  // as for every bundled tendon; for a swing or twist, the axis): the flexion is then (w, s e_k)
  // and turning q by it takes a shuffle of q; -1 for any other axis.
  std::vector<int> tendon_axis_kind;      // (tendons)
  // Joints of several degrees of freedom (docs/format.md, "Joints"): a bone's tendons turn it
  // one after another, bone_dofs[bone_dof_start[b] + k] for k < bone_dof_count[b], as the rig's.
  std::vector<int> bone_dof_start, bone_dof_count, bone_dofs;
  // (bones) 1 when the bone turns by its one bend alone, as every hinge does (the kernels' hinge
  // path, which they keep exactly as it was); 0 for a rigid bone or a joint of several turns.
  std::vector<char> bone_hinge;
  std::vector<float> bone_cone;           // (bones) half the joint's cone angle, radians; 0: none
  std::vector<char> tendon_linear;        // (tendons) 1: a swing or twist, 0: a bend
  // (tendons x 4) half-angles, radians: a swing's or twist's flexion at full flex (net 1) and at
  // full extension (net -1), halved: the flexion is linear between them; a bend's rest angle
  // halved; 0. (A bend's half-flexion is then rest/2 - atan2(sin w/2, cos w/2), for its cone.)
  std::vector<float> tendon_turn;
  std::vector<float> tendon_axis;         // (tendons x 4) the unit axis x y z, 0
  bool hinges_only = true;                // every bone rigid or a hinge: no ball joints at all
  std::vector<int> tendon_muscle_start;   // (tendons) range into tendon_muscles
  std::vector<int> tendon_muscle_count;   // (tendons)
  std::vector<int> tendon_muscles;        // (muscles) grouped by tendon

  std::vector<float> muscle_sign;              // (muscles) +1 flexes, -1 extends
  std::vector<int> muscle_bone;                // (muscles)
  std::vector<float> muscle_radius;            // (muscles) model units
  std::vector<float> muscle_radius_bulge;      // (muscles) radius * bulge: r = radius + that * a
  std::vector<double> muscle_activation_time;  // (muscles) seconds, 0 = instant
  std::vector<double> muscle_deactivation_time;  // (muscles) seconds, 0 = instant
  std::vector<int> bone_muscle_start;          // (bones) range into bone_muscles
  std::vector<int> bone_muscle_count;          // (bones)
  std::vector<int> bone_muscles;               // (muscles) muscle indices grouped by bone
  // (muscles, as bone_muscles) +1 or -1 when this muscle's side is exactly that of the last
  // muscle before it on the bone that was turned (or its negative: a flexor and its extensor),
  // so one rotation serves both; 0 when it is turned on its own.
  std::vector<float> bone_muscle_side_reuse;

  // The one-character kernel's rotated constants, 12 floats an item: v as x y z 0, then 2v in
  // z x y and in y z x order (0 last), the forms q v q* takes as two cross products.
  std::vector<float> one_offset;  // (bones x 12) bone_offset
  std::vector<float> one_side;    // (muscles x 12) the rig's muscle_side turned by the rest frame
  // The bones breadth first (parents before children, each depth together), so the bones it
  // runs through one after another are independent and overlap in the CPU.
  std::vector<int> one_order;     // (bones)

  // The level kernel (one character, 8 lanes a vector, on CPUs with AVX2): the hierarchy a depth
  // at a time, one lane a bone of that depth, each lane's parent found by a permute of the lanes
  // of the depth above. Only for rigs with at most kLevelLanes bones at every depth (every
  // bundled model); level_fits says whether this rig is one. Per level, kLevelLanes lanes each:
  static constexpr int kLevelLanes = 8;
  bool level_fits = false;
  int level_count = 0, level_taps = 0;  // taps: the most muscles on one tendon
  // Slots: the most degrees of freedom of one joint (1 for a hinge-only rig); slot d of a lane is
  // the d-th turn of its bone's joint.
  int level_slots = 1;
  std::vector<int> level_width;         // (levels)
  std::vector<int> level_dofs;          // (levels) the most turns of a joint of this level
  // (levels x slots) what a slot of this level's joints holds, as bits: 1 a bend, 2 a swing or
  // twist, 4 a turn in a cone (slots 0 and 1), 8 a bend in a cone; a level of hinges (1 in slot
  // 0, level_dofs <= 1) runs exactly the hinge kernel's steps.
  std::vector<int> level_mix;
  // (levels x slots) 0, 1 or 2 when every turn in this slot is about that coordinate axis (either
  // way: tendon_axis_kind), so turning by it is a signed shuffle; -1 otherwise.
  std::vector<int> level_axis;
  std::vector<int> level_bone;          // (levels x lanes) bone, -1 past the width
  std::vector<int> level_parent_lane;   // (levels x lanes) the parent's lane in the level above
  std::vector<char> level_parent_same_lane;  // (levels) every live lane's parent is in its lane
  // Where a lane's results go in the block layout: bone * 3 * kBatchLanes (and * 4), or 1 past
  // the width (lane 1 of the block, which holds no character when this kernel runs).
  std::vector<int> level_offset3, level_offset4;  // (levels x lanes)
  std::vector<float> level_tap_sign;    // (levels x slots x taps x lanes) +1 flex, -1 extend, 0 none
  // Where each muscle's activation goes for the kernel to load a level's taps, and a group's
  // activations, as whole vectors (no gathers): slots of (levels x slots x taps x lanes) and of
  // (groups x 2 x lanes) floats.
  std::vector<int> muscle_tap_slot;     // (muscles)
  std::vector<int> muscle_group_slot;   // (muscles)
  static constexpr int kLevelMaxSlots = 2048;  // each kind; a rig needing more has no level kernel
  static constexpr int kLevelMaxLevels = 64;   // nor one deeper than this
  // (levels x N x lanes) floats: offset (3), root start (3), rest frame (4), twice the offset
  // (3), half the cone angle (1, 0: none).
  static constexpr int kLevelFloats = 14;
  std::vector<float> level_float;
  // (levels x slots x N x lanes) floats, a turn a slot: P (4), Q (4), the rest, flex and ext
  // factors (4 each), tendon_turn's three half-angles (3), the axis (3), and 1 for a swing or
  // twist (0 for a bend). A slot with no turn is a bend with no taps: it holds its rest.
  static constexpr int kDofFloats = 27;
  std::vector<float> level_dof_float;
  // The muscles grouped by their bone's level, up to kLevelLanes a group, each lane a muscle
  // (its first half) and, in the first group_pairs lanes, its antagonist (the second half: a
  // muscle on the same bone whose side is exactly the negative of the first's, or the same).
  std::vector<int> level_group_start;   // (levels + 1) range into the groups
  std::vector<int> level_group_width;   // (groups)
  std::vector<int> group_pairs;         // (groups)
  std::vector<int> group_muscle[2];     // (groups x lanes) muscle of each half, 0 past the width
  std::vector<int> group_lane;          // (groups x lanes) its bone's lane in the level
  std::vector<int> group_level;         // (groups)
  std::vector<char> group_same_lane;    // (groups) every live lane's bone is in its lane
  // (groups x lanes) where a half's muscle goes in the block layout, as level_offset3
  std::vector<int> group_offset1[2], group_offset3[2], group_offset4[2];
  // side turned by the rest frame (3), radius and radius * bulge of each half (4), half the second's
  // sign against the first's (1), and twice the side (3)
  static constexpr int kGroupFloats = 11;
  std::vector<float> group_float;       // (groups x kGroupFloats x lanes)
};

}  // namespace sinew
