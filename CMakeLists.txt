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

add_subdirectory(src/core)
add_subdirectory(src/physics)
add_subdirectory(src/io)
add_subdirectory(src/render)

# The viewer's logic (no window): sessions, recording, reload, scripts; apps/viewer/viewer.cpp is
# its GLFW + Dear ImGui front, linked into the sinew tool.
add_library(sinew_viewer_session STATIC apps/viewer/session.cpp)
target_include_directories(sinew_viewer_session PUBLIC apps/viewer)
target_link_libraries(sinew_viewer_session PUBLIC sinew_io sinew_physics)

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
