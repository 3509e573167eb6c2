// A joint's degrees of freedom taken together (docs/format.md, "Joints"): the compiler's rules
// that span a bone's tendons rather than one tendon.
#pragma once

#include <span>
#include <string>

#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"

namespace sinew {

// Groups each bone's tendons into its joint (rig.bone_dof_*, bone_tendon), in the order they
// turn it, checks the joint-wide rules (at most three degrees of freedom, two bends and one
// twist; bends about axes that are not parallel; a cone only on a joint with two bends, given
// once) and builds the rig's cones. desc[t] is what tendon t was read from; a joint whose
// failed[b] is set (one of its tendons has its own error) is left unchecked. Appends errors.
void assemble_joints(Rig& rig, std::span<const TendonDesc* const> desc, std::span<const char> failed,
                     const std::string& source, Diagnostics& errors);

// Once the rest pose is final: a twist's axis is its end bone's rest direction, a swing's its
// given axis made square to that direction.
void settle_turn_axes(Rig& rig);

}  // namespace sinew
