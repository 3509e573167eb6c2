cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SINEW_BUILD_TESTS "Build the unit and CLI tests" ON)
option(SINEW_BUILD_BENCH "Build the google-benchmark suites" ON)
option(SINEW_FUZZ "Build the libFuzzer targets (needs clang; see scripts/fuzz.sh)" OFF)

find_package(glm REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endif()

if(SINEW_FUZZ)
  # Everything instrumented, so the fuzzer sees coverage inside the libraries too.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Core: rig, state, solver, clips. Depends on glm only: no XML, no files, no GL.
add_library(sinew_core
  src/core/math.cpp
  src/core/diagnostics.cpp
  src/core/rig.cpp
  src/core/solver.cpp
  src/core/clip.cpp
  src/core/skeleton.cpp
  src/core/draw.cpp)
target_include_directories(sinew_core PUBLIC include)
target_link_libraries(sinew_core PUBLIC glm::glm)
target_compile_definitions(sinew_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

# The crowd path (batch.hpp): its inner loop is built to vectorise (-O3; sqrt without errno),
# and it splits blocks of characters over OpenMP threads when OpenMP is found.
option(SINEW_NATIVE "Build the batch loop for this machine's CPU (-march=native)" OFF)
target_sources(sinew_core PRIVATE src/core/batch.cpp)
set_property(SOURCE src/core/batch.cpp APPEND PROPERTY COMPILE_OPTIONS
  $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math $<$<BOOL:${SINEW_NATIVE}>:-march=native>)
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(sinew_core PRIVATE OpenMP::OpenMP_CXX)
endif()

# IO: XML readers for skeletons and clips (pugixml), the edge between files and the core.
add_library(sinew_io
  src/io/text.cpp
  src/io/xml.cpp
  src/io/xml_write.cpp
  src/io/recording.cpp
  src/io/gltf.cpp
  src/io/bvh.cpp)
target_link_libraries(sinew_io PUBLIC sinew_core PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json)

# Render: the OpenGL 3.3 core renderer over the core's draw list; it draws into whatever context
# the caller made and makes none itself.
add_library(sinew_render src/render/renderer.cpp)
target_link_libraries(sinew_render PUBLIC sinew_core PRIVATE PkgConfig::EPOXY)

# The viewer's logic (no window): sessions, recording, reload, scripts; apps/viewer/viewer.cpp is
# its GLFW + Dear ImGui front, linked into the sinew tool.
add_library(sinew_viewer_session STATIC apps/viewer/session.cpp)
target_include_directories(sinew_viewer_session PUBLIC apps/viewer)
target_link_libraries(sinew_viewer_session PUBLIC sinew_io sinew_physics)

# Physics: the ragdoll world over the compiled rig (XPBD rigid bodies). Depends on the core only.
add_library(sinew_physics src/physics/world.cpp src/physics/articulation.cpp)
target_link_libraries(sinew_physics PUBLIC sinew_core)
# Its solver's small quaternion and vector helpers inline at -O3; sqrt without errno. No
# -ffast-math: the runaway check relies on isfinite.
set_property(SOURCE src/physics/world.cpp src/physics/articulation.cpp APPEND PROPERTY COMPILE_OPTIONS
  $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math)

# Scenes: the XML reader for physics scenes (pugixml), over the physics world and the readers.
add_library(sinew_scene src/io/scene.cpp)
target_link_libraries(sinew_scene PUBLIC sinew_physics sinew_io PRIVATE pugixml::pugixml)

add_subdirectory(apps/sinew)

add_executable(sinew_quickstart examples/quickstart.cpp)
target_link_libraries(sinew_quickstart PRIVATE sinew_io)

if(SINEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINEW_FUZZ)
  add_executable(sinew_fuzz_xml tests/fuzz/fuzz_xml.cpp)
  target_link_libraries(sinew_fuzz_xml PRIVATE sinew_io)
  target_link_options(sinew_fuzz_xml PRIVATE -fsanitize=fuzzer)
endif()
if(SINEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
