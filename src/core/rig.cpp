#include "sinew/core/rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "sinew/core/limits.hpp"
#include "joints.hpp"

namespace sinew {
namespace {

// Tolerances of the format (docs/format.md).
constexpr double kJoinTolerance = 1e-6;      // a child's start vs its parent's end, model units
constexpr double kStraightTolerance = 1e-3;  // |u x v| / (|u||v|) below this is straight
constexpr double kAxisTolerance = 1e-3;      // |dot(axis, bone direction)| allowed; also the
                                             // distance a given axis may lie from the implied one
constexpr double kMinLength = limits::kMinBoneLength;  // shorter bones are zero-length
constexpr double kMaxCoordinate = limits::kMaxCoordinate;  // beyond this products could overflow
constexpr double kAngleSlack = 1e-6;         // degrees, rest angle vs limits
constexpr double kMinAttachment = 1e-6;      // attachments closer to the joint (as a fraction of
                                             // the bone) make the law of cosines ill-conditioned

std::string vec_str(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.10g %.10g %.10g", v.x + 0.0, v.y + 0.0, v.z + 0.0);  // no "-0"
  return buf;
}

std::string num_str(double x) { return format_number(x); }

bool in_range(const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(v[i]) <= kMaxCoordinate)) return false;  // also false for NaN
  }
  return true;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

const char* kind_name(DofKind k) {
  return k == DofKind::bend ? "bend" : k == DofKind::swing ? "swing" : "twist";
}

std::string line_of(SourceLoc loc) {
  return loc.line > 0 ? " (line " + std::to_string(loc.line) + ")" : "";
}

class Compiler {
 public:
  explicit Compiler(const SkeletonDesc& d) : d_(d) {}

  Result<std::shared_ptr<const Rig>> run() {
    if (d_.name.value.empty()) error(d_.name.loc, "the skeleton needs a name: add name=\"...\"");
    rig_.name = d_.name.value;
    bones();
    tendons();
    mark_failed_joints();
    assemble_joints(rig_, tendon_desc_, joint_failed_, d_.source, errors_);
    muscles();
    if (!errors_.empty()) return errors_;
    straighten();
    settle_turn_axes(rig_);
    group_muscles_by_tendon();
    muscle_sides();
    return std::shared_ptr<const Rig>(std::make_shared<Rig>(std::move(rig_)));
  }

 private:
  void error(SourceLoc loc, std::string message) {
    errors_.push_back({d_.source, loc, std::move(message)});
  }

  // " (did you mean ...?)" within a bounded budget: each search scans every ID.
  std::string suggest(const std::string& name, const std::vector<std::string>& ids) {
    return suggester_.did_you_mean(name, ids);
  }

