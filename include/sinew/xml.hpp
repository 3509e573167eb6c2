// Reading skeletons and clips from XML (docs/format.md): the edge between files and the core.
// Every reader reports all the errors it finds, in file order, as FILE:LINE:COL diagnostics.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "sinew/clip.hpp"
#include "sinew/description.hpp"
#include "sinew/diagnostics.hpp"
#include "sinew/rig.hpp"
#include "sinew/skeleton.hpp"

namespace sinew {

// The whole content of a file; a missing, unreadable, empty, binary or huge (> 64 MiB) file is
// an error naming it.
Result<std::string> read_text_file(const std::string& path);

// A document's root element, for dispatching on its kind.
struct RootElement {
  std::string name;  // "skeleton", "animation", ...
  SourceLoc loc;
};
Result<RootElement> xml_root(std::string_view text, const std::string& source);

// Reads a <skeleton> document into a description. Errors go to errors, and elements with errors
// are marked broken, so compile() can still find the others. nullopt when the document cannot be
// read at all (not UTF-8, malformed XML, another root element).
std::optional<SkeletonDesc> read_skeleton_xml(std::string_view text, const std::string& source,
                                              Diagnostics& errors);
std::optional<ClipDesc> read_clip_xml(std::string_view text, const std::string& source,
                                      Diagnostics& errors);

// The description alone, or every reading error.
Result<SkeletonDesc> parse_skeleton_xml(std::string_view text, const std::string& source);
Result<ClipDesc> parse_clip_xml(std::string_view text, const std::string& source);

// Reads and compiles a skeleton: every reading and compiling error, in file order.
Result<std::shared_ptr<const Rig>> compile_skeleton_xml(std::string_view text, const std::string& source);

// Reads and checks a clip without a skeleton (muscle IDs are not checked).
Result<ClipDesc> check_clip_xml(std::string_view text, const std::string& source);

// Reads, checks and binds a clip to rig's muscles.
Result<std::shared_ptr<const Clip>> compile_clip_xml(std::string_view text, const std::string& source,
                                                     const Rig& rig);

// The same from files.
Result<std::shared_ptr<const Rig>> load_rig(const std::string& path);
Result<std::shared_ptr<const Clip>> load_clip(const std::string& path, const Rig& rig);

// A Skeleton (the paper's forward-facing class) from a file or from XML text.
Result<Skeleton> load_skeleton(const std::string& path);
Result<Skeleton> parse_skeleton(std::string_view xml, const std::string& source = "<string>");

}  // namespace sinew
