# MuJoCo cross-check (issue 20): MuJoCo's mj_kinematics, given the local rotations `sinew pose`
# reports, puts every bone where sinew does, in random poses. MuJoCo comes from PyPI into the build
# tree (install_mujoco.sh, a fixture); the check cannot skip: without MuJoCo the fixture fails and
# the checks do not pass, and a check passes only on its success line.
set(VENV ${CMAKE_BINARY_DIR}/mujoco-venv)
add_test(NAME mujoco.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_mujoco.sh ${VENV})
set_tests_properties(mujoco.install PROPERTIES FIXTURES_SETUP mujoco LABELS mujoco TIMEOUT 900)

function(sinew_mujoco_check name model)
  add_test(NAME mujoco.kinematics.${name}
           COMMAND ${VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/check_kinematics.py $<TARGET_FILE:sinew> ${model} ${ARGN})
  set_tests_properties(mujoco.kinematics.${name} PROPERTIES FIXTURES_REQUIRED mujoco LABELS mujoco TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "bones in [0-9]+ random poses .* within .* of the model's size"
                       FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
endfunction()
sinew_mujoco_check(human ${PROJECT_SOURCE_DIR}/models/human.xml)
sinew_mujoco_check(dog ${PROJECT_SOURCE_DIR}/models/dog.xml)
sinew_mujoco_check(ball_arm ${PROJECT_SOURCE_DIR}/tests/export/data/ball_arm.xml)
