#include "cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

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
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw UsageError(option + " '" + path + "' is a folder; give a file name in it");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw UsageError(option + " '" + path + "' is not a regular file; sinew replaces outputs whole, so give a file name");
  }
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(dir, ec)) {
    throw UsageError(option + " '" + path + "': the folder '" + dir.string() + "' does not exist");
  }
  const fs::path probe = dir / (".sinew-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    throw UsageError(option + " '" + path + "': cannot create files in '" + dir.string() + "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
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
  dirs.emplace_back(SINEW_MODELS_DIR);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "sinew" / "models");
  std::string looked;
  for (const fs::path& d : dirs) {
    if (fs::is_regular_file(d / name, ec)) return (d / name).string();
    looked += (looked.empty() ? "" : ", ") + d.string();
  }
  throw UsageError("the bundled model '" + name + "' is not in " + looked +
                   "; give MODEL.xml, or set SINEW_MODELS to the folder of sinew's models/");
}

}  // namespace sinew::cli
