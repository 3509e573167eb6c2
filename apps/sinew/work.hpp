// The work cap of every command that runs a loop whose length the input chooses (docs/format.md,
// "Work caps"): the work is estimated before the first update or step and refused (exit 2) over
// the cap, which --max-work raises. And the scene runs of simulate, render and export.
#pragma once

#include <string>

#include "cli.hpp"
#include "progress.hpp"
#include "sinew/physics/scene.hpp"

namespace sinew::cli {

// The default cap, in units of work: a few seconds to a few minutes of one core (format.md).
inline constexpr double kDefaultMaxWork = 2e8;

// Registers --max-work N on cmd, into text.
void add_max_work_option(CLI::App* cmd, std::string& text);

// The cap --max-work gave (text, when cmd has it), else the default; a bad value throws UsageError.
double max_work(const CLI::App* cmd, const std::string& text);

// Throws UsageError when work exceeds cap: "[FILE: ]that is WORK units of work (PRODUCT), more
// than the work cap of CAP; LOWER, or raise the cap with --max-work N", FILE being file when given.
void check_work(double work, double cap, const std::string& product, const std::string& lower,
                const std::string& file = "");

// The steps advance_scene takes from time 0 to reach t: floor(t * rate + 1/2).
long long scene_steps(const Scene& scene, double t);

// Checks the work of running scene from time 0 to t, steps x substeps x iterations x bodies
// (bodies: 1 + every character's bones + projectiles + static colliders); lower names what
// lowers it in the command at hand ("--time").
void check_scene_work(const Scene& scene, double t, double cap, const std::string& lower);

// Advances scene to time t (advance_scene) in pieces, updating progress with the steps taken; a
// runaway throws InputError naming file.
void run_scene_to(Scene& scene, double t, const std::string& file, Progress& progress);

}  // namespace sinew::cli
