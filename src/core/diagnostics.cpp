#include "sinew/diagnostics.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace sinew {

std::string format(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) {
    out += d.file;
    if (d.loc.line > 0) {
      out += ':' + std::to_string(d.loc.line);
      if (d.loc.column > 0) out += ':' + std::to_string(d.loc.column);
    }
    out += ": ";
  }
  out += "error: ";
  out += d.message;
  return out;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> nearest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_count) {
  // Plausible: within a third of the longer name's length (at least 2 edits), or a prefix match.
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    const std::size_t limit = std::max<std::size_t>(2, std::max(name.size(), c.size()) / 3);
    const bool prefix = !name.empty() && (c.rfind(name, 0) == 0 || name.rfind(c, 0) == 0);
    if (d <= limit || prefix) scored.emplace_back(d, &c);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& [d, c] : scored) {
    if (out.size() == max_count) break;
    if (std::find(out.begin(), out.end(), *c) == out.end()) out.push_back(*c);
  }
  return out;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::vector<std::string> near = nearest_names(name, candidates);
  if (near.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i > 0) out += i + 1 == near.size() ? " or " : ", ";
    out += "'" + near[i] + "'";
  }
  return out + "?)";
}

namespace {

[[noreturn]] void default_assert_handler(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "sinew: internal error: assertion '%s' failed at %s:%d\n", condition, file,
               line);
  std::abort();
}

AssertHandler g_assert_handler = nullptr;

}  // namespace

void set_assert_handler(AssertHandler handler) { g_assert_handler = handler; }

void assert_failed(const char* condition, const char* file, int line) {
  if (g_assert_handler != nullptr) g_assert_handler(condition, file, line);
  default_assert_handler(condition, file, line);
}

}  // namespace sinew
