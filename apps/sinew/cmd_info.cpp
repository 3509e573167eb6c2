// sinew info FILE: the bone tree, tendons and muscles of a skeleton, or the tracks of a clip.
#include <algorithm>
#include <cstdio>

#include "cli.hpp"
#include "json_out.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::cli {
namespace {

constexpr int kMaxIndent = 24;  // deeper levels print their depth instead of more spaces

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A swing's or twist's "lengths" are turns in radians (rig.hpp), printed in degrees.
double length_unit(const Rig& rig, int t) { return rig.tendon_kind[t] == DofKind::bend ? 1.0 : kRadToDeg; }

// Each joint's degrees of freedom, in the order they turn its bone, and its cone.
void print_joints(const Rig& rig) {
  std::printf("\njoints (degrees of freedom in the order they turn the bone; axes in the rest pose; "
              "angles in degrees):\n");
  for (int b = 0; b < rig.bone_count(); ++b) {
    const int n = rig.bone_dof_count[b];
    if (n == 0) continue;
    std::string cone;
    for (std::size_t c = 0; c < rig.cone_bone.size(); ++c) {
      if (rig.cone_bone[c] == b) cone = ", cone " + format_number(rig.cone_angle[c] * kRadToDeg);
    }
    std::printf("  %s (on %s): %d degree%s of freedom%s\n", rig.bone_id[b].c_str(),
                rig.bone_id[rig.bone_parent[b]].c_str(), n, n == 1 ? "" : "s", cone.c_str());
    for (int k = 0; k < n; ++k) {
      const int t = rig.bone_dofs[rig.bone_dof_start[b] + k];
      const Vec3 a = rig.tendon_axis[t] + Vec3(0.0);
      const DofKind kind = rig.tendon_kind[t];
      std::printf("    %d. %s  %s about (%.3g %.3g %.3g)  %s [%.4g, %.4g]%s\n", k + 1, rig.tendon_id[t].c_str(),
                  kind_name(kind), a.x, a.y, a.z, kind == DofKind::bend ? "joint angle" : "turn",
                  rig.tendon_min_angle[t] * kRadToDeg, rig.tendon_max_angle[t] * kRadToDeg,
                  kind == DofKind::bend ? (", rest " + format_number(rig.tendon_rest_angle[t] * kRadToDeg)).c_str()
                                        : ", rest 0");
    }
  }
}

void print_rig(const Rig& rig, const std::string& path) {
  std::printf("skeleton '%s' (%s): %s, %s, %s\n", escape_controls(rig.name).c_str(), path.c_str(),
              count(rig.bone_count(), "bone").c_str(), count(rig.tendon_count(), "tendon").c_str(),
              count(rig.muscle_count(), "muscle").c_str());

  // Children lists as ranges, then a depth-first walk with an explicit stack (chains may be deep).
  const int n = rig.bone_count();
  std::vector<int> child_count(n + 1, 0), child_start(n + 1, 0), children(n);
  for (int b = 0; b < n; ++b) ++child_count[rig.bone_parent[b] + 1];
  for (int i = 1; i <= n; ++i) child_start[i] = child_start[i - 1] + child_count[i - 1];
  std::vector<int> fill = child_start;
  for (int b = 0; b < n; ++b) children[fill[rig.bone_parent[b] + 1]++] = b;
  std::printf("\nbones (length, model units):\n");
  std::vector<std::pair<int, int>> stack;  // (bone, depth)
  for (int k = child_count[0] - 1; k >= 0; --k) stack.emplace_back(children[child_start[0] + k], 0);
  while (!stack.empty()) {
    const auto [b, depth] = stack.back();
    stack.pop_back();
    const int indent = 2 + 2 * std::min(depth, kMaxIndent);
    const std::string deep = depth > kMaxIndent ? "[depth " + std::to_string(depth) + "] " : "";
    std::string joint;
    for (int k = 0; k < rig.bone_dof_count[b]; ++k) {
      joint += (k ? ", " : "  joint ") + rig.tendon_id[rig.bone_dofs[rig.bone_dof_start[b] + k]];
    }
    std::printf("%*s%s%s  %.4g%s\n", indent, "", deep.c_str(), rig.bone_id[b].c_str(), rig.bone_length[b],
                joint.c_str());
    for (int k = child_count[b + 1] - 1; k >= 0; --k)
      stack.emplace_back(children[child_start[b + 1] + k], depth + 1);
  }

  print_joints(rig);

  std::printf("\ntendons (angles in degrees; a bend's lengths in model units, a swing's or twist's "
              "\"length\" its turn):\n");
  for (int t = 0; t < rig.tendon_count(); ++t) {
    const Vec3 a = rig.tendon_axis[t] + Vec3(0.0);  // + 0 prints -0 as 0
    std::printf("  %s: %s -> %s  %s  rest %.4g  limits [%.4g, %.4g]  length rest %.4g range [%.4g, "
                "%.4g]  axis (%.3g %.3g %.3g)\n",
                rig.tendon_id[t].c_str(), rig.bone_id[rig.tendon_start[t]].c_str(),
                rig.bone_id[rig.tendon_end[t]].c_str(), kind_name(rig.tendon_kind[t]),
                rig.tendon_rest_angle[t] * kRadToDeg, rig.tendon_min_angle[t] * kRadToDeg,
                rig.tendon_max_angle[t] * kRadToDeg, length_unit(rig, t) * rig.tendon_rest_length[t],
                length_unit(rig, t) * rig.tendon_min_length[t], length_unit(rig, t) * rig.tendon_max_length[t],
                a.x, a.y, a.z);
  }

  std::printf("\nmuscles:\n");
  for (int m = 0; m < rig.muscle_count(); ++m) {
    std::printf("  %s: %s  bone %s  tendon %s  radius %.3g  bulge %.3g  activation %.3g s  "
                "deactivation %.3g s\n",
                rig.muscle_id[m].c_str(), rig.muscle_sign[m] > 0 ? "flex" : "extend",
                rig.bone_id[rig.muscle_bone[m]].c_str(), rig.tendon_id[rig.muscle_tendon[m]].c_str(),
                rig.muscle_radius[m], rig.muscle_bulge[m], rig.muscle_activation_time[m],
                rig.muscle_deactivation_time[m]);
  }
}

void print_clip(const ClipDesc& clip, const std::string& path) {
  double last = 0.0;
  for (const TrackDesc& t : clip.tracks)
    if (!t.keys.empty()) last = std::max(last, t.keys.back().time.value);
  const double duration = clip.duration.value.value_or(last);
  std::printf("animation '%s' (%s): %s, %g s%s\n", escape_controls(clip.name.value).c_str(), path.c_str(),
              count(static_cast<long long>(clip.tracks.size()), "track").c_str(), duration,
              clip.loop.value ? ", loops" : "");
  static const char* kInterp[] = {"linear", "step", "smooth"};
  for (const TrackDesc& t : clip.tracks) {
    double lo = 1.0, hi = 0.0;
    for (const KeyDesc& k : t.keys) lo = std::min(lo, k.value.value), hi = std::max(hi, k.value.value);
    std::printf("  %s: %s, %s, %g to %g s, values %g to %g\n", t.muscle.value.c_str(),
                count(static_cast<long long>(t.keys.size()), "key").c_str(), kInterp[static_cast<int>(t.interpolation.value)],
                t.keys.front().time.value, t.keys.back().time.value, lo, hi);
  }
}

}  // namespace

Runner add_info(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print a skeleton's bone tree, its joints' degrees of freedom (kind, axis, limits, "
              "cone), tendons (kind, rest angle, limits, rest length and range) and muscles, or a "
              "clip's tracks.");
  cmd->add_option("file", *file, "Skeleton or animation XML file")->required()->type_name("FILE");
  return [file] {
    Result<std::string> text = read_text_file(*file);
    if (!text) throw InputError(text.errors());
    Result<CheckedXml> checked = check_xml(text.value(), *file);
    if (!checked) throw InputError(checked.errors());
    if (checked->rig) {
      print_rig(*checked->rig, *file);
    } else {
      print_clip(*checked->clip, *file);
    }
    return kExitOk;
  };
}

}  // namespace sinew::cli
