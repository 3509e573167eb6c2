#include "cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::cli {

void print_diagnostics(const Diagnostics& diagnostics) {
  // format() escapes control characters, so each diagnostic is one line.
  for (const Diagnostic& d : diagnostics) {
    const std::string line = d.file.empty() ? "sinew: " + format(d) : format(d);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

double number_arg(const std::string& option, const std::string& text, double lo, double hi,
                  bool lo_open) {
  const std::optional<double> v = text::parse_number(text);
  if (!v) throw UsageError(option + " '" + text + "' is not a finite number");
  if ((lo_open ? *v <= lo : *v < lo) || *v > hi) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " is out of range; give a value in %s%g, %g]", lo_open ? "(" : "[",
                  lo, hi);
    throw UsageError(option + " " + text + buf);
  }
  return *v;
}

std::shared_ptr<const Rig> load_rig_or_throw(const std::string& path) {
  Result<std::shared_ptr<const Rig>> rig = load_rig(path);
  if (!rig) throw InputError(rig.errors());
  return rig.value();
}

void check_output_writable(const std::string& option, const std::string& path) {
  if (Status st = check_writable(path); !st) {
    const std::string& why = st.errors().front().message;  // "'PATH' is ..." or "'PATH': ..."
    throw UsageError(option + " " + why);
  }
}

long long frame_count(double start, double end, double fps) {
  constexpr double kMaxFrames = 100000;
  const double n = std::floor((end - start) * fps + 1e-9) + 1;  // 1e-9: an end on a frame is one
  if (n > kMaxFrames) {
    throw UsageError("that is " + std::to_string(static_cast<long long>(n)) +
                     " frames; at most 100000: lower --fps or shorten --start..--end");
  }
  return static_cast<long long>(n);
}

std::string frame_path(const std::string& pattern, long long i) {
  const std::size_t pct = pattern.find('%');
  const std::size_t d = pattern.find('d', pct);
  char buf[32];
  const int width = pct + 1 < d ? std::atoi(pattern.substr(pct + 1, d - pct - 1).c_str()) : 0;
  std::snprintf(buf, sizeof buf, "%0*lld", std::min(width, 20), i);
  return pattern.substr(0, pct) + buf + pattern.substr(d + 1);
}

std::string bundled_model(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SINEW_MODELS"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  // An installed tool's own models first (a build tree has no share/ beside its binary).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "sinew" / "models");
  dirs.emplace_back(SINEW_MODELS_DIR);
  std::vector<std::string> looked;
  for (const fs::path& d : dirs) {
    if (fs::is_regular_file(d / name, ec)) return (d / name).string();
    looked.push_back(d.string());
  }
  throw UsageError("the bundled model '" + name + "' is not in " + text::join(looked) +
                   "; give MODEL.xml, or set SINEW_MODELS to the folder of sinew's models/");
}

}  // namespace sinew::cli
