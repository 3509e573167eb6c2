// The character solver a physics test binary checks: xpbd, or articulated when built with
// SINEW_TEST_ARTICULATED. tests/CMakeLists.txt builds the world and scene tests once for each,
// so that both solvers meet the same physical checks.
#pragma once

#include <optional>

#include "sinew/physics/world.hpp"

namespace sinew::test {

#ifdef SINEW_TEST_ARTICULATED
inline constexpr Solver kSolver = Solver::articulated;
#else
inline constexpr Solver kSolver = Solver::xpbd;
#endif

// The default settings, with the solver under test.
inline PhysicsSettings physics_settings() {
  PhysicsSettings s;
  s.solver = kSolver;
  return s;
}

}  // namespace sinew::test
