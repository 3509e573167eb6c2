#include "sinew/core/diagnostics.hpp"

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
  out += escape_controls(d.message);
  return out;
}

std::string escape_controls(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    unsigned code = 0x100;  // none
    if (c < 0x20 || c == 0x7F) {
      code = c;
    } else if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(s[i + 1]) <= 0x9F) {
      code = static_cast<unsigned char>(s[++i]);  // U+0080..U+009F, the C1 controls
    }
    if (code == 0x100) {
      out += s[i];
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", code);
      out += buf;
    }
  }
  return out;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x + 0.0);  // + 0 prints -0 as 0
  return buf;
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
                                       std::size_t max_count, std::size_t* budget) {
  // Plausible: within a third of the longer name's length (at least 2 edits). Only the closest
  // of those are named, so a near miss is not drowned by far ones.
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  if (name.size() > kMaxSuggestedLength) return {};
  std::size_t best = static_cast<std::size_t>(-1);
  for (const std::string& c : candidates) {
    const std::size_t limit = std::max<std::size_t>(2, std::max(name.size(), c.size()) / 3);
    const std::size_t gap = name.size() > c.size() ? name.size() - c.size() : c.size() - name.size();
    if (gap > limit || gap > best || c.size() > kMaxSuggestedLength) continue;  // too far anyway
    if (budget != nullptr) {
      const std::size_t cost = (name.size() + 1) * (c.size() + 1);
      if (cost > *budget) {
        *budget = 0;
        return {};
      }
      *budget -= cost;
    }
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

namespace {

std::string hint(const std::vector<std::string>& near) {
  if (near.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i > 0) out += i + 1 == near.size() ? " or " : ", ";
    out += "'" + near[i] + "'";
  }
  return out + "?)";
}

}  // namespace

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  return hint(nearest_names(name, candidates));
}

std::string Suggester::did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  return budget_ == 0 ? "" : hint(nearest_names(name, candidates, 3, &budget_));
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
