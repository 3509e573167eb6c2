// The tool's JSON output policy: every number written is finite. A state that is not (a bug
// upstream: the readers' ranges keep every derived quantity finite) fails as an internal error,
// exit 1, naming where, before a byte is written; never printed as null.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sinew/io/json_check.hpp"

namespace sinew::cli {

// Throws std::runtime_error (main() exits 1) unless every number in j is finite; what names the
// output ("the pose") in the message.
inline void require_finite(const nlohmann::ordered_json& j, const std::string& what) {
  if (const std::optional<std::string> at = first_non_finite(j)) {
    throw std::runtime_error("internal error (please report): " + what + " holds a non-finite number at " +
                             "JSON pointer '" + *at + "'; nothing was written");
  }
}

}  // namespace sinew::cli
