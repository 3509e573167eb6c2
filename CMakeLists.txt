cmake_minimum_required(VERSION 3.25)
# The one place the version is written: version.hpp, `sinew --version`, the CMake package's version
# file, the pkg-config files and the .deb all take it from here.
project(sinew VERSION 0.2.0
        DESCRIPTION "Muscle-driven character animation: rigs, muscles, ragdoll physics"
        LANGUAGES CXX)

# The libraries ask for C++20 of their consumers themselves (cxx_std_20 in src/core); this is for
# sinew's own apps, tests and benchmarks, and does not reach a project that adds sinew.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Built on its own, sinew builds everything; added to another project (add_subdirectory,
# FetchContent), only the libraries, and it looks for only the packages they need.
option(SINEW_BUILD_APPS "Build the sinew tool and the viewer (CLI11, GLFW, Dear ImGui, libpng)" ${PROJECT_IS_TOP_LEVEL})
option(SINEW_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(SINEW_BUILD_TESTS "Build the unit, CLI and packaging tests (needs SINEW_BUILD_APPS)" ${PROJECT_IS_TOP_LEVEL})
option(SINEW_BUILD_BENCH "Build the google-benchmark suites (needs SINEW_BUILD_APPS)" ${PROJECT_IS_TOP_LEVEL})
option(SINEW_INSTALL "Install the libraries, headers, CMake package and pkg-config files" ${PROJECT_IS_TOP_LEVEL})
option(SINEW_FUZZ "Build the libFuzzer targets (needs clang; see scripts/fuzz.sh)" OFF)

# The tests run the sinew tool and the benchmarks draw through its headless context.
if(SINEW_BUILD_TESTS AND NOT SINEW_BUILD_APPS)
  message(FATAL_ERROR "SINEW_BUILD_TESTS needs SINEW_BUILD_APPS=ON: the CLI tests run the sinew tool")
endif()
if(SINEW_BUILD_BENCH AND NOT SINEW_BUILD_APPS)
  message(FATAL_ERROR "SINEW_BUILD_BENCH needs SINEW_BUILD_APPS=ON: the render benchmark uses the tool's headless context")
endif()

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

include(GNUInstallDirs)
# Static by default (BUILD_SHARED_LIBS off): the tool and benchmarks stay the code measured so far
# (no -fPIC, no interposable calls in the solvers' hot loops), so the deterministic hashes and
# timings stand. Built shared, the installed tool finds its libraries beside it.
if(BUILD_SHARED_LIBS)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# What the libraries need. glm is public (the headers use it); pugixml, nlohmann_json (sinew_io),
# epoxy (sinew_render) and OpenMP (sinew_core, when found) are private, but the libraries are
# static, so the installed package finds them again for the link (cmake/sinewConfig.cmake.in).
find_package(glm REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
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

# sinew/version.hpp, generated into the build tree and installed beside the other headers.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/sinew/version.hpp @ONLY)

add_subdirectory(src/core)
add_subdirectory(src/physics)
add_subdirectory(src/io)
add_subdirectory(src/render)

# Each library, built shared, is versioned by project()'s version (0.x: the ABI is the minor's).
foreach(_sinew_lib IN ITEMS sinew_core sinew_io sinew_scene sinew_physics sinew_render)
  set_target_properties(${_sinew_lib} PROPERTIES VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endforeach()

if(SINEW_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(PNG REQUIRED)
  # The viewer's logic (no window): sessions, recording, reload, scripts; apps/viewer/viewer.cpp is
  # its GLFW + Dear ImGui front, linked into the sinew tool.
  add_library(sinew_viewer_session STATIC apps/viewer/session.cpp apps/viewer/joint_view.cpp)
  target_include_directories(sinew_viewer_session PUBLIC apps/viewer)
  target_link_libraries(sinew_viewer_session PUBLIC sinew_io sinew_physics)

  add_subdirectory(apps/sinew)
endif()

if(SINEW_BUILD_EXAMPLES OR SINEW_BUILD_TESTS)  # the tests run the quickstart
  add_subdirectory(examples)
endif()

if(SINEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINEW_FUZZ AND NOT SINEW_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # the libFuzzer targets (with the tests: tests/ adds them)
endif()
if(SINEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SINEW_INSTALL)
  include(cmake/install.cmake)
endif()
