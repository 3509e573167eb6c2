// The editable description of a skeleton and of a clip: names, strings and values as written,
// each with the place it came from. A reader (XML or code) fills it in; compile() checks it.
// A reader marks an element `broken` when it already reported an error in it: compile() then
// checks nothing more of that element, and references to it are not errors, so one mistake is
// reported once.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"

namespace sinew {

// A value with the source position it was read from, so errors can point at it.
template <class T>
struct Attr {
  T value{};
  SourceLoc loc{};
};

enum class MuscleAction { flex, extend };
enum class Interpolation { linear, step, smooth };
// A tendon's degree of freedom (docs/format.md, "Joints"): the paper's bend (the law of cosines
// between the bones), a swing (a second bend, linear in angle, about an axis that need not be
// square to the start bone) or a twist (about the end bone's own axis, linear in angle).
enum class DofKind { bend, swing, twist };

struct BoneDesc {
  Attr<std::string> id;
  Attr<std::string> parent;             // "" for a root bone
  Attr<std::optional<Vec3>> start;      // model units; required for roots, implied for children
  Attr<Vec3> end;                       // model units
  Attr<std::optional<double>> radius;   // capsule radius for physics, model units; else derived
  SourceLoc loc;                        // the element
  bool broken = false;
};

struct TendonDesc {
  Attr<std::string> id;
  Attr<std::string> start;              // bone id of the parent bone
  Attr<std::string> end;                // bone id of the child bone
  Attr<DofKind> kind{DofKind::bend};
  Attr<std::optional<Vec3>> axis;       // turning axis in the rest pose, any length > 0
  Attr<double> min_angle{0.0};          // degrees: a bend's joint angle; a swing's or twist's
  Attr<double> max_angle{180.0};        // turn from the rest pose (readers default them by kind)
  Attr<std::optional<double>> cone;     // degrees: the joint's combined swing of its two bends
  Attr<double> origin{0.5};             // fraction along the start bone, from its start, [0, 1)
  Attr<double> insertion{0.5};          // fraction along the end bone, from the joint, (0, 1]
  SourceLoc loc;
  bool broken = false;
};

struct MuscleDesc {
  Attr<std::string> id;
  Attr<std::string> bone;
  Attr<std::string> tendon;
  Attr<MuscleAction> action{MuscleAction::flex};
  Attr<double> radius{0.05};            // model units, relaxed
  Attr<double> bulge{1.0};              // radius grows by radius * bulge * activation
  Attr<double> activation_time{0.0};    // seconds, time constant while contracting
  Attr<double> deactivation_time{0.0};  // seconds, time constant while relaxing
  SourceLoc loc;
  bool broken = false;
};

struct SkeletonDesc {
  std::string source;                   // file name for diagnostics, may be ""
  Attr<std::string> name;               // its loc is the root element's when name is missing
  std::vector<BoneDesc> bones;          // parents before children
  std::vector<TendonDesc> tendons;
  std::vector<MuscleDesc> muscles;
};

struct KeyDesc {
  Attr<double> time;                    // seconds
  Attr<double> value;                   // contraction command in [0, 1]
  SourceLoc loc;
  bool broken = false;
};

struct TrackDesc {
  Attr<std::string> muscle;
  Attr<Interpolation> interpolation{Interpolation::linear};
  std::vector<KeyDesc> keys;            // strictly increasing time
  SourceLoc loc;
  bool broken = false;
};

struct ClipDesc {
  std::string source;
  Attr<std::string> name;
  Attr<std::optional<double>> duration; // seconds; defaults to the last key's time
  Attr<bool> loop{false};
  std::vector<TrackDesc> tracks;
  SourceLoc loc;
};

}  // namespace sinew
