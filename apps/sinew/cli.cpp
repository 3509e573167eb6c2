#include "cli.hpp"

#include <cstdio>

#include "sinew/text.hpp"
#include "sinew/xml.hpp"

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

}  // namespace sinew::cli
