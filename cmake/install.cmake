# Installing sinew: the libraries, the public headers (include/sinew and the generated
# version.hpp; src/ headers stay private), the CMake package sinew::*, pkg-config files for
# sinew-core and sinew-io, the bundled models, the sinew tool (apps/sinew) and the .deb (CPack).
include(CMakePackageConfigHelpers)

set(SINEW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
get_target_property(_sinew_type sinew_core TYPE)
if(_sinew_type STREQUAL "STATIC_LIBRARY")
  set(SINEW_STATIC TRUE)
else()
  set(SINEW_STATIC FALSE)
endif()
# src/core links OpenMP when it finds it (its target is visible there only).
get_target_property(_sinew_core_libs sinew_core LINK_LIBRARIES)
if("OpenMP::OpenMP_CXX" IN_LIST _sinew_core_libs)
  set(SINEW_OPENMP TRUE)
else()
  set(SINEW_OPENMP FALSE)
endif()

# The renderer in an export set of its own, so that a consumer without epoxy still gets the rest.
install(TARGETS sinew_core sinew_io sinew_physics sinew_scene EXPORT sinewTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sinew_render EXPORT sinewRenderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sinew DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/sinew/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
install(EXPORT sinewTargets NAMESPACE sinew:: DESTINATION ${SINEW_CMAKE_DIR})
install(EXPORT sinewRenderTargets NAMESPACE sinew:: DESTINATION ${SINEW_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sinewConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sinewConfig.cmake INSTALL_DESTINATION ${SINEW_CMAKE_DIR})
# 0.x: a minor version may change the API, so 0.2.x satisfies a request for 0.2 (or 0.2.y, y <= x)
# but not 0.1 or 0.3; from 1.0 on this becomes SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sinewConfig.cmake ${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake
        DESTINATION ${SINEW_CMAKE_DIR})

# pkg-config. The prefix is found from the .pc file's own place, so the files stay right in a
# relocated prefix (the .deb's /usr, a DESTDIR). With static libraries the dependencies go in
# Requires and Libs, so that a plain `pkg-config --libs` links; shared, they are private.
set(_sinew_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH SINEW_PC_TO_PREFIX /${_sinew_pc_dir} /)
string(REGEX REPLACE "/$" "" SINEW_PC_TO_PREFIX "${SINEW_PC_TO_PREFIX}")
get_target_property(_sinew_defs sinew_core INTERFACE_COMPILE_DEFINITIONS)
list(TRANSFORM _sinew_defs PREPEND -D)
list(JOIN _sinew_defs " " _sinew_cflags)
set(_sinew_omp "")
if(SINEW_OPENMP)
  set(_sinew_omp "${OpenMP_CXX_FLAGS}")
endif()

function(sinew_pkg_config name lib description requires requires_private libs_private)
  set(SINEW_PC_NAME ${name})
  set(SINEW_PC_LIB ${lib})
  set(SINEW_PC_DESCRIPTION "${description}")
  set(SINEW_PC_CFLAGS "${_sinew_cflags}")
  if(SINEW_STATIC)
    set(SINEW_PC_REQUIRES "${requires} ${requires_private}")
    set(SINEW_PC_REQUIRES_PRIVATE "")
    set(SINEW_PC_LIBS "${libs_private}")
    set(SINEW_PC_LIBS_PRIVATE "")
  else()
    set(SINEW_PC_REQUIRES "${requires}")
    set(SINEW_PC_REQUIRES_PRIVATE "${requires_private}")
    set(SINEW_PC_LIBS "")
    set(SINEW_PC_LIBS_PRIVATE "${libs_private}")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/sinew.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc DESTINATION ${_sinew_pc_dir})
endfunction()
sinew_pkg_config(sinew-core sinew_core "sinew core: rigs, muscles, solver, clips" "glm" "" "${_sinew_omp}")
sinew_pkg_config(sinew-io sinew_io "sinew io: XML, glTF and BVH readers and writers" "sinew-core = ${PROJECT_VERSION}"
                 "pugixml nlohmann_json" "")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sinew/models)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The .deb: `cpack -G DEB` in the build folder. One package, sinew: the tool and the models, and
# the libraries, headers and CMake package for building against them (their -dev packages are
# suggested). dpkg-shlibdeps works out Depends from the tool's shared libraries.
set(CPACK_PACKAGE_NAME sinew)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the sinew developers")
set(CPACK_PACKAGE_CONTACT "the sinew developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # executables only: CMake does not strip static libraries
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libglm-dev, libpugixml-dev, nlohmann-json3-dev, libepoxy-dev, pkg-config")
set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/build/;/\\\\.git/;/\\\\.venv/;__pycache__")
if(PROJECT_IS_TOP_LEVEL)  # a project that adds sinew keeps its own packaging
  include(CPack)
endif()
