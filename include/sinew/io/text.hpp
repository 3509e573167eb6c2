// Text helpers shared by the readers and the apps: numbers and vectors as the format and the
// command line write them, and lists for messages.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/math.hpp"

namespace sinew::text {

// A finite decimal number with optional surrounding whitespace, or nullopt.
std::optional<double> parse_number(std::string_view s);

// Exactly out.size() finite numbers separated by whitespace and/or single commas.
bool parse_numbers(std::string_view s, std::span<double> out);

// Three numbers as parse_numbers reads them, or nullopt.
std::optional<Vec3> parse_vec3(std::string_view s);

// The items with sep between them, for lists in messages: "a, b, c".
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");

}  // namespace sinew::text
