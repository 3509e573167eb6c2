#include "line_index.hpp"

#include <algorithm>

namespace sinew::detail {

namespace {

constexpr std::size_t kCheckpointBytes = 4096;

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
  // A UTF-8 byte order mark is not a character: line 1 starts after it.
  const std::size_t first = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  line_starts_.push_back(first);
  int column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i % kCheckpointBytes == 0) checkpoint_columns_.push_back(column);
    if (i >= first && !is_continuation(text[i])) ++column;
    // LF, CRLF and a lone CR each end a line.
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
      line_starts_.push_back(i + 1);
      column = 1;
    }
  }
}

SourceLoc LineIndex::at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - line_starts_.begin()));
  std::size_t from = std::min(line_starts_[line - 1], offset);
  int column = 1;
  // Start from the last checkpoint inside this line, so a long line costs at most a few
  // thousand bytes of counting per position, in any order of asking.
  const std::size_t checkpoint = offset / kCheckpointBytes * kCheckpointBytes;
  if (checkpoint > from && checkpoint / kCheckpointBytes < checkpoint_columns_.size()) {
    from = checkpoint;
    column = checkpoint_columns_[checkpoint / kCheckpointBytes];
  }
  for (std::size_t i = from; i < offset; ++i) {
    if (!is_continuation(text_[i])) ++column;
  }
  return {static_cast<int>(line), column};
}

std::optional<std::size_t> invalid_utf8(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;       // no overlong forms
      if (c == 0xED) hi = 0x9F;       // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;       // nothing above U+10FFFF
    } else {
      return i;
    }
    if (i + len > n || p[i + 1] < lo || p[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return i;
    }
    i += len;
  }
  return std::nullopt;
}

}  // namespace sinew::detail
