# The packaging checks of tests/package, one STEP a run:
#   cmake -DSTEP=<step> -DSOURCE=<sinew source> -DBUILD=<sinew build> -DWORK=<scratch folder>
#         -DGENERATOR=... -DCXX=... -DVERSION=X.Y.Z [-DBUILD_TYPE=...] [-DCXX_FLAGS=...] [-DLAUNCHER=...] -P run.cmake
# install      cmake --install into WORK/prefix; its files and its sinew tool checked
# find_package tests/consumer against WORK/prefix (find_package)
# pkg_config   examples/quickstart.cpp compiled with `pkg-config --cflags --libs sinew-io` from WORK/prefix
# subdirectory tests/consumer with sinew added by add_subdirectory(SOURCE)
# fetchcontent tests/consumer with sinew cloned by FetchContent from file://SOURCE at its HEAD
# deb          cpack -G DEB in BUILD; the .deb inspected, extracted and its sinew run
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK}/prefix)
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
# What the consumer prints on the bundled arm and cliff scene: the elbow at the biceps' limit, and
# 24 steps of 1/240 s of free fall by semi-implicit Euler, g h^2 n (n + 1) / 2 = 0.0511 m
# (tests/consumer/consumer.cpp); the scene's one character after 0.1 s.
string(REPLACE "." "\\." version_re "${VERSION}")
set(consumer_output "^sinew ${version_re}\nelbow at 35\\.0 degrees\nafter 0\\.10 s the upper arm fell 0\\.051 m\nscene 'cliff': 1 character at 0\\.10 s\n$")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${status}): ${cmd}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect what text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what} does not match '${regex}':\n${text}")
  endif()
  message(STATUS "ok: ${what}")
endfunction()

# Configures, builds and runs tests/consumer in WORK/<dir> with the given cache entries.
function(consumer dir)
  # sinew's build type and flags (a sanitizer build's consumers link instrumented libraries).
  set(args -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
  if(LAUNCHER)
    list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${WORK}/${dir} ${args} ${ARGN})
  message(STATUS "configured:\n${out}")
  run(${CMAKE_COMMAND} --build ${WORK}/${dir} -j2)
  run(${WORK}/${dir}/sinew_consumer ${SOURCE}/models)
  expect("sinew_consumer's output" "${out}" "${consumer_output}")
endfunction()

# A library-only consumer must not need the tools' and tests' packages: asking for one would fail.
set(not_needed)
foreach(p CLI11 GTest benchmark glfw3 PNG TinyGLTF)
  list(APPEND not_needed -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
endforeach()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${prefix})
  run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
  # The public headers, exactly: include/sinew and the generated version.hpp, nothing from src/.
  file(GLOB_RECURSE want RELATIVE ${SOURCE}/include ${SOURCE}/include/sinew/*.hpp)
  list(APPEND want sinew/version.hpp)
  file(GLOB_RECURSE got RELATIVE ${prefix}/include ${prefix}/include/*)
  list(SORT want)
  list(SORT got)
  if(NOT want STREQUAL got)
    message(FATAL_ERROR "installed headers differ from include/sinew:\nwant ${want}\ngot  ${got}")
  endif()
  message(STATUS "ok: the installed headers are include/sinew's and version.hpp")
  foreach(f bin/sinew share/sinew/models/human.xml share/sinew/models/clips/wave.xml
            lib/cmake/sinew/sinewConfig.cmake lib/cmake/sinew/sinewConfigVersion.cmake
            lib/pkgconfig/sinew-core.pc lib/pkgconfig/sinew-io.pc share/doc/sinew/LICENSE)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "not installed: ${prefix}/${f}")
    endif()
  endforeach()
  run(${prefix}/bin/sinew --version)
  expect("sinew --version" "${out}" "^sinew ${version_re}\n$")
  run(${prefix}/bin/sinew validate ${prefix}/share/sinew/models/arm.xml)
  expect("installed sinew on its installed arm" "${out}" "ok .*arm.xml: skeleton 'arm'")
elseif(STEP STREQUAL "find_package")
  consumer(find_package -DSINEW_FROM=package -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
elseif(STEP STREQUAL "pkg_config")
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  run(pkg-config --modversion sinew-core sinew-io)
  expect("pkg-config --modversion" "${out}" "^${version_re}\n${version_re}\n$")
  run(pkg-config --cflags --libs sinew-io)
  string(STRIP "${out}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  separate_arguments(cxx_flags UNIX_COMMAND "${CXX_FLAGS}")
  file(MAKE_DIRECTORY ${WORK}/pkg_config)
  run(${CXX} -std=c++20 ${cxx_flags} -o ${WORK}/pkg_config/quickstart ${SOURCE}/examples/quickstart.cpp ${flags})
  run(${WORK}/pkg_config/quickstart ${prefix}/share/sinew/models)
  expect("the quickstart built with pkg-config" "${out}" "elbow at 35.0 degrees.*left hand is at height 1\\.89 m")
elseif(STEP STREQUAL "subdirectory")
  consumer(subdirectory -DSINEW_FROM=subdirectory -DSINEW_SOURCE_DIR=${SOURCE} ${not_needed})
elseif(STEP STREQUAL "fetchcontent")
  # The committed tree as a user's clone gets it (so a file left out of git fails here).
  find_package(Git REQUIRED)
  run(${GIT_EXECUTABLE} -C ${SOURCE} rev-parse HEAD)
  string(STRIP "${out}" head)
  consumer(fetchcontent -DSINEW_FROM=fetchcontent -DSINEW_GIT_REPOSITORY=file://${SOURCE} -DSINEW_GIT_TAG=${head}
           -DFETCHCONTENT_QUIET=OFF ${not_needed})
elseif(STEP STREQUAL "deb")
  file(REMOVE_RECURSE ${WORK}/deb)
  run(cpack -G DEB --config ${BUILD}/CPackConfig.cmake -B ${WORK}/deb)
  file(GLOB deb ${WORK}/deb/sinew_*.deb)
  list(LENGTH deb n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected one sinew_*.deb in ${WORK}/deb, found: ${deb}")
  endif()
  message(STATUS "built ${deb}")
  run(dpkg-deb -I ${deb})
  message(STATUS "dpkg-deb -I:\n${out}")
  expect("the package's name" "${out}" "\n Package: sinew\n")
  expect("the package's version" "${out}" "\n Version: ${version_re}\n")
  expect("the package's Depends (dpkg-shlibdeps)" "${out}" "\n Depends: [^\n]*libc6[^\n]*libpugixml")
  run(dpkg-deb -c ${deb})
  foreach(f usr/bin/sinew usr/share/sinew/models/human.xml usr/include/sinew/version.hpp
            usr/lib/cmake/sinew/sinewConfig.cmake usr/lib/pkgconfig/sinew-io.pc usr/lib/libsinew_core.a)
    expect("the package holds /${f}" "${out}" " \\./${f}\n")
  endforeach()
  set(root ${WORK}/deb/root)
  run(dpkg-deb -x ${deb} ${root})
  # Static libraries: the tool needs no LD_LIBRARY_PATH.
  run(${root}/usr/bin/sinew --version)
  expect("the packaged sinew --version" "${out}" "^sinew ${version_re}\n$")
  run(${root}/usr/bin/sinew validate ${root}/usr/share/sinew/models/dog.xml)
  expect("the packaged sinew on its dog" "${out}" "ok .*dog.xml: skeleton 'dog'")
else()
  message(FATAL_ERROR "STEP='${STEP}': give install, find_package, pkg_config, subdirectory, fetchcontent or deb")
endif()
