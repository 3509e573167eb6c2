// The physics layer in one include: the ragdoll World and the scene driver (library
// sinew::physics). Scenes are read from XML by sinew/io/scene.hpp (library sinew::scene).
#pragma once

#include "sinew/core.hpp"
#include "sinew/physics/scene.hpp"
#include "sinew/physics/world.hpp"
