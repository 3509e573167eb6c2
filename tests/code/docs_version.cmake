# The README names the one version (project() in the top-level CMakeLists.txt): its
# find_package line asks for MAJOR.MINOR and it says what `sinew --version` prints.
# cmake -DREADME=... -DVERSION=X.Y.Z -P docs_version.cmake
file(READ ${README} text)
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" major_minor ${VERSION})
string(REGEX MATCH "find_package\\(sinew ([0-9.]+) CONFIG REQUIRED\\)" found "${text}")
if(NOT found OR NOT CMAKE_MATCH_1 STREQUAL major_minor)
  message(FATAL_ERROR "${README}: find_package(sinew ${CMAKE_MATCH_1} ...) should ask for ${major_minor}, the version in CMakeLists.txt's project()")
endif()
string(REGEX MATCH "`sinew --version` prints the version \\(([0-9.]+)\\)" found "${text}")
if(NOT found OR NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "${README}: it should say `sinew --version` prints the version (${VERSION}), not (${CMAKE_MATCH_1})")
endif()
message(STATUS "ok: ${README} names version ${VERSION}")
