#include "sinew/rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace sinew {
namespace {

// Tolerances of the format (docs/format.md).
constexpr double kJoinTolerance = 1e-6;      // a child's start vs its parent's end, model units
constexpr double kStraightTolerance = 1e-3;  // |u x v| / (|u||v|) below this is straight
constexpr double kAxisTolerance = 1e-3;      // |dot(axis, bone direction)| allowed
constexpr double kMinLength = 1e-9;          // shorter bones are zero-length
constexpr double kAngleSlack = 1e-6;         // degrees, rest angle vs limits

std::string vec_str(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%g %g %g", v.x + 0.0, v.y + 0.0, v.z + 0.0);  // no "-0"
  return buf;
}

std::string num_str(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Coordinates beyond this would overflow the squares and products of the solver.
constexpr double kMaxCoordinate = 1e9;  // model units

bool in_range(const Vec3& v) {
  return finite(v) && std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate &&
         std::abs(v.z) <= kMaxCoordinate;
}

class Compiler {
 public:
  explicit Compiler(const SkeletonDesc& d) : d_(d) {}

  Result<std::shared_ptr<const Rig>> run() {
    if (d_.name.value.empty()) error(d_.name.loc, "the skeleton needs a name: add name=\"...\"");
    rig_.name = d_.name.value;
    bones();
    tendons();
    muscles();
    if (!errors_.empty()) return errors_;
    group_muscles_by_tendon();
    return std::shared_ptr<const Rig>(std::make_shared<Rig>(std::move(rig_)));
  }

 private:
  void error(SourceLoc loc, std::string message) {
    errors_.push_back({d_.source, loc, std::move(message)});
  }

  static std::string line_of(SourceLoc loc) {
    return loc.line > 0 ? " (line " + std::to_string(loc.line) + ")" : "";
  }

  void bones() {
    for (const BoneDesc& b : d_.bones) {
      all_bone_ids_.push_back(b.id.value);
      bone_decl_.emplace(b.id.value, b.id.loc);
    }
    std::unordered_map<std::string, SourceLoc> seen;
    for (std::size_t k = 0; k < d_.bones.size(); ++k) {
      const BoneDesc& b = d_.bones[k];
      bool good = true;
      if (b.id.value.empty()) {
        error(b.id.loc, "a bone needs a non-empty id");
        good = false;
      } else if (auto [it, fresh] = seen.emplace(b.id.value, b.id.loc); !fresh) {
        error(b.id.loc, "duplicate bone id '" + b.id.value + "', first declared" +
                            line_of(it->second) + "; bone ids must be unique");
        continue;  // keep the first one as the referent
      }
      int parent = -1;
      if (!b.parent.value.empty()) {
        if (b.parent.value == b.id.value) {
          error(b.parent.loc, "bone '" + b.id.value + "' is its own parent");
          good = false;
        } else {
          parent = rig_.bone_index.find(b.parent.value);
          if (parent < 0) {
            report_bad_parent(k);
            good = false;
          }
        }
      }
      Vec3 start{0.0};
      if (parent < 0 && b.parent.value.empty()) {
        if (!b.start.value) {
          error(b.loc, "root bone '" + b.id.value +
                           "' needs start=\"x y z\" (or a parent=\"...\" to start from)");
          good = false;
        } else {
          start = *b.start.value;
        }
      } else if (parent >= 0) {
        start = rig_.bone_rest_end[parent];
        if (b.start.value && glm::length(*b.start.value - start) > kJoinTolerance) {
          error(b.start.loc, "bone '" + b.id.value + "' starts at (" + vec_str(*b.start.value) +
                                 ") but its parent '" + b.parent.value + "' ends at (" +
                                 vec_str(start) +
                                 "); a child bone starts where its parent ends: remove start or "
                                 "set it to \"" + vec_str(start) + "\"");
          good = false;
        }
      }
      if (b.start.value && !in_range(*b.start.value)) {
        error(b.start.loc, "start must be three finite numbers within +-1e9 model units");
        good = false;
      }
      if (!in_range(b.end.value)) {
        error(b.end.loc, "end must be three finite numbers within +-1e9 model units");
        good = false;
      }
      const double length = glm::length(b.end.value - start);
      if (good && !(length > kMinLength)) {
        error(b.end.loc, "bone '" + b.id.value + "' has zero length: its end (" +
                             vec_str(b.end.value) + ") equals its start; move the end");
        good = false;
      }
      if (b.id.value.empty()) continue;
      const int index = rig_.bone_count();
      rig_.bone_index.add(b.id.value, index);
      rig_.bone_id.push_back(b.id.value);
      rig_.bone_parent.push_back(parent);
      rig_.bone_tendon.push_back(-1);
      rig_.bone_rest_start.push_back(start);
      rig_.bone_rest_end.push_back(b.end.value);
      rig_.bone_length.push_back(good ? length : 0.0);
      rig_.bone_rest_frame.push_back(
          good ? shortest_arc(Vec3(1, 0, 0), (b.end.value - start) / length) : Quat(1, 0, 0, 0));
      bone_good_.push_back(good);
    }
  }

  // The parent is unknown or declared later: say which, and name a cycle if there is one.
  void report_bad_parent(std::size_t k) {
    const BoneDesc& b = d_.bones[k];
    std::unordered_map<std::string, std::string> parent_of;
    for (const BoneDesc& x : d_.bones) parent_of.emplace(x.id.value, x.parent.value);
    if (parent_of.count(b.parent.value) == 0) {
      error(b.parent.loc, "unknown parent bone '" + b.parent.value + "'" +
                              did_you_mean(b.parent.value, all_bone_ids_));
      return;
    }
    // Walk up from the parent; coming back to this bone is a cycle.
    std::string chain = b.id.value;
    std::string at = b.parent.value;
    for (std::size_t steps = 0; steps <= d_.bones.size() && !at.empty(); ++steps) {
      chain += " -> " + at;
      if (at == b.id.value) {
        error(b.parent.loc, "parent cycle: " + chain + "; a bone cannot be its own ancestor");
        return;
      }
      const auto it = parent_of.find(at);
      if (it == parent_of.end()) break;
      at = it->second;
      if (chain.size() > 400) break;  // long chains: the plain message below is enough
    }
    error(b.parent.loc, "parent bone '" + b.parent.value + "' is declared later" +
                            line_of(bone_decl_.at(b.parent.value)) +
                            "; declare a parent before its children");
  }

  void tendons() {
    std::vector<std::string> ids;
    for (const TendonDesc& t : d_.tendons) ids.push_back(t.id.value);
    std::unordered_map<std::string, SourceLoc> seen;
    std::map<std::pair<int, int>, const TendonDesc*> pairs;
    for (const TendonDesc& t : d_.tendons) {
      if (t.id.value.empty()) {
        error(t.id.loc, "a tendon needs a non-empty id");
        continue;
      }
      if (auto [it, fresh] = seen.emplace(t.id.value, t.id.loc); !fresh) {
        error(t.id.loc, "duplicate tendon id '" + t.id.value + "', first declared" +
                            line_of(it->second) + "; tendon ids must be unique");
        continue;
      }
      const std::string name = "tendon '" + t.id.value + "'";
      bool good = true;
      const int s = lookup_bone(t.start, name + " start");
      const int e = lookup_bone(t.end, name + " end");
      good = s >= 0 && e >= 0;
      if (good && rig_.bone_parent[e] != s) {
        const int p = rig_.bone_parent[e];
        error(t.end.loc, name + " joins '" + t.start.value + "' and '" + t.end.value +
                             "', but '" + t.end.value + "' is " +
                             (p < 0 ? std::string("a root bone")
                                    : "a child of '" + rig_.bone_id[p] + "'") +
                             "; a tendon's end bone must be a child of its start bone");
        good = false;
      }
      if (good) {
        if (auto [it, fresh] = pairs.emplace(std::pair{s, e}, &t); !fresh) {
          error(t.loc, "bones '" + t.start.value + "' and '" + t.end.value +
                           "' are already joined by tendon '" + it->second->id.value + "'" +
                           line_of(it->second->loc) + "; a bone pair takes at most one tendon");
          good = false;
        }
      }
      good &= check_range(t.origin, 0.0, 1.0, true, false, name + " origin");
      good &= check_range(t.insertion, 0.0, 1.0, false, true, name + " insertion");
      good &= check_range(t.min_angle, 0.0, 180.0, true, true, name + " min_angle");
      good &= check_range(t.max_angle, 0.0, 180.0, true, true, name + " max_angle");
      if (good && !(t.min_angle.value < t.max_angle.value)) {
        error(t.min_angle.loc, name + " min_angle (" + num_str(t.min_angle.value) +
                                   ") must be less than max_angle (" +
                                   num_str(t.max_angle.value) + ")");
        good = false;
      }
      if (t.axis.value && (!finite(*t.axis.value) || glm::length(*t.axis.value) < 1e-12)) {
        error(t.axis.loc, name + " axis must be a nonzero vector of three finite numbers");
        good = false;
      }
      if (!good || !bone_good_[s] || !bone_good_[e]) {
        tendon_ok_.emplace(t.id.value, false);
        continue;
      }
      add_tendon(t, s, e);
    }
  }

  int lookup_bone(const Attr<std::string>& ref, const std::string& what) {
    if (ref.value.empty()) {
      error(ref.loc, what + " needs a bone id");
      return -1;
    }
    const int i = rig_.bone_index.find(ref.value);
    if (i < 0) error(ref.loc, "unknown bone '" + ref.value + "' in " + what +
                                  did_you_mean(ref.value, all_bone_ids_));
    return i;
  }

  bool check_range(const Attr<double>& x, double lo, double hi, bool lo_closed, bool hi_closed,
                   const std::string& what) {
    const double v = x.value;
    const bool ok = std::isfinite(v) && (lo_closed ? v >= lo : v > lo) &&
                    (hi_closed ? v <= hi : v < hi);
    if (!ok) {
      error(x.loc, what + " is " + num_str(v) + "; it must lie in " + (lo_closed ? "[" : "(") +
                       num_str(lo) + ", " + num_str(hi) + (hi_closed ? "]" : ")"));
    }
    return ok;
  }

  void add_tendon(const TendonDesc& t, int s, int e) {
    const std::string name = "tendon '" + t.id.value + "'";
    const Vec3 joint = rig_.bone_rest_start[e];
    const Vec3 u = rig_.bone_rest_start[s] - joint;
    const Vec3 v = rig_.bone_rest_end[e] - joint;
    const Vec3 un = glm::normalize(u), vn = glm::normalize(v);
    const Vec3 cross = glm::cross(un, vn);
    const bool straight = glm::length(cross) < kStraightTolerance;
    const double rest = angle_between(un, vn);
    bool good = true;
    Vec3 axis{0.0};
    if (straight) {
      if (!t.axis.value) {
        error(t.loc, name + " joins bones that are " + (glm::dot(un, vn) < 0 ? "straight" : "folded") +
                         " in the rest pose, so its hinge axis is ambiguous: add axis=\"x y z\" "
                         "perpendicular to both bones (for example \"" +
                         vec_str(any_perpendicular(vn)) + "\")");
        good = false;
      } else {
        axis = glm::normalize(*t.axis.value);
        good = check_perpendicular(t, axis, un, t.start.value) &&
               check_perpendicular(t, axis, vn, t.end.value);
        // Exactly perpendicular to the end bone, so a turn about it moves the angle exactly.
        axis = glm::normalize(axis - glm::dot(axis, vn) * vn);
      }
    } else {
      axis = -glm::normalize(cross);
      if (t.axis.value) {
        const Vec3 given = glm::normalize(*t.axis.value);
        if (!check_perpendicular(t, given, un, t.start.value) ||
            !check_perpendicular(t, given, vn, t.end.value)) {
          good = false;
        } else if (glm::dot(given, axis) < 0) {
          error(t.axis.loc, name + " axis (" + vec_str(*t.axis.value) +
                                ") would bend the joint backwards: flexion must continue the "
                                "rest bend; use \"" + vec_str(axis) + "\" or leave axis out");
          good = false;
        }
      }
    }
    const double lo = t.min_angle.value * kDegToRad, hi = t.max_angle.value * kDegToRad;
    const double rest_deg = rest * kRadToDeg;
    if (rest_deg < t.min_angle.value - kAngleSlack || rest_deg > t.max_angle.value + kAngleSlack) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.4g", rest_deg);
      error(rest_deg < t.min_angle.value ? t.min_angle.loc : t.max_angle.loc,
            name + " rest angle is " + buf + " degrees, outside its limits [" +
                num_str(t.min_angle.value) + ", " + num_str(t.max_angle.value) +
                "]; widen the limits or change the rest pose");
      good = false;
    }
    if (!good) {
      tendon_ok_.emplace(t.id.value, false);
      return;
    }
    const double clamped_rest = std::clamp(rest, lo, hi);
    const double a = (1.0 - t.origin.value) * rig_.bone_length[s];
    const double b = t.insertion.value * rig_.bone_length[e];
    const int index = rig_.tendon_count();
    rig_.tendon_index.add(t.id.value, index);
    tendon_ok_.emplace(t.id.value, true);
    rig_.bone_tendon[e] = index;
    rig_.tendon_id.push_back(t.id.value);
    rig_.tendon_start.push_back(s);
    rig_.tendon_end.push_back(e);
    rig_.tendon_axis.push_back(axis);
    rig_.tendon_a.push_back(a);
    rig_.tendon_b.push_back(b);
    rig_.tendon_origin.push_back(t.origin.value);
    rig_.tendon_insertion.push_back(t.insertion.value);
    rig_.tendon_rest_angle.push_back(clamped_rest);
    rig_.tendon_min_angle.push_back(lo);
    rig_.tendon_max_angle.push_back(hi);
    rig_.tendon_rest_length.push_back(side_by_angle(a, b, clamped_rest));
    rig_.tendon_min_length.push_back(side_by_angle(a, b, lo));
    rig_.tendon_max_length.push_back(side_by_angle(a, b, hi));
  }

  static double angle_between(const Vec3& a, const Vec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
  }

  bool check_perpendicular(const TendonDesc& t, const Vec3& axis, const Vec3& dir,
                           const std::string& bone) {
    const double d = glm::dot(axis, dir);
    if (std::abs(d) <= kAxisTolerance) return true;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", d);
    error(t.axis.loc, "tendon '" + t.id.value + "' axis (" + vec_str(*t.axis.value) +
                          ") is not perpendicular to bone '" + bone + "' (cosine " + buf +
                          "); a hinge axis must be perpendicular to both bones");
    return false;
  }

  void muscles() {
    std::vector<std::string> tendon_ids;
    for (const TendonDesc& t : d_.tendons) tendon_ids.push_back(t.id.value);
    std::unordered_map<std::string, SourceLoc> seen;
    for (const MuscleDesc& m : d_.muscles) {
      if (m.id.value.empty()) {
        error(m.id.loc, "a muscle needs a non-empty id");
        continue;
      }
      if (auto [it, fresh] = seen.emplace(m.id.value, m.id.loc); !fresh) {
        error(m.id.loc, "duplicate muscle id '" + m.id.value + "', first declared" +
                            line_of(it->second) + "; muscle ids must be unique");
        continue;
      }
      const std::string name = "muscle '" + m.id.value + "'";
      bool good = true;
      const int bone = lookup_bone(m.bone, name + " bone");
      int tendon = -1;
      const auto tk = tendon_ok_.find(m.tendon.value);
      if (m.tendon.value.empty()) {
        error(m.tendon.loc, name + " needs a tendon id");
        good = false;
      } else if (tk == tendon_ok_.end()) {
        error(m.tendon.loc, "unknown tendon '" + m.tendon.value + "' in " + name +
                                did_you_mean(m.tendon.value, tendon_ids));
        good = false;
      } else if (!tk->second) {
        good = false;  // the tendon's own error is reported already
      } else {
        tendon = rig_.tendon_index.find(m.tendon.value);
      }
      if (bone >= 0 && tendon >= 0 && bone != rig_.tendon_start[tendon] &&
          bone != rig_.tendon_end[tendon]) {
        error(m.bone.loc, name + " is on bone '" + m.bone.value + "', which tendon '" +
                              m.tendon.value + "' does not span (it joins '" +
                              rig_.bone_id[rig_.tendon_start[tendon]] + "' and '" +
                              rig_.bone_id[rig_.tendon_end[tendon]] +
                              "'); put the muscle on one of those bones");
        good = false;
      }
      if (!(std::isfinite(m.radius.value) && m.radius.value > 0)) {
        error(m.radius.loc, name + " radius is " + num_str(m.radius.value) + "; it must be > 0");
        good = false;
      }
      good &= non_negative(m.bulge, name + " bulge");
      good &= non_negative(m.activation_time, name + " activation_time");
      good &= non_negative(m.deactivation_time, name + " deactivation_time");
      if (!good || bone < 0 || tendon < 0) {
        continue;
      }
      const int index = rig_.muscle_count();
      rig_.muscle_index.add(m.id.value, index);
      rig_.muscle_id.push_back(m.id.value);
      rig_.muscle_bone.push_back(bone);
      rig_.muscle_tendon.push_back(tendon);
      rig_.muscle_sign.push_back(m.action.value == MuscleAction::flex ? 1.0 : -1.0);
      rig_.muscle_radius.push_back(m.radius.value);
      rig_.muscle_bulge.push_back(m.bulge.value);
      rig_.muscle_activation_time.push_back(m.activation_time.value);
      rig_.muscle_deactivation_time.push_back(m.deactivation_time.value);
    }
  }

  bool non_negative(const Attr<double>& x, const std::string& what) {
    if (std::isfinite(x.value) && x.value >= 0) return true;
    error(x.loc, what + " is " + num_str(x.value) + "; it must be >= 0");
    return false;
  }

  void group_muscles_by_tendon() {
    const int nt = rig_.tendon_count();
    rig_.tendon_muscle_count.assign(nt, 0);
    rig_.tendon_muscle_start.assign(nt, 0);
    for (int t : rig_.muscle_tendon) ++rig_.tendon_muscle_count[t];
    for (int t = 1; t < nt; ++t)
      rig_.tendon_muscle_start[t] = rig_.tendon_muscle_start[t - 1] + rig_.tendon_muscle_count[t - 1];
    std::vector<int> fill = rig_.tendon_muscle_start;
    rig_.tendon_muscles.assign(rig_.muscle_count(), 0);
    for (int m = 0; m < rig_.muscle_count(); ++m) rig_.tendon_muscles[fill[rig_.muscle_tendon[m]]++] = m;
  }

  const SkeletonDesc& d_;
  Rig rig_;
  Diagnostics errors_;
  std::vector<std::string> all_bone_ids_;
  std::unordered_map<std::string, SourceLoc> bone_decl_;
  std::vector<bool> bone_good_;
  std::unordered_map<std::string, bool> tendon_ok_;
};

}  // namespace

Result<std::shared_ptr<const Rig>> compile(const SkeletonDesc& desc) { return Compiler(desc).run(); }

}  // namespace sinew
