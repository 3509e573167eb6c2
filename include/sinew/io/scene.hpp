// Reading scenes (docs/format.md, "Scene files"): a physics world described in XML, with
// characters loaded from their own model files, projectiles, colliders and timed events.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/core/diagnostics.hpp"
#include "sinew/physics/scene.hpp"

namespace sinew {

// Reads a scene; model and clip paths are relative to the scene file's folder (base_dir for
// parse_scene). All errors of the scene and of the files it names, in file order. A rate > 0
// replaces the scene's steps a second, and a solver the scene's.
Result<std::unique_ptr<Scene>> load_scene(const std::string& path, double rate = 0.0,
                                          std::optional<Solver> solver = std::nullopt);
Result<std::unique_ptr<Scene>> parse_scene(std::string_view text, const std::string& source,
                                           const std::string& base_dir, double rate = 0.0,
                                           std::optional<Solver> solver = std::nullopt);

}  // namespace sinew
