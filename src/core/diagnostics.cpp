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
  // Control characters from the input (an ID with a newline, an escape sequence) are shown
  // escaped, so a message is one line and cannot pose as another.
  for (const char ch : d.message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbouring characters each cost one, so "edn" is one edit from "end". Three rows suffice.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t m = b.size();
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), row(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], prev2[j - 2] + 1);
      }
    }
    std::swap(prev2, prev);
    std::swap(prev, row);
  }
  return prev[m];
}

// Names longer than this get no suggestion: a typo of a 10,000-character ID is not a typo.
constexpr std::size_t kMaxSuggestedLength = 128;

}  // namespace

std::vector<std::string> nearest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_count) {
  // Plausible: within a third of the longer name's length (at least 2 edits). Only the closest
  // of those are named, so a near miss is not drowned by far ones.
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  if (name.size() > kMaxSuggestedLength) return {};
  std::size_t best = static_cast<std::size_t>(-1);
  for (const std::string& c : candidates) {
    const std::size_t limit = std::max<std::size_t>(2, std::max(name.size(), c.size()) / 3);
    const std::size_t gap = name.size() > c.size() ? name.size() - c.size() : c.size() - name.size();
    if (gap > limit || gap > best || c.size() > kMaxSuggestedLength) continue;  // too far anyway
    const std::size_t d = edit_distance(name, c);
    if (d > limit || d > best) continue;
    best = d;
    scored.emplace_back(d, &c);
  }
  std::vector<std::string> out;
  for (const auto& [d, c] : scored) {
    if (out.size() == max_count) break;
    if (d == best && std::find(out.begin(), out.end(), *c) == out.end()) out.push_back(*c);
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
