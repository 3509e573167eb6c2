# Packaging: install, find_package, pkg-config, add_subdirectory, FetchContent and the .deb, checked
# from a consumer project (tests/consumer) by run.cmake. Each builds with both cores, so they take
# turns (RESOURCE_LOCK); the libraries' builds go through ccache when there is one.
find_program(SINEW_CCACHE ccache)
set(launcher ${CMAKE_CXX_COMPILER_LAUNCHER})
if(NOT launcher AND SINEW_CCACHE)
  set(launcher ${SINEW_CCACHE})
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR})

function(sinew_package_test step)
  add_test(NAME package.${step}
           COMMAND ${CMAKE_COMMAND} -DSTEP=${step} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${work} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                   -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DVERSION=${PROJECT_VERSION}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLAUNCHER=${launcher}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
  set_tests_properties(package.${step} PROPERTIES LABELS package TIMEOUT 1200 RESOURCE_LOCK sinew_package ${ARGN})
endfunction()

sinew_package_test(install FIXTURES_SETUP sinew_prefix)
sinew_package_test(find_package FIXTURES_REQUIRED sinew_prefix)
sinew_package_test(pkg_config FIXTURES_REQUIRED sinew_prefix)
sinew_package_test(subdirectory)
# FetchContent clones the repository: only from a git checkout.
find_package(Git QUIET)
if(Git_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  sinew_package_test(fetchcontent)
else()
  message(STATUS "package.fetchcontent left out: ${PROJECT_SOURCE_DIR} is not a git checkout")
endif()
sinew_package_test(deb)
