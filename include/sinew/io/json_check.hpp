// The one policy of every JSON sinew writes (the CLI's pose and scene states, glTF): a number
// that is not finite is never written (JSON has no NaN; nlohmann's dump would print null). A
// writer first asks for the first such number and fails, naming it, rather than write anything.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace sinew {

// The JSON pointer (RFC 6901, as "/characters/0/muscles/3/center/1") of the first non-finite
// number in j, depth first in document order, or nullopt when every number is finite. Json is
// an nlohmann::json or nlohmann::ordered_json (the caller includes it). No recursion: depth
// costs no stack.
template <class Json>
std::optional<std::string> first_non_finite(const Json& j) {
  // RFC 6901: '~' is written "~0" and '/' "~1" in a reference token.
  const auto token = [](const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
  };
  struct Frame {
    const Json* node;
    std::string pointer;
  };
  std::vector<Frame> stack{{&j, ""}};
  while (!stack.empty()) {
    Frame f = std::move(stack.back());
    stack.pop_back();
    const Json& n = *f.node;
    if (n.is_number_float() && !std::isfinite(n.template get<double>())) return f.pointer;
    if (!n.is_structured()) continue;
    // Children pushed last first, so that they are visited in document order.
    std::vector<Frame> children;
    if (n.is_array()) {
      for (std::size_t i = 0; i < n.size(); ++i) children.push_back({&n[i], f.pointer + "/" + std::to_string(i)});
    } else {
      for (auto it = n.begin(); it != n.end(); ++it) children.push_back({&it.value(), f.pointer + "/" + token(it.key())});
    }
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(std::move(*it));
  }
  return std::nullopt;
}

}  // namespace sinew
