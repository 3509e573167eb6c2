#include "joints.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace sinew {
namespace {

constexpr double kParallelTolerance = 1e-3;  // |a x b| below this: two axes are parallel

std::string line_of(SourceLoc loc) {
  return loc.line > 0 ? " (line " + std::to_string(loc.line) + ")" : "";
}

}  // namespace

void assemble_joints(Rig& rig, std::span<const TendonDesc* const> desc, std::span<const char> failed,
                     const std::string& source, Diagnostics& errors) {
  const int nb = rig.bone_count(), nt = rig.tendon_count();
  auto error = [&](SourceLoc loc, std::string message) {
    errors.push_back({source, loc, std::move(message)});
  };
  // Each bone's bends and swings as declared, then its twist.
  std::vector<std::vector<int>> joint(nb);
  for (int pass = 0; pass < 2; ++pass) {
    for (int t = 0; t < nt; ++t) {
      if ((rig.tendon_kind[t] == DofKind::twist) == (pass == 1)) joint[rig.tendon_end[t]].push_back(t);
    }
  }
  rig.bone_tendon.assign(nb, -1);
  rig.bone_dof_start.assign(nb, 0);
  rig.bone_dof_count.assign(nb, 0);
  rig.bone_dofs.clear();
  rig.cone_bone.clear();
  rig.cone_angle.clear();
  for (int b = 0; b < nb; ++b) {
    std::vector<int>& dofs = joint[b];
    if (dofs.empty() || failed[b]) {
      rig.bone_dof_start[b] = static_cast<int>(rig.bone_dofs.size());
      continue;
    }
    const std::string bone = "'" + rig.bone_id[b] + "'";
    std::vector<int> bends, twists;
    for (int t : dofs) (rig.tendon_kind[t] == DofKind::twist ? twists : bends).push_back(t);
    bool good = true;
    if (dofs.size() > 3) {
      std::vector<int> declared = dofs;
      std::sort(declared.begin(), declared.end());
      const TendonDesc& d = *desc[declared[3]];
      error(d.loc, "tendon '" + d.id.value + "' gives joint " + bone + " a fourth degree of "
                   "freedom; a joint takes at most three (two bends and a twist): remove one");
      good = false;
    } else if (bends.size() > 2) {
      const TendonDesc& d = *desc[bends[2]];
      error(d.loc, "tendon '" + d.id.value + "' gives joint " + bone + " a third bend; a joint "
                   "bends about at most two axes (the third turn is its twist, kind=\"twist\")");
      good = false;
    } else if (twists.size() > 1) {
      const TendonDesc& d = *desc[twists[1]];
      error(d.loc, "tendon '" + d.id.value + "' gives joint " + bone + " a second twist, after '" +
                   desc[twists[0]]->id.value + "'" + line_of(desc[twists[0]]->loc) +
                   "; a bone turns about its own axis once: remove one");
      good = false;
    }
    if (good && bends.size() == 2) {
      // A swing's axis as it will be settled: square to the child bone.
      const Vec3 v = glm::normalize(rig.bone_rest_end[b] - rig.bone_rest_start[b]);
      auto settled = [&](int t) {
        const Vec3 a = rig.tendon_axis[t];
        return rig.tendon_kind[t] == DofKind::swing ? glm::normalize(a - glm::dot(a, v) * v) : a;
      };
      const Vec3 a1 = settled(bends[0]), a2 = settled(bends[1]);
      if (glm::length(glm::cross(a1, a2)) < kParallelTolerance) {
        const TendonDesc& d = *desc[bends[1]];
        error(d.axis.value ? d.axis.loc : d.loc,
              "tendons '" + desc[bends[0]]->id.value + "' and '" + d.id.value + "' bend joint " +
                  bone + " about parallel axes, which is one bend twice: make the second a "
                  "kind=\"swing\" with an axis across the first (or remove it)");
        good = false;
      }
    }
    const TendonDesc* cone = nullptr;
    for (int t : bends) {
      const TendonDesc& d = *desc[t];
      if (!d.cone.value) continue;
      if (cone) {
        error(d.cone.loc, "joint " + bone + " has a cone already, on tendon '" + cone->id.value +
                              "'" + line_of(cone->cone.loc) + "; give it once");
        good = false;
      } else {
        cone = &d;
      }
    }
    if (good && cone && bends.size() != 2) {
      error(cone->cone.loc, "tendon '" + cone->id.value + "' gives joint " + bone +
                                " a cone, but the joint has one bend; a cone holds two bends "
                                "together: add a second bend or swing, or remove cone");
      good = false;
    }
    rig.bone_dof_start[b] = static_cast<int>(rig.bone_dofs.size());
    if (!good) continue;
    rig.bone_dof_count[b] = static_cast<int>(dofs.size());
    rig.bone_tendon[b] = dofs[0];
    rig.bone_dofs.insert(rig.bone_dofs.end(), dofs.begin(), dofs.end());
    if (cone) {
      rig.cone_bone.push_back(b);
      rig.cone_angle.push_back(*cone->cone.value * kDegToRad);
    }
  }
}

void settle_turn_axes(Rig& rig) {
  for (int t = 0; t < rig.tendon_count(); ++t) {
    if (rig.tendon_kind[t] == DofKind::bend) continue;
    const int e = rig.tendon_end[t];
    const Vec3 v = glm::normalize(rig.bone_rest_end[e] - rig.bone_rest_start[e]);
    const Vec3 a = rig.tendon_axis[t];
    rig.tendon_axis[t] = rig.tendon_kind[t] == DofKind::twist ? v : glm::normalize(a - glm::dot(a, v) * v);
  }
}

}  // namespace sinew
