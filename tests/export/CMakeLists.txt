# Exports checked by tools no one here wrote: the Khronos glTF validator (npm, installed into the
# build tree by scripts/install-export-tools.sh) and Blender 3.4 (scripts/install-deps.sh).
set(M ${PROJECT_SOURCE_DIR}/models)
set(TOOLS ${CMAKE_BINARY_DIR}/tools)

add_test(NAME export.install_validator
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/install-export-tools.sh ${TOOLS})
set_tests_properties(export.install_validator PROPERTIES FIXTURES_SETUP gltf_validator LABELS export TIMEOUT 600)

# Zero errors and zero warnings for every bundled model and clip, as .gltf and .glb, and for the
# ball-jointed arm (data/) reaching.
set(BALL ${CMAKE_CURRENT_SOURCE_DIR}/data/ball_arm.xml)
set(BALL_CLIP ${CMAKE_CURRENT_SOURCE_DIR}/data/ball_arm_reach.xml)
add_test(NAME export.gltf_validator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate.sh $<TARGET_FILE:sinew> ${M} ${TOOLS}/node_modules
                 ${CMAKE_CURRENT_BINARY_DIR}/validated ${BALL} ${BALL_CLIP})
set_tests_properties(export.gltf_validator PROPERTIES FIXTURES_REQUIRED gltf_validator LABELS export TIMEOUT 900)

# Blender imports the .glb and the .bvh and finds sinew's bone names and joint positions.
find_program(BLENDER blender REQUIRED)
# model and clip: names in models/ and models/clips/, or absolute paths.
function(sinew_blender_test name model clip)
  if(NOT IS_ABSOLUTE ${model})
    set(model ${M}/${model})
  endif()
  if(NOT IS_ABSOLUTE ${clip})
    set(clip ${M}/clips/${clip})
  endif()
  add_test(NAME export.blender.${name}
           COMMAND ${BLENDER} -b --factory-startup --python-exit-code 3
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py --
                   $<TARGET_FILE:sinew> ${model} ${clip} ${CMAKE_CURRENT_BINARY_DIR}/blender_${name} ${ARGN})
  # A Python exception exits 3 and a failed check 1; either fails the test.
  set_tests_properties(export.blender.${name} PROPERTIES LABELS "export;blender" TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "blender: glb and bvh match sinew pose"
                       FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
endfunction()
sinew_blender_test(human_wave human.xml wave.xml)
sinew_blender_test(human_kick_moved human.xml kick.xml --translate 0.5,0,-1 --rotate 1,2,0.5,40 --scale 1.3)
sinew_blender_test(dog_walk_turned dog.xml dog_walk.xml --rotate 0,1,0,-120 --scale 0.8)
sinew_blender_test(ball_arm_reach ${BALL} ${BALL_CLIP} --translate 0.2,0,0.3 --rotate 0.3,1,0.2,35 --scale 1.2)

# The ball arm's rotations through the writers and back: BVH channels composed as Rz·Rx·Ry, and
# glTF rotation channels read by tinygltf, against the recording, every frame.
find_package(TinyGLTF REQUIRED)
add_executable(sinew_ball_export_test ball_export_test.cpp)
target_link_libraries(sinew_ball_export_test PRIVATE sinew_io TinyGLTF::TinyGLTF GTest::gtest_main)
target_compile_definitions(sinew_ball_export_test PRIVATE SINEW_EXPORT_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(sinew_ball_export_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS export)

# A physics scene: its ragdoll's free root and giving joints, against `sinew simulate`.
add_test(NAME export.blender.scene_cliff
         COMMAND ${BLENDER} -b --factory-startup --python-exit-code 3
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py --
                 $<TARGET_FILE:sinew> ${M}/scenes/cliff.xml --scene ${CMAKE_CURRENT_BINARY_DIR}/blender_scene_cliff)
set_tests_properties(export.blender.scene_cliff PROPERTIES LABELS "export;blender" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "blender: glb and bvh match sinew pose"
                     FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
