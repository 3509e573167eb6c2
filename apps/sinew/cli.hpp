// Shared pieces of the sinew command line: error reporting, exit codes, argument parsing.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"

namespace sinew::cli {

// Exit status (README): 0 success, 2 bad input, 1 anything else.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// Thrown for bad arguments; main() prints "sinew: error: MESSAGE" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown with the diagnostics of a bad input file; main() prints them and exits 2.
struct InputError : std::runtime_error {
  explicit InputError(Diagnostics d) : std::runtime_error("bad input"), diagnostics(std::move(d)) {}
  Diagnostics diagnostics;
};

// "1 bone", "2 bones".
inline std::string count(long long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// Prints each diagnostic to stderr as FILE:LINE:COL: error: MESSAGE (or sinew: error: ...).
void print_diagnostics(const Diagnostics& diagnostics);

// Parses a finite number given to option, within [lo, hi] (or (lo, hi] when lo_open), or throws
// UsageError.
double number_arg(const std::string& option, const std::string& text, double lo, double hi,
                  bool lo_open = false);

// Loads and compiles a skeleton, or throws InputError.
std::shared_ptr<const Rig> load_rig_or_throw(const std::string& path);

// Throws UsageError unless a file can be created at path (for option, e.g. "-o"): its folder
// exists and takes new files, and path is not a folder or a device. Outputs are then written
// under a temporary name and renamed, so this is checked before any work.
void check_output_writable(const std::string& option, const std::string& path);

// The frames a sampled range makes: one at start, then one every 1/fps up to end (s), as render
// and export sample; more than 100000 throws UsageError.
long long frame_count(double start, double end, double fps);

// A frame pattern's file name for frame i: "frames/%04d.png", 7 -> "frames/0007.png".
std::string frame_path(const std::string& pattern, long long i);

// The path of a bundled file (e.g. "human.xml", "clips/wave.xml") under the first models folder
// found: $SINEW_MODELS, ../share/sinew/models beside the binary (an installed tool's), then the
// source tree's models/ this binary was built from. Throws UsageError naming where it looked.
std::string bundled_model(const std::string& name);

// The subcommands: each registers itself on app and returns the function that runs it.
using Runner = std::function<int()>;
Runner add_validate(CLI::App& app);
Runner add_info(CLI::App& app);
Runner add_pose(CLI::App& app);
Runner add_render(CLI::App& app);
Runner add_export(CLI::App& app);
Runner add_view(CLI::App& app);
Runner add_simulate(CLI::App& app);

}  // namespace sinew::cli