  void bones() {
    for (const BoneDesc& b : d_.bones) {
      all_bone_ids_.push_back(b.id.value);
      bone_decl_.emplace(b.id.value, b.id.loc);
    }
    std::unordered_map<std::string, SourceLoc> seen;
    for (std::size_t k = 0; k < d_.bones.size(); ++k) {
      const BoneDesc& b = d_.bones[k];
      if (b.id.value.empty()) {
        if (!b.broken) error(b.id.loc, "a bone needs a non-empty id");
        continue;
      }
      if (auto [it, fresh] = seen.emplace(b.id.value, b.id.loc); !fresh) {
        error(b.id.loc, "duplicate bone id '" + b.id.value + "', first declared" +
                            line_of(it->second) + "; bone ids must be unique");
        continue;  // the first one stays the referent
      }
      // A bone whose geometry is unknown (its own error, or its parent's) is kept so that
      // references to it resolve, but nothing geometric is checked or derived from it.
      bool good = !b.broken;
      int parent = -1;
      if (!b.parent.value.empty()) {
        parent = b.parent.value == b.id.value ? -1 : rig_.bone_index.find(b.parent.value);
        if (parent < 0 && !b.broken) {
          if (b.parent.value == b.id.value) {
            error(b.parent.loc, "bone '" + b.id.value + "' is its own parent");
          } else {
            report_bad_parent(b);
          }
        }
        if (parent < 0 || !bone_good_[parent]) good = false;
      }
      Vec3 start{0.0};
      if (good && parent < 0) {
        if (!b.start.value) {
          error(b.loc, "root bone '" + b.id.value +
                           "' needs start=\"x y z\" (or a parent=\"...\" to start from)");
          good = false;
        } else {
          start = *b.start.value;
        }
      } else if (good) {
        start = rig_.bone_rest_end[parent];
        if (b.start.value && !(glm::length(*b.start.value - start) <= kJoinTolerance)) {
          error(b.start.loc, "bone '" + b.id.value + "' starts at (" + vec_str(*b.start.value) +
                                 ") but its parent '" + b.parent.value + "' ends at (" +
                                 vec_str(start) +
                                 "); a child bone starts where its parent ends: remove start or "
                                 "set it to \"" + vec_str(start) + "\"");
          good = false;
        }
      }
      if (good && b.start.value && !in_range(*b.start.value)) {
        error(b.start.loc, "start must be three finite numbers within +-1e9 model units");
        good = false;
      }
      if (good && !in_range(b.end.value)) {
        error(b.end.loc, "end must be three finite numbers within +-1e9 model units");
        good = false;
      }
      if (b.radius.value && !(*b.radius.value > 0 && *b.radius.value <= kMaxCoordinate)) {
        error(b.radius.loc, "bone '" + b.id.value + "' radius is " + num_str(*b.radius.value) +
                                "; it must be > 0 and at most 1e9 model units, or left out to "
                                "take its muscles' thickness");
        good = false;
      }
      const double length = good ? glm::length(b.end.value - start) : 0.0;
      if (good && !(length > kMinLength)) {
        error(b.end.loc, "bone '" + b.id.value + "' has zero length: its end (" +
                             vec_str(b.end.value) + ") is within 1e-9 of its start (" +
                             vec_str(start) + "); move the end");
        good = false;
      }
      rig_.bone_index.add(b.id.value, rig_.bone_count());
      rig_.bone_id.push_back(b.id.value);
      rig_.bone_parent.push_back(parent);
      rig_.bone_tendon.push_back(-1);
      rig_.bone_rest_start.push_back(start);
      rig_.bone_rest_end.push_back(good ? b.end.value : start);
      rig_.bone_length.push_back(length);
      rig_.bone_radius.push_back(good && b.radius.value ? *b.radius.value : 0.0);
      rig_.bone_rest_frame.push_back(
          good ? shortest_arc(Vec3(1, 0, 0), (b.end.value - start) / length) : Quat(1, 0, 0, 0));
      bone_good_.push_back(good);
      straighten_.emplace_back(1, 0, 0, 0);
    }
  }

  // The parent is unknown or declared later: say which, and name a cycle if there is one.
  void report_bad_parent(const BoneDesc& b) {
    if (parent_of_.empty()) {
      for (const BoneDesc& x : d_.bones) parent_of_.emplace(x.id.value, x.parent.value);
    }
    if (parent_of_.count(b.parent.value) == 0) {
      error(b.parent.loc, "unknown parent bone '" + b.parent.value + "'" +
                              suggest(b.parent.value, all_bone_ids_));
      return;
    }
    // Walk up from the parent; coming back to this bone is a cycle.
    std::string chain = b.id.value;
    std::string at = b.parent.value;
    for (int steps = 0; steps < 16 && !at.empty(); ++steps) {
      chain += " -> " + at;
      if (at == b.id.value) {
        error(b.parent.loc, "parent cycle: " + chain + "; a bone cannot be its own ancestor");
        return;
      }
      const auto it = parent_of_.find(at);
      if (it == parent_of_.end()) break;
      at = it->second;
    }
    error(b.parent.loc, "parent bone '" + b.parent.value + "' is declared later" +
                            line_of(bone_decl_.at(b.parent.value)) +
                            "; declare a parent before its children");
  }

