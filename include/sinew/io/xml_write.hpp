// Writing skeletons and clips as XML (docs/format.md), the inverse of xml.hpp's readers: what is
// written reads back into the same description, every number exactly (shortest round-trip form;
// -0 is written as 0).
#pragma once

#include <string>

#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"

namespace sinew {

// A <skeleton version="1"> document of desc: every attribute written, defaults included.
std::string write_skeleton_xml(const SkeletonDesc& desc);

// An <animation> document of desc.
std::string write_clip_xml(const ClipDesc& desc);

}  // namespace sinew
