// Reading skeletons and clips from XML (docs/format.md): the edge between files and the core.
// Every reader reports all the errors it finds, in file order, as FILE:LINE:COL diagnostics.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "sinew/core/clip.hpp"
#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/skeleton.hpp"

namespace sinew {

// Reads a <skeleton> document into a description. Errors go to errors, and elements with errors
// are marked broken, so compile() can still find the others. nullopt when the document cannot be
// read at all (not UTF-8, malformed XML, another root element).
std::optional<SkeletonDesc> read_skeleton_xml(std::string_view text, const std::string& source,
                                              Diagnostics& errors);

// A clip's description alone, or every reading error.
Result<ClipDesc> parse_clip_xml(std::string_view text, const std::string& source);

// Reads and compiles a skeleton: every reading and compiling error, in file order.
Result<std::shared_ptr<const Rig>> compile_skeleton_xml(std::string_view text, const std::string& source);

// Reads, checks and binds a clip to rig's muscles.
Result<std::shared_ptr<const Clip>> compile_clip_xml(std::string_view text, const std::string& source,
                                                     const Rig& rig);

// What a skeleton or clip document holds once checked by check_xml().
struct CheckedXml {
  std::shared_ptr<const Rig> rig;     // a <skeleton>, compiled
  std::optional<ClipDesc> clip;       // an <animation>, checked
  std::shared_ptr<const Clip> bound;  // an <animation> bound to the rig given to check_xml()
};

// Reads a skeleton or an animation document, whichever it holds, in one parse, and checks it: a
// skeleton is compiled; a clip is checked, and bound to rig when one is given.
Result<CheckedXml> check_xml(std::string_view text, const std::string& source, const Rig* rig = nullptr);

// The same from files.
Result<std::shared_ptr<const Rig>> load_rig(const std::string& path);
Result<std::shared_ptr<const Clip>> load_clip(const std::string& path, const Rig& rig);

// A Skeleton (the paper's forward-facing class) from a file or from XML text.
Result<Skeleton> load_skeleton(const std::string& path);
Result<Skeleton> parse_skeleton(std::string_view xml, const std::string& source = "<string>");

}  // namespace sinew
