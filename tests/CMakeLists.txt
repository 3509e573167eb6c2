find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(sinew_tests
  core/math_test.cpp
  core/rig_test.cpp
  core/solver_test.cpp
  core/clip_test.cpp
  core/skeleton_test.cpp
  core/draw_test.cpp
  core/batch_test.cpp
  core/joint_test.cpp
  io/file_test.cpp
  io/text_test.cpp
  io/xml_test.cpp
  io/xml_write_test.cpp
  io/scene_limits_test.cpp
  io/json_check_test.cpp
  models_test.cpp
  viewer/session_test.cpp)
target_include_directories(sinew_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_tests PRIVATE sinew_io sinew_scene sinew_viewer_session nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_tests PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                           SINEW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/core/data")
gtest_discover_tests(sinew_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_subdirectory(cli)
# A scene that runs away is reported at the element of the body that ran away (SCENE:LINE:COL).
foreach(solver articulated xpbd)
  add_test(NAME cli.simulate_runaway_place_${solver} COMMAND ${CMAKE_COMMAND}
           "-DARGS=$<TARGET_FILE:sinew>|simulate|${CMAKE_CURRENT_SOURCE_DIR}/physics/data/runaway_scene.xml|--solver|${solver}"
           -DEXIT=2 "-DSTDERR=runaway_scene.xml:5:3: error: bone '[a-z_]+' of character 'victim' ran away at t = "
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
  set_tests_properties(cli.simulate_runaway_place_${solver} PROPERTIES LABELS cli)
endforeach()
add_subdirectory(fuzz)  # the fuzz targets' replay over their seeds and regressions

# Exports read back by tools no one here wrote: tinygltf (C++), the Khronos glTF validator (npm)
# and Blender (tests/export).
find_package(TinyGLTF REQUIRED)
add_executable(sinew_export_test io/export_test.cpp)
target_include_directories(sinew_export_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_export_test PRIVATE sinew_io TinyGLTF::TinyGLTF GTest::gtest_main)
target_compile_definitions(sinew_export_test PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(sinew_export_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS export TIMEOUT 600)  # debug builds simulate scenes slowly
# Scene exports are checked through the CLI against `sinew simulate`.
target_compile_definitions(sinew_export_test PRIVATE SINEW_EXE="$<TARGET_FILE:sinew>")
target_link_libraries(sinew_export_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(sinew_export_test sinew)
add_subdirectory(export)
# MuJoCo's mj_kinematics against the rotations `sinew pose` reports (tests/mujoco).
add_subdirectory(mujoco)

# Physics: the ragdoll world, checked against physical laws rather than snapshots.
add_executable(sinew_physics_tests physics/world_test.cpp physics/scene_test.cpp physics/articulation_test.cpp physics/ccd_test.cpp physics/scale_test.cpp
               physics/property_test.cpp physics/ball_articulated_test.cpp physics/ball_xpbd_test.cpp)
# (src/physics: the private articulation.hpp and world_impl.hpp, for solver_util.hpp)
target_include_directories(sinew_physics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/physics)
target_link_libraries(sinew_physics_tests PRIVATE sinew_scene GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_physics_tests PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                  SINEW_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(sinew_physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# The same world and scene checks with the articulated character solver (solver_util.hpp).
add_executable(sinew_physics_articulated_tests physics/world_test.cpp physics/scene_test.cpp physics/ccd_test.cpp physics/scale_test.cpp
               physics/property_test.cpp)
target_include_directories(sinew_physics_articulated_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/physics)
target_link_libraries(sinew_physics_articulated_tests PRIVATE sinew_scene GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_physics_articulated_tests PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                              SINEW_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden" SINEW_TEST_ARTICULATED)
gtest_discover_tests(sinew_physics_articulated_tests TEST_PREFIX "Articulated." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Steps allocate nothing: its own binary, since it replaces the global operator new.
add_executable(sinew_physics_alloc_test physics/alloc_test.cpp)
target_include_directories(sinew_physics_alloc_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/physics)
target_link_libraries(sinew_physics_alloc_test PRIVATE sinew_physics sinew_io GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_physics_alloc_test PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(sinew_physics_alloc_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_executable(sinew_physics_articulated_alloc_test physics/alloc_test.cpp)
target_include_directories(sinew_physics_articulated_alloc_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/physics)
target_link_libraries(sinew_physics_articulated_alloc_test PRIVATE sinew_physics sinew_io GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_physics_articulated_alloc_test PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models" SINEW_TEST_ARTICULATED)
gtest_discover_tests(sinew_physics_articulated_alloc_test TEST_PREFIX "Articulated." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The library as other projects take it in (tests/package).
add_subdirectory(package)

# The house limits on src/ and apps/: files of at most 700 lines, functions of at most 120, unless
# they state why (tests/code/check_sizes.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME code.sizes COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/code/check_sizes.py ${PROJECT_SOURCE_DIR})

# One version: the README's, `sinew --version`'s and the glTF generator's (tests/io) are project()'s.
add_test(NAME docs.version COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                                   -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/code/docs_version.cmake)
