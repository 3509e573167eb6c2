#include "work.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sinew::cli {

void add_max_work_option(CLI::App* cmd, std::string& text) {
  cmd->add_option("--max-work", text,
                  "Most work to run, in [1, 1e18] units (default 2e8; docs/format.md, \"Work caps\"): "
                  "more is refused before it starts")
      ->type_name("N");
}

double max_work(const CLI::App* cmd, const std::string& text) {
  if (cmd->count("--max-work") == 0) return kDefaultMaxWork;
  return number_arg("--max-work", text, 1.0, 1e18);
}

namespace {

// Whole numbers below 1e9 exactly (short when that is exact), else 3 significant digits;
// exponents as the XML numbers write them: 5520, 2e8, 559872000, 2.33e11.
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  const bool whole = v == std::floor(v);
  if (whole && (v < 1e6 || (v < 1e9 && std::strtod(buf, nullptr) != v))) std::snprintf(buf, sizeof buf, "%.0f", v);
  std::string s = buf;
  if (const std::size_t e = s.find("e+"); e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e + 1) + s.substr(digits);
  }
  return s;
}

}  // namespace

void check_work(double work, double cap, const std::string& product, const std::string& lower,
                const std::string& file) {
  if (work <= cap) return;
  throw UsageError((file.empty() ? "" : file + ": ") + "that is " + short_number(work) + " units of work (" + product + "), more than the work cap of " +
                   short_number(cap) + "; " + lower + ", or raise the cap with --max-work N");
}

long long scene_steps(const Scene& scene, double t) {
  const double n = std::floor(t / scene.world.settings().step + 0.5);
  return n > 0 ? static_cast<long long>(n) : 0;
}

void check_scene_work(const Scene& scene, double t, double cap, const std::string& lower) {
  const World& w = scene.world;
  const PhysicsSettings& s = w.settings();
  long long bodies = 1 + w.projectile_count() + static_cast<long long>(w.planes().size() + w.boxes().size() +
                                                                       w.spheres().size());
  for (int c = 0; c < w.character_count(); ++c) bodies += w.skeleton(c).rig().bone_count();
  const long long steps = scene_steps(scene, t);
  const double work = static_cast<double>(steps) * s.substeps * s.iterations * static_cast<double>(bodies);
  const std::string product = std::to_string(steps) + " steps x " + std::to_string(s.substeps) + " substeps x " +
                              std::to_string(s.iterations) + " iterations x " + std::to_string(bodies) + " bodies";
  check_work(work, cap, product, lower + " (or the scene's rate, substeps or iterations)", scene.source);
}

void run_scene_to(Scene& scene, double t, const std::string& file, Progress& progress) {
  const double dt = scene.world.settings().step;
  const long long end = scene_steps(scene, t);
  // Pieces of about 1 % of the run, on whole steps; advance_scene steps the same either way.
  const long long piece = std::max<long long>(1, end / 100);
  long long at = scene_steps(scene, scene.world.time());
  while (at < end) {
    at = std::min(end, at + piece);
    const Status s = advance_scene(scene, at < end ? static_cast<double>(at) * dt : t);
    if (!s) {
      Diagnostics d = s.errors();
      for (Diagnostic& x : d) x.file = file;
      throw InputError(d);
    }
    progress.update(at);
  }
}

}  // namespace sinew::cli