  int lookup_bone(const Attr<std::string>& ref, const std::string& what) {
    if (ref.value.empty()) {
      error(ref.loc, what + " needs a bone id");
      return -1;
    }
    const int i = rig_.bone_index.find(ref.value);
    if (i < 0) {
      error(ref.loc, "unknown bone '" + ref.value + "' in " + what + suggest(ref.value, all_bone_ids_));
    }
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

  bool attachment_clear_of_joint(const Attr<double>& x, double fraction_from_joint, const std::string& what) {
    if (fraction_from_joint >= kMinAttachment) return true;
    error(x.loc, what + " is " + num_str(x.value) + ", within 1e-6 of the bone's length from the "
                     "joint; the tendon needs some lever: move it away from the joint");
    return false;
  }

  void tendons() {
    std::unordered_map<std::string, SourceLoc> seen;
    for (const TendonDesc& t : d_.tendons) {
      if (t.id.value.empty()) {
        if (!t.broken) error(t.id.loc, "a tendon needs a non-empty id");
        continue;
      }
      if (auto [it, fresh] = seen.emplace(t.id.value, t.id.loc); !fresh) {
        error(t.id.loc, "duplicate tendon id '" + t.id.value + "', first declared" +
                            line_of(it->second) + "; tendon ids must be unique");
        continue;
      }
      tendon_ok_.emplace(t.id.value, false);
      if (t.broken) continue;
      const std::string name = "tendon '" + t.id.value + "'";
      const int s = lookup_bone(t.start, name + " start");
      const int e = lookup_bone(t.end, name + " end");
      bool good = s >= 0 && e >= 0;
      if (good && !bone_good_[e]) good = false;  // its own error (or its parent's) says enough
      if (good && rig_.bone_parent[e] != s) {
        const int p = rig_.bone_parent[e];
        error(t.end.loc, name + " joins '" + t.start.value + "' and '" + t.end.value +
                             "', but '" + t.end.value + "' is " +
                             (p < 0 ? std::string("a root bone")
                                    : "a child of '" + rig_.bone_id[p] + "'") +
                             "; a tendon's end bone must be a child of its start bone");
        good = false;
      }
      good &= check_range(t.origin, 0.0, 1.0, true, false, name + " origin") &&
              attachment_clear_of_joint(t.origin, 1.0 - t.origin.value, name + " origin");
      good &= check_range(t.insertion, 0.0, 1.0, false, true, name + " insertion") &&
              attachment_clear_of_joint(t.insertion, t.insertion.value, name + " insertion");
      const bool bend = t.kind.value == DofKind::bend;
      const double lo = bend ? 0.0 : -180.0;  // a joint angle, or a turn from rest either way
      good &= check_range(t.min_angle, lo, 180.0, true, true, name + " min_angle");
      good &= check_range(t.max_angle, lo, 180.0, true, true, name + " max_angle");
      if (good && !(t.min_angle.value < t.max_angle.value)) {
        error(t.min_angle.loc, name + " min_angle (" + num_str(t.min_angle.value) +
                                   ") must be less than max_angle (" +
                                   num_str(t.max_angle.value) + ")");
        good = false;
      }
      if (good && !bend && !(t.min_angle.value <= 0.0 && t.max_angle.value >= 0.0)) {
        error(t.min_angle.value > 0.0 ? t.min_angle.loc : t.max_angle.loc,
              name + " limits [" + num_str(t.min_angle.value) + ", " + num_str(t.max_angle.value) +
                  "] leave out its rest pose: a " + kind_name(t.kind.value) +
                  "'s angles are turns from rest, so min_angle <= 0 <= max_angle");
        good = false;
      }
      std::optional<Vec3> given;
      if (t.axis.value && !(given = safe_normalize(*t.axis.value))) {
        error(t.axis.loc, name + " axis must be a nonzero vector of three finite numbers");
        good = false;
      }
      if (t.kind.value == DofKind::twist && t.axis.value) {
        error(t.axis.loc, name + " is a twist, which turns about its end bone '" + t.end.value +
                              "' itself: remove axis");
        good = false;
      }
      if (t.kind.value == DofKind::swing && !t.axis.value) {
        error(t.loc, name + " is a swing, which needs the axis it turns about: add axis=\"x y z\" "
                         "across bone '" + t.end.value + "'");
        good = false;
      }
      if (t.cone.value && !(*t.cone.value > 0.0 && *t.cone.value <= 180.0)) {
        error(t.cone.loc, name + " cone is " + num_str(*t.cone.value) +
                              "; it must lie in (0, 180] degrees");
        good = false;
      } else if (t.cone.value && t.kind.value == DofKind::twist) {
        error(t.cone.loc, name + " is a twist; a cone holds a joint's two bends: put cone on "
                              "one of them");
        good = false;
      }
      if (!(good && bone_good_[s] && bone_good_[e])) continue;
      if (bend) {
        add_tendon(t, s, e, given);
      } else {
        add_turn(t, s, e, given);
      }
    }
  }

  // Joints with a tendon that did not compile: their joint-wide rules wait until it does.
  void mark_failed_joints() {
    joint_failed_.assign(rig_.bone_count(), 0);
    for (const TendonDesc& t : d_.tendons) {
      const int e = rig_.bone_index.find(t.end.value);
      if (e < 0) continue;
      const int k = rig_.tendon_index.find(t.id.value);
      if (k < 0 || tendon_desc_[k] != &t) joint_failed_[e] = 1;
    }
  }

  // A swing or a twist: linear in angle, rest 0 (docs/format.md, "Joints").
  void add_turn(const TendonDesc& t, int s, int e, const std::optional<Vec3>& given) {
    const Vec3 vn = glm::normalize(rig_.bone_rest_end[e] - rig_.bone_rest_start[e]);
    Vec3 axis = vn;  // a twist's, until straighten() settles the end bone
    if (t.kind.value == DofKind::swing) {
      const double along = glm::dot(*given, vn);
      if (std::abs(along) > 1.0 - kStraightTolerance) {
        error(t.axis.loc, "tendon '" + t.id.value + "' axis (" + vec_str(*t.axis.value) +
                              ") runs along bone '" + t.end.value +
                              "'; a turn about a bone's own axis is a twist: use kind=\"twist\" "
                              "without axis");
        return;
      }
      axis = *given;
    }
    const double a = (1.0 - t.origin.value) * rig_.bone_length[s];
    const double b = t.insertion.value * rig_.bone_length[e];
    const double lo = t.min_angle.value * kDegToRad, hi = t.max_angle.value * kDegToRad;
    push_tendon(t, s, e, axis, a, b, 0.0, lo, hi, 0.0, hi, lo);
  }

  void push_tendon(const TendonDesc& t, int s, int e, const Vec3& axis, double a, double b,
                   double rest, double lo, double hi, double rest_length, double min_length,
                   double max_length) {
    const int index = rig_.tendon_count();
    rig_.tendon_index.add(t.id.value, index);
    tendon_ok_[t.id.value] = true;
    tendon_desc_.push_back(&t);
    rig_.tendon_id.push_back(t.id.value);
    rig_.tendon_start.push_back(s);
    rig_.tendon_end.push_back(e);
    rig_.tendon_kind.push_back(t.kind.value);
    rig_.tendon_axis.push_back(axis);
    rig_.tendon_a.push_back(a);
    rig_.tendon_b.push_back(b);
    rig_.tendon_origin.push_back(t.origin.value);
    rig_.tendon_insertion.push_back(t.insertion.value);
    rig_.tendon_rest_angle.push_back(rest);
    rig_.tendon_min_angle.push_back(lo);
    rig_.tendon_max_angle.push_back(hi);
    rig_.tendon_rest_length.push_back(rest_length);
    rig_.tendon_min_length.push_back(min_length);
    rig_.tendon_max_length.push_back(max_length);
  }

  void add_tendon(const TendonDesc& t, int s, int e, const std::optional<Vec3>& given) {
    const std::string name = "tendon '" + t.id.value + "'";
    const Vec3 joint = rig_.bone_rest_start[e];
    const Vec3 un = glm::normalize(rig_.bone_rest_start[s] - joint);
    const Vec3 vn = glm::normalize(rig_.bone_rest_end[e] - joint);
    const Vec3 cross = glm::cross(un, vn);
    const bool straight = glm::length(cross) < kStraightTolerance;
    const double lo = t.min_angle.value * kDegToRad, hi = t.max_angle.value * kDegToRad;
    double rest = angle_between(un, vn);
    bool good = true;
    Vec3 axis{0.0};
    if (straight) {
      const bool folded = glm::dot(un, vn) > 0;
      if (!given) {
        error(t.loc, name + " joins bones that are " + (folded ? "folded" : "straight") +
                         " in the rest pose, so its hinge axis is ambiguous: add axis=\"x y z\" "
                         "perpendicular to both bones (for example \"" +
                         vec_str(any_perpendicular(vn)) + "\")");
        good = false;
      } else if (!check_perpendicular(t, *given, un, t.start.value) ||
                 !check_perpendicular(t, *given, vn, t.end.value)) {
        good = false;
      } else {
        axis = glm::normalize(*given - glm::dot(*given, un) * un);
        // Within the tolerance the joint is taken as exactly straight (or folded), when its
        // limits allow that: the child and its subtree turn onto the line of the parent (at most
        // 0.06 degrees, see straighten()), so that a turn about the axis moves the joint angle
        // by exactly the turn, whichever side the tiny bend was on.
        // A joint is straightened for all its bends or for none.
        const double exact = folded ? 0.0 : kPi;
        const bool make = exact >= lo - kAngleSlack * kDegToRad && exact <= hi + kAngleSlack * kDegToRad;
        const auto [it, fresh] = straight_choice_.emplace(e, std::pair{make, t.id.value});
        if (!fresh && it->second.first != make) {
          error(t.loc, name + " and tendon '" + it->second.second + "' bend joint '" + t.end.value +
                           "', which is " + (folded ? "folded" : "straight") + " at rest, but only " +
                           (make ? "this one's" : "that one's") + " limits include " +
                           (folded ? "0" : "180") + " degrees; give both limits that include it, "
                           "or neither");
          good = false;
        } else if (make) {
          straighten_[e] = shortest_arc(vn, folded ? un : -un);
          rest = exact;
        }
      }
    } else {
      axis = -glm::normalize(cross);
      if (given) {
        if (!check_perpendicular(t, *given, un, t.start.value) ||
            !check_perpendicular(t, *given, vn, t.end.value)) {
          good = false;
        } else if (glm::dot(*given, axis) < 0) {
          error(t.axis.loc, name + " axis (" + vec_str(*t.axis.value) +
                                ") would bend the joint backwards: flexion must continue the "
                                "rest bend; use \"" + vec_str(axis) + "\" or leave axis out");
          good = false;
        } else if (glm::length(*given - axis) > kAxisTolerance) {
          error(t.axis.loc, name + " axis (" + vec_str(*t.axis.value) +
                                ") is not the hinge axis the bent rest pose implies (" +
                                vec_str(axis) + "); use that or leave axis out");
          good = false;
        }
      }
    }
    const double rest_deg = rest * kRadToDeg;
    if (rest_deg < t.min_angle.value - kAngleSlack || rest_deg > t.max_angle.value + kAngleSlack) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", rest_deg);
      error(rest_deg < t.min_angle.value ? t.min_angle.loc : t.max_angle.loc,
            name + " rest angle is " + buf + " degrees, outside its limits [" +
                num_str(t.min_angle.value) + ", " + num_str(t.max_angle.value) +
                "]; widen the limits or change the rest pose");
      good = false;
    }
    if (!good) return;
    const double clamped_rest = std::clamp(rest, lo, hi);
    const double a = (1.0 - t.origin.value) * rig_.bone_length[s];
    const double b = t.insertion.value * rig_.bone_length[e];
    push_tendon(t, s, e, axis, a, b, clamped_rest, lo, hi, side_by_angle(a, b, clamped_rest),
                side_by_angle(a, b, lo), side_by_angle(a, b, hi));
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

  // Applies the turns that make nearly straight joints exactly straight: forward kinematics
  // over the rest pose, parents first, so each subtree turns rigidly about its joint. Tendon
  // axes live in their start bone's frame and turn with it.
  void straighten() {
    const int n = rig_.bone_count();
    std::vector<Quat> turn(n);
    bool any = false;
    for (int b = 0; b < n; ++b) {
      const int p = rig_.bone_parent[b];
      turn[b] = p < 0 ? straighten_[b] : glm::normalize(turn[p] * straighten_[b]);
      any |= turn[b] != Quat(1, 0, 0, 0);
    }
    if (!any) return;
    for (int b = 0; b < n; ++b) {
      const int p = rig_.bone_parent[b];
      const Vec3 offset = rig_.bone_rest_end[b] - rig_.bone_rest_start[b];
      if (p >= 0) rig_.bone_rest_start[b] = rig_.bone_rest_end[p];
      rig_.bone_rest_end[b] = rig_.bone_rest_start[b] + turn[b] * offset;
      rig_.bone_rest_frame[b] = glm::normalize(turn[b] * rig_.bone_rest_frame[b]);
    }
    for (int t = 0; t < rig_.tendon_count(); ++t) {
      rig_.tendon_axis[t] = glm::normalize(turn[rig_.tendon_start[t]] * rig_.tendon_axis[t]);
    }
  }

  void muscles() {
    std::vector<std::string> tendon_ids;
    for (const TendonDesc& t : d_.tendons) tendon_ids.push_back(t.id.value);
    std::unordered_map<std::string, SourceLoc> seen;
    for (const MuscleDesc& m : d_.muscles) {
      if (m.id.value.empty()) {
        if (!m.broken) error(m.id.loc, "a muscle needs a non-empty id");
        continue;
      }
      if (auto [it, fresh] = seen.emplace(m.id.value, m.id.loc); !fresh) {
        error(m.id.loc, "duplicate muscle id '" + m.id.value + "', first declared" +
                            line_of(it->second) + "; muscle ids must be unique");
        continue;
      }
      if (m.broken) continue;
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
                                suggest(m.tendon.value, tendon_ids));
        good = false;
      } else if (tk->second) {
        tendon = rig_.tendon_index.find(m.tendon.value);
      }  // else the tendon's own error is reported already
      if (bone >= 0 && tendon >= 0 && bone != rig_.tendon_start[tendon] &&
          bone != rig_.tendon_end[tendon]) {
        error(m.bone.loc, name + " is on bone '" + m.bone.value + "', which tendon '" +
                              m.tendon.value + "' does not span (it joins '" +
                              rig_.bone_id[rig_.tendon_start[tendon]] + "' and '" +
                              rig_.bone_id[rig_.tendon_end[tendon]] +
                              "'); put the muscle on one of those bones");
        good = false;
      }
      if (!(m.radius.value > 0 && m.radius.value <= kMaxCoordinate)) {
        error(m.radius.loc, name + " radius is " + num_str(m.radius.value) +
                                "; it must be > 0 and at most 1e9 model units");
        good = false;
      }
      good &= within(m.bulge, limits::kBulge, name + " bulge");
      good &= within(m.activation_time, limits::kTime, name + " activation_time");
      good &= within(m.deactivation_time, limits::kTime, name + " deactivation_time");
      if (!good || bone < 0 || tendon < 0) continue;
      rig_.muscle_index.add(m.id.value, rig_.muscle_count());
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

  bool within(const Attr<double>& x, const limits::Range& range, const std::string& what) {
    if (range.contains(x.value)) return true;
    error(x.loc, what + " is " + num_str(x.value) + "; it must lie in " + range.text());
    return false;
  }

  // Which side of its bone each muscle lies on, from the rest pose: the inside of its tendon's
  // bend for a flexor, the outside for an extensor. On the child bone that is where flexion
  // moves it (axis x child direction); on the parent, toward the child, or where flexion moves
  // the child when the joint is straight. Flexor and extensor of one joint so sit apart.
  void muscle_sides() {
    rig_.muscle_side.assign(rig_.muscle_count(), Vec3(0.0));
    for (int m = 0; m < rig_.muscle_count(); ++m) {
      const int t = rig_.muscle_tendon[m], b = rig_.muscle_bone[m];
      const int s = rig_.tendon_start[t], e = rig_.tendon_end[t];
      const Vec3 u = glm::normalize(rig_.bone_rest_end[s] - rig_.bone_rest_start[s]);
      const Vec3 v = glm::normalize(rig_.bone_rest_end[e] - rig_.bone_rest_start[e]);
      // d/dflexion of the child direction; a twist moves none, so its pair sits either side of
      // the end bone along any_perpendicular (math.hpp).
      const Vec3 moves = rig_.tendon_kind[t] == DofKind::twist ? any_perpendicular(v)
                                                                : glm::cross(rig_.tendon_axis[t], v);
      Vec3 side = moves;
      if (b == s && rig_.tendon_kind[t] == DofKind::twist) {
        side = moves - glm::dot(moves, u) * u;
        if (glm::length(side) < 1e-3) side = glm::cross(u, v);  // p along the start bone
      } else if (b == s) {
        const Vec3 toward_child = v - glm::dot(v, u) * u;
        side = glm::length(toward_child) > 1e-3 ? toward_child : moves - glm::dot(moves, u) * u;
      }
      const std::optional<Vec3> n = safe_normalize(side);
      if (!n) continue;
      rig_.muscle_side[m] = rig_.muscle_sign[m] * (glm::inverse(rig_.bone_rest_frame[b]) * *n);
    }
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
  Suggester suggester_;
  std::vector<std::string> all_bone_ids_;
  std::unordered_map<std::string, SourceLoc> bone_decl_;
  std::unordered_map<std::string, std::string> parent_of_;  // built on the first bad parent
  std::vector<bool> bone_good_;                             // (bones) geometry known and valid
  std::vector<Quat> straighten_;                            // (bones) turn onto a straight joint
  std::unordered_map<std::string, bool> tendon_ok_;         // declared tendon ids -> compiled
  std::vector<const TendonDesc*> tendon_desc_;              // (tendons) what each was read from
  std::map<int, std::pair<bool, std::string>> straight_choice_;  // straight joint -> straightened?
  std::vector<char> joint_failed_;                          // (bones) a tendon ending on it failed
};

}  // namespace

Result<std::shared_ptr<const Rig>> compile(const SkeletonDesc& desc) { return Compiler(desc).run(); }

}  // namespace sinew
