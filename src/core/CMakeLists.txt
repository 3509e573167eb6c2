# Core: rig, state, solver, clips. Depends on glm only: no XML, no files, no GL.
add_library(sinew_core
  math.cpp
  diagnostics.cpp
  joints.cpp
  rig.cpp
  solver.cpp
  clip.cpp
  skeleton.cpp
  draw.cpp)
add_library(sinew::core ALIAS sinew_core)
set_target_properties(sinew_core PROPERTIES EXPORT_NAME core)
# The public headers, and sinew/version.hpp generated beside them in the build tree.
target_include_directories(sinew_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sinew_core PUBLIC cxx_std_20)
target_link_libraries(sinew_core PUBLIC glm::glm)
target_compile_definitions(sinew_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

# The crowd path (batch.hpp): its inner loop is built to vectorise (-O3; sqrt without errno),
# and it splits blocks of characters over OpenMP threads when OpenMP is found.
option(SINEW_NATIVE "Build the batch loop for this machine's CPU (-march=native)" OFF)
target_sources(sinew_core PRIVATE batch.cpp)
set_property(SOURCE batch.cpp APPEND PROPERTY COMPILE_OPTIONS
  $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math $<$<BOOL:${SINEW_NATIVE}>:-march=native>)
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(sinew_core PRIVATE OpenMP::OpenMP_CXX)
endif()
