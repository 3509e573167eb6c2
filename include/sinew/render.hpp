// The render layer in one include: the OpenGL 3.3 renderer over the core's draw list (library
// sinew::render).
#pragma once

#include "sinew/core.hpp"
#include "sinew/render/renderer.hpp"
