#include "sinew/io/text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace sinew::text {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Parses one number at the front of s and advances s past it.
std::optional<double> take_number(std::string_view& s) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') {  // from_chars takes no leading '+'
    ++first;
    if (first != last && *first == '-') return std::nullopt;
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // Too small reads as zero (as strtod rounds it); too large stays an error.
    const std::string digits(first, ptr);
    value = std::strtod(digits.c_str(), nullptr);
    if (std::abs(value) > 1.0) return std::nullopt;
  } else if (ec != std::errc() || !std::isfinite(value)) {
    return std::nullopt;
  }
  s.remove_prefix(static_cast<std::size_t>(ptr - s.data()));
  return value;
}

}  // namespace

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  const std::optional<double> v = take_number(s);
  if (!v || !s.empty()) return std::nullopt;
  return *v + 0.0;  // "-0" reads as 0
}

bool parse_numbers(std::string_view s, std::span<double> out) {
  s = trim(s);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (i > 0) {
      // Separator: whitespace, optionally one comma with whitespace around it.
      const std::size_t before = s.size();
      while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
      if (!s.empty() && s.front() == ',') s.remove_prefix(1);
      while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
      if (s.size() == before) return false;
    }
    const std::optional<double> v = take_number(s);
    if (!v) return false;
    out[i] = *v + 0.0;
  }
  return s.empty();
}

std::optional<Vec3> parse_vec3(std::string_view s) {
  double v[3];
  if (!parse_numbers(s, v)) return std::nullopt;
  return Vec3(v[0], v[1], v[2]);
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

}  // namespace sinew::text
