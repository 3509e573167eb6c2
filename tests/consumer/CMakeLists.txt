# A project that uses sinew, the way its users would take it in. SINEW_FROM picks the way:
#   package       find_package(sinew) from an installed prefix (CMAKE_PREFIX_PATH)
#   subdirectory  add_subdirectory(SINEW_SOURCE_DIR)
#   fetchcontent  FetchContent from SINEW_GIT_REPOSITORY at SINEW_GIT_TAG (a file:// clone here)
# tests/package builds it each way and runs it on sinew's arm and cliff scene.
cmake_minimum_required(VERSION 3.25)
project(sinew_consumer LANGUAGES CXX)

set(SINEW_FROM package CACHE STRING "How to get sinew: package, subdirectory or fetchcontent")
if(SINEW_FROM STREQUAL "package")
  find_package(sinew 0.2 CONFIG REQUIRED COMPONENTS render)
elseif(SINEW_FROM STREQUAL "subdirectory")
  add_subdirectory(${SINEW_SOURCE_DIR} sinew)
elseif(SINEW_FROM STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(sinew GIT_REPOSITORY ${SINEW_GIT_REPOSITORY} GIT_TAG ${SINEW_GIT_TAG})
  FetchContent_MakeAvailable(sinew)
else()
  message(FATAL_ERROR "SINEW_FROM='${SINEW_FROM}': give package, subdirectory or fetchcontent")
endif()

# No C++ standard set here: sinew::core asks for C++20 itself.
add_executable(sinew_consumer consumer.cpp)
target_link_libraries(sinew_consumer PRIVATE sinew::core sinew::io sinew::physics sinew::scene sinew::render)
