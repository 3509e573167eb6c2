// Reading skeletons and clips from XML (docs/format.md): the edge between files and the core.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sinew/clip.hpp"
#include "sinew/description.hpp"
#include "sinew/diagnostics.hpp"
#include "sinew/rig.hpp"

namespace sinew {

// The whole content of a file; a missing, unreadable or binary file is an error naming it.
Result<std::string> read_text_file(const std::string& path);

// The name of the document's root element ("skeleton", "animation", ...), for dispatching.
Result<std::string> xml_root_name(std::string_view text, const std::string& source);

// Parses a <skeleton> document into a description, reporting every error found.
Result<SkeletonDesc> parse_skeleton_xml(std::string_view text, const std::string& source);

// Parses an <animation> document into a description, reporting every error found.
Result<ClipDesc> parse_clip_xml(std::string_view text, const std::string& source);

// Reads, parses and compiles a skeleton file.
Result<std::shared_ptr<const Rig>> load_rig(const std::string& path);

// Reads, parses, checks and binds a clip file to rig.
Result<std::shared_ptr<const Clip>> load_clip(const std::string& path, const Rig& rig);

}  // namespace sinew
