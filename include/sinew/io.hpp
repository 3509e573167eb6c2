// The io layer in one include: reading and writing skeletons and clips as XML, glTF and BVH
// exports, and the text helpers they share (library sinew::io).
#pragma once

#include "sinew/core.hpp"
#include "sinew/io/export.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/json_check.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"
#include "sinew/io/xml_write.hpp"
