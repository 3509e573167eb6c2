// The text of an XML document that pugixml parses in place, and the way back from the parsed
// names and values to file positions: shared by the skeleton/clip reader and the scene reader.
// Private to src/io.
#pragma once

#include <string>
#include <string_view>

#include <pugixml.hpp>

#include "sinew/core/diagnostics.hpp"
#include "line_index.hpp"

namespace sinew::detail {

class XmlSource {
 public:
  // Where p, a name or value of the parsed document, stands in the text; nothing outside it.
  SourceLoc loc_of(const char* p) const {
    if (p < buffer_.data() || p > buffer_.data() + buffer_.size()) return {};
    return lines_.at(static_cast<std::size_t>(p - buffer_.data()));
  }
  // An element's position is that of its '<'.
  SourceLoc loc(pugi::xml_node n) const {
    SourceLoc l = loc_of(n.name());
    if (l.column > 1) --l.column;
    return l;
  }
  SourceLoc loc(pugi::xml_attribute a) const { return loc_of(a.name()); }
  // A text node's position is that of its first non-blank character.
  SourceLoc text_loc(pugi::xml_node n) const {
    const char* p = n.value();
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    return loc_of(p);
  }
  // An attribute value's position, or the attribute's when the value is empty.
  SourceLoc value_loc(pugi::xml_attribute a) const {
    const SourceLoc l = loc_of(a.value());
    return l.line > 0 ? l : loc(a);
  }

 protected:
  explicit XmlSource(std::string_view text) : buffer_(text), lines_(text) {}

  std::string buffer_;      // parsed in place: names and values keep their offsets
  detail::LineIndex lines_;   // over the caller's unmodified text
};

}  // namespace sinew::detail
