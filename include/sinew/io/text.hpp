// Text helpers shared by the readers and the apps: positions, numbers and vectors as the format
// and the command line write them.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"

namespace sinew::text {

// Turns byte offsets into 1-based line and column (columns count UTF-8 characters; lines end
// at LF, CRLF or CR; a leading byte order mark takes no column).
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  SourceLoc at(std::size_t offset) const;

 private:
  std::string_view text_;
  std::vector<std::size_t> line_starts_;
  std::vector<int> checkpoint_columns_;  // column of every 4096th byte within its line
};

// The offset of the first byte that is not valid UTF-8, or nullopt when all of s is.
std::optional<std::size_t> invalid_utf8(std::string_view s);

// A finite decimal number with optional surrounding whitespace, or nullopt.
std::optional<double> parse_number(std::string_view s);

// Exactly out.size() finite numbers separated by whitespace and/or single commas.
bool parse_numbers(std::string_view s, std::span<double> out);

// Three numbers as parse_numbers reads them, or nullopt.
std::optional<Vec3> parse_vec3(std::string_view s);

}  // namespace sinew::text
