// Where a byte of a text stands (line and column), and whether a text is UTF-8: what the readers
// need to report positions. Private to src/io.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "sinew/core/diagnostics.hpp"

namespace sinew::detail {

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

}  // namespace sinew::detail
