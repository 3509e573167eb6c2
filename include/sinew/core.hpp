// The core layer in one include: the rig, per-character state, the paper's solver, clips, the
// Skeleton, the draw list and the crowd path. Depends on glm only (no XML, files or GL).
#pragma once

#include "sinew/core/batch.hpp"
#include "sinew/core/clip.hpp"
#include "sinew/core/description.hpp"
#include "sinew/core/diagnostics.hpp"
#include "sinew/core/draw.hpp"
#include "sinew/core/limits.hpp"
#include "sinew/core/math.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/skeleton.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/version.hpp"
