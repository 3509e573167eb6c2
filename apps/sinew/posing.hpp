// The options that pose a skeleton, shared by `sinew pose`, `sinew render` and `sinew export`.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "sinew/core/skeleton.hpp"

namespace sinew::cli {

// What the posing options said; strings are parsed and checked by posed_skeleton().
struct PoseArgs {
  std::string model;
  std::vector<std::string> sets;
  std::string animation;
  std::string time, fps, translate, rotate, scale, steps, dt;
  std::string max_work;  // --max-work
  CLI::App* cmd = nullptr;
  std::vector<std::string> defaulted;  // options filled in by use_bundled_defaults()

  bool given(const std::string& option) const {
    return cmd->count(option) > 0 || std::find(defaulted.begin(), defaulted.end(), option) != defaulted.end();
  }
};

// Registers MODEL.xml (optional when model_optional), --set, --animation, --time, --fps,
// --translate, --rotate, --scale, --steps, --dt and --max-work on cmd.
void add_pose_options(CLI::App* cmd, PoseArgs& args, bool model_optional = false);

// With no MODEL: the bundled human; with no clip or muscle commands either, it waving (the
// bundled wave clip) at --time 1.25 s unless one_frame is false or --time is given.
void use_bundled_defaults(PoseArgs& args, bool one_frame);

// Throws UsageError when an option that poses a skeleton (--set, --animation, the body transform,
// --steps, --dt) is given for a scene, which sets its own characters; how, when given, says what
// to do instead.
void reject_pose_options_for_scene(const PoseArgs& args, const std::string& how = "");

// The body transform the options give.
BodyTransform body_from(const PoseArgs& args);

// Loads the model and runs the update loop the options describe: with a clip, a viewer's loop
// at --fps whose last update lands on --time; otherwise --steps updates of --dt. Throws
// UsageError or InputError for bad arguments or files, and UsageError when the work of its
// updates and of those later (the frames a caller samples after it, given the clip or null) is
// over the cap. time, when given, stands for --time (as text, checked the same way).
using LaterUpdates = std::function<long long(const Clip* clip)>;
Skeleton posed_skeleton(const PoseArgs& args, const std::optional<std::string>& time = std::nullopt,
                        const LaterUpdates& later = {});

}  // namespace sinew::cli
