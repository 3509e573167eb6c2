// The options that pose a skeleton, shared by `sinew pose` and `sinew render`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "sinew/skeleton.hpp"

namespace sinew::cli {

// What the posing options said; strings are parsed and checked by posed_skeleton().
struct PoseArgs {
  std::string model;
  std::vector<std::string> sets;
  std::string animation;
  std::string time, fps, translate, rotate, scale, steps, dt;
  CLI::App* cmd = nullptr;

  bool given(const char* option) const { return cmd->count(option) > 0; }
};

// Registers MODEL.xml, --set, --animation, --time, --fps, --translate, --rotate, --scale,
// --steps and --dt on cmd.
void add_pose_options(CLI::App* cmd, PoseArgs& args);

// The body transform the options give.
BodyTransform body_from(const PoseArgs& args);

// Loads the model and runs the update loop the options describe: with a clip, a viewer's loop
// at --fps whose last update lands on --time; otherwise --steps updates of --dt. Throws
// UsageError or InputError for bad arguments or files.
// time, when given, stands for --time (as text, checked the same way).
Skeleton posed_skeleton(const PoseArgs& args, const std::optional<std::string>& time = std::nullopt);

}  // namespace sinew::cli
