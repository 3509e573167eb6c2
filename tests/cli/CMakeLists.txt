# CLI tests: exit status and messages of the sinew binary, checked with regular expressions.
set(M ${PROJECT_SOURCE_DIR}/models)
set(D ${CMAKE_CURRENT_SOURCE_DIR}/data)

# sinew_cli_test(NAME EXIT status [STDOUT regex] [STDERR regex] [NO_STDOUT] ARGS args...)
function(sinew_cli_test name)
  cmake_parse_arguments(T "NO_STDOUT" "EXIT;STDOUT;STDERR" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)
  set(defs -DARGS=$<TARGET_FILE:sinew>|${joined} -DEXIT=${T_EXIT})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR=${T_STDERR}")
  endif()
  if(T_NO_STDOUT)
    list(APPEND defs -DNO_STDOUT=1)
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# Help and usage.
sinew_cli_test(help EXIT 0 STDOUT "validate.*info.*pose.*render" ARGS --help)
sinew_cli_test(version EXIT 0 STDOUT "^sinew ${PROJECT_VERSION}\n$" ARGS --version)
sinew_cli_test(render_help EXIT 0 STDOUT "--size.*--camera.*--layers" ARGS render --help)
sinew_cli_test(render_bad_size EXIT 2 STDERR "sinew: error: --size '10x10' must be WxH, whole numbers of pixels from 16 to 8192"
  ARGS render ${M}/arm.xml --size 10x10)
sinew_cli_test(render_bad_extension EXIT 2 STDERR "sinew: error: -o 'x.bmp': write a .png, a frame pattern such as frames/%04d.png, an .mp4 or a .gif"
  ARGS render ${M}/arm.xml -o x.bmp)
sinew_cli_test(render_bad_layer EXIT 2 STDERR "--layers: unknown layer 'muscle' \\(did you mean 'muscles'\\?\\)"
  ARGS render ${M}/arm.xml --layers muscle)
sinew_cli_test(pose_help EXIT 0 STDOUT "--animation.*--time.*--fps" ARGS pose --help)
sinew_cli_test(no_command EXIT 2 STDERR "sinew: error: .*subcommand" ARGS)
sinew_cli_test(unknown_command EXIT 2 STDERR "sinew: error: unknown command 'psoe' \\(did you mean 'pose'\\?\\); the commands are validate, info, pose" ARGS psoe)
sinew_cli_test(unknown_option EXIT 2 STDERR "sinew: error: .*--bogus" ARGS pose ${M}/arm.xml --bogus)

# validate
sinew_cli_test(validate_models EXIT 0 STDOUT "ok .*arm.xml: skeleton 'arm'.*ok .*dog.xml: skeleton 'dog'.*ok .*human.xml: skeleton 'human', [0-9]+ bones"
  ARGS validate ${M}/arm.xml ${M}/dog.xml ${M}/human.xml)
sinew_cli_test(validate_clip_against_skeleton EXIT 0 STDOUT "ok .*wave.xml: animation 'wave', [0-9]+ tracks.*against"
  ARGS validate --skeleton ${M}/human.xml ${M}/clips/wave.xml)
sinew_cli_test(validate_clip_alone EXIT 0 STDOUT "muscle ids not checked" ARGS validate ${M}/clips/wave.xml)
sinew_cli_test(validate_clip_wrong_skeleton EXIT 2 STDERR "wave.xml:[0-9]+:[0-9]+: error: skeleton 'arm' has no muscle"
  ARGS validate --skeleton ${M}/arm.xml ${M}/clips/wave.xml)
sinew_cli_test(validate_reports_every_error EXIT 2
  STDERR "many_errors.xml:4:35: error: end=.0 x 0. is not a vector.*many_errors.xml:5:16: error: unknown attribute .parnet.*many_errors.xml:6:3: error: unknown element <muscel>"
  ARGS validate ${D}/many_errors.xml)
sinew_cli_test(validate_good_and_bad EXIT 2 STDOUT "ok .*arm.xml" STDERR "many_errors.xml"
  ARGS validate ${M}/arm.xml ${D}/many_errors.xml)
sinew_cli_test(validate_missing_file EXIT 2 STDERR "^sinew: error: cannot open '/no/such.xml': No such file or directory"
  ARGS validate /no/such.xml)
sinew_cli_test(validate_empty_file EXIT 2 STDERR "empty.xml:1:1: error: the file is empty" ARGS validate ${D}/empty.xml)
sinew_cli_test(validate_not_xml EXIT 2 STDERR "not_xml.xml:[0-9]+:[0-9]+: error: malformed XML" ARGS validate ${D}/not_xml.xml)
sinew_cli_test(validate_wrong_root EXIT 2 STDERR "neither <skeleton> nor <animation>" ARGS validate ${D}/wrong_root.xml)
sinew_cli_test(validate_unknown_attribute EXIT 2
  STDERR "bad_attribute.xml:3:39: error: unknown attribute .lenght. on <bone>; it takes id, parent, start, end"
  ARGS validate ${D}/bad_attribute.xml)

sinew_cli_test(validate_not_utf8 EXIT 2 STDERR "latin1.xml:1:20: error: byte 0xE9 is not UTF-8" ARGS validate ${D}/latin1.xml)
sinew_cli_test(validate_wrong_root_position EXIT 2 STDERR "wrong_root.xml:2:1: error: root element <rig> is neither"
  ARGS validate ${D}/wrong_root.xml)
# Every file sinew reads validates, scenes with the models and clips they name (the glob sorts
# by path: clips/ before dog.xml and human.xml, scenes/ last).
file(GLOB bundled CONFIGURE_DEPENDS ${M}/*.xml ${M}/*/*.xml)
sinew_cli_test(validate_every_bundled_file EXIT 0
  STDOUT "ok .*wave.xml: animation 'wave'.*ok .*human.xml: skeleton 'human'.*ok .*cliff.xml: scene 'cliff', 1 character, 0 projectiles.*ok .*crates.xml: scene 'crates', 1 character, 3 projectiles"
  ARGS validate ${bundled})
sinew_cli_test(validate_scene_with_bad_model EXIT 2
  STDERR "many_errors.xml:4:35: error: end=.0 x 0. is not a vector.*many_errors.xml:5:16: error: unknown attribute .parnet.*many_errors.xml:6:3: error: unknown element <muscel>.*bad_clip.xml:3:[0-9]+: error: key time 0.5 is not after"
  ARGS validate ${D}/scene_bad_model.xml)
# A file a scene names that cannot be read is reported at the attribute that names it.
sinew_cli_test(simulate_missing_files EXIT 2 NO_STDOUT
  STDERR "missing_files_scene.xml:2:28: error: model=.no_such_model.xml.: cannot open '[^']*no_such_model.xml': No such file or directory \\(paths are relative to the scene file's folder\\).*missing_files_scene.xml:3:59: error: clip=.no_such_clip.xml.: cannot open"
  ARGS simulate ${D}/missing_files_scene.xml)
sinew_cli_test(validate_bad_scene EXIT 2 NO_STDOUT
  STDERR "bad_scene.xml:2:29: error: half must be three numbers in .0.001, 1000000..*bad_scene.xml:4:39: error: character has no bone 'chset'"
  ARGS validate ${D}/bad_scene.xml)
# A comment that names <scene> before a skeleton's root leaves it a skeleton.
sinew_cli_test(validate_commented_scene EXIT 0 STDOUT "ok .*commented_scene.xml: skeleton 'stick'"
  ARGS validate ${D}/commented_scene.xml)
sinew_cli_test(validate_help EXIT 0 STDOUT "skeleton, animation and scene files.*model and clip files it names" ARGS validate --help)

# info
sinew_cli_test(info_human EXIT 0 STDOUT "skeleton 'human'.*bones.*pelvis.*tendons.*rest .*limits.*muscles"
  ARGS info ${M}/human.xml)
# A ball joint's degrees of freedom, in the order they turn the bone, with axes, limits and cone.
set(BALL_ARM ${PROJECT_SOURCE_DIR}/tests/export/data/ball_arm.xml)
sinew_cli_test(info_ball_joints EXIT 0
  STDOUT "upper_arm  0.3  joint shoulder_abduction, shoulder_flexion, shoulder_rotation\n.*joints \\(.*\n  upper_arm \\(on clavicle\\): 3 degrees of freedom, cone 120\n    1. shoulder_abduction  bend about \\(0 0 -1\\)  joint angle \\[20, 180\\], rest 90\n    2. shoulder_flexion  swing about \\(-1 0 0\\)  turn \\[-60, 170\\], rest 0\n    3. shoulder_rotation  twist about \\(0 -1 0\\)  turn \\[-80, 80\\], rest 0\n  forearm \\(on upper_arm\\): 2 degrees of freedom\n.*tendons .*shoulder_flexion: clavicle -> upper_arm  swing  rest 0  limits \\[-60, 170\\]  length rest 0 range \\[170, -60\\]"
  ARGS info ${BALL_ARM})
sinew_cli_test(info_help EXIT 0 STDOUT "degrees of freedom \\(kind, axis, limits, cone\\)" ARGS info --help)
sinew_cli_test(pose_help_rotation EXIT 0 STDOUT "rotation relative to its parent.*quaternion \\[w, x, y, z\\].*bend, swing or twist" ARGS pose --help)
sinew_cli_test(info_clip EXIT 0 STDOUT "animation 'wave'" ARGS info ${M}/clips/wave.xml)
sinew_cli_test(info_bad EXIT 2 STDERR "many_errors.xml:4:" ARGS info ${D}/many_errors.xml)

# pose
sinew_cli_test(pose_arm EXIT 0 STDOUT "\"skeleton\": \"arm\".*\"bones\": .*\"tendons\": .*\"muscles\": "
  ARGS pose ${M}/arm.xml --set biceps=1)
sinew_cli_test(pose_animation EXIT 0 STDOUT "\"skeleton\": \"human\""
  ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml --time 1.5 --fps 30)
sinew_cli_test(pose_unknown_muscle EXIT 2 NO_STDOUT STDERR "sinew: error: --set: skeleton 'arm' has no muscle 'bicep' \\(did you mean 'biceps'\\?\\)"
  ARGS pose ${M}/arm.xml --set bicep=1)
sinew_cli_test(pose_set_out_of_range EXIT 2 NO_STDOUT STDERR "--set biceps 1.5 is out of range; give a value in .0, 1."
  ARGS pose ${M}/arm.xml --set biceps=1.5)
sinew_cli_test(pose_set_malformed EXIT 2 STDERR "--set 'biceps' must be MUSCLE=C" ARGS pose ${M}/arm.xml --set biceps)
sinew_cli_test(pose_set_nan EXIT 2 STDERR "--set biceps 'nan' is not a finite number" ARGS pose ${M}/arm.xml --set biceps=nan)
sinew_cli_test(pose_time_nan EXIT 2 STDERR "--time 'nan' is not a finite number"
  ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml --time nan)
sinew_cli_test(pose_time_negative EXIT 2 STDERR "--time -1 is out of range"
  ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml --time -1)
sinew_cli_test(pose_fps_zero EXIT 2 STDERR "--fps 0 is out of range"
  ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml --time 1 --fps 0)
sinew_cli_test(pose_too_many_updates EXIT 2 STDERR "that is 1.54e9 units of work \\(10000000 updates x 154 elements: .*more than the work cap of 2e8; lower --time or --fps"
  ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml --time 1e5 --fps 100)
sinew_cli_test(pose_time_without_clip EXIT 2 STDERR "give --animation" ARGS pose ${M}/arm.xml --time 1)
sinew_cli_test(pose_clip_without_time EXIT 2 STDERR "--animation needs --time" ARGS pose ${M}/human.xml --animation ${M}/clips/wave.xml)
sinew_cli_test(pose_steps_fraction EXIT 2 STDERR "--steps '2.5' is not a whole number" ARGS pose ${M}/arm.xml --steps 2.5)
sinew_cli_test(pose_translate_short EXIT 2 STDERR "--translate '1,2' is not three finite numbers" ARGS pose ${M}/arm.xml --translate 1,2)
sinew_cli_test(pose_rotate_zero_axis EXIT 2 STDERR "--rotate axis must not be zero" ARGS pose ${M}/arm.xml --rotate 0,0,0,90)
sinew_cli_test(pose_rotate_tiny_axis EXIT 0 STDOUT "\"skeleton\": \"arm\"" ARGS pose ${M}/arm.xml --rotate 1e-200,0,0,90)
sinew_cli_test(pose_rotate_huge_axis EXIT 0 STDOUT "\"skeleton\": \"arm\"" ARGS pose ${M}/arm.xml --rotate 1e200,0,0,90)
sinew_cli_test(pose_scale_zero EXIT 2 STDERR "--scale 0 is out of range; give a value in .0.001, 1000." ARGS pose ${M}/arm.xml --scale 0)
sinew_cli_test(pose_translate_far EXIT 2 NO_STDOUT STDERR "body translation \\(1e\\+308 0 0\\) must be three numbers in \\[-1000000000, 1000000000\\]"
  ARGS pose ${M}/arm.xml --translate 1e308,0,0)
sinew_cli_test(pose_bad_model EXIT 2 NO_STDOUT STDERR "many_errors.xml:4:[0-9]+: error:" ARGS pose ${D}/many_errors.xml)
sinew_cli_test(pose_bad_clip EXIT 2 NO_STDOUT STDERR "bad_clip.xml:3:[0-9]+: error: key time 0.5 is not after"
  ARGS pose ${M}/arm.xml --animation ${D}/bad_clip.xml --time 1)

# Output that cannot be written is a failure (exit 1), not a silent success.
add_test(NAME cli.output_to_full_disk COMMAND sh -c "$<TARGET_FILE:sinew> info ${M}/human.xml > /dev/full")
set_tests_properties(cli.output_to_full_disk PROPERTIES WILL_FAIL TRUE LABELS cli)
add_test(NAME cli.output_to_full_disk_message COMMAND sh -c "$<TARGET_FILE:sinew> validate ${M}/arm.xml > /dev/full; test $? -eq 1")
set_tests_properties(cli.output_to_full_disk_message PROPERTIES LABELS cli)

# JSON content of `sinew pose`, compared with the library's own update loop.
# Arguments refused before any work (args_test.cpp).
add_executable(sinew_cli_args_test args_test.cpp)
target_link_libraries(sinew_cli_args_test PRIVATE GTest::gtest_main)
target_compile_definitions(sinew_cli_args_test PRIVATE SINEW_BIN="$<TARGET_FILE:sinew>"
                                                      SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(sinew_cli_args_test sinew)
gtest_discover_tests(sinew_cli_args_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

add_executable(sinew_cli_json_test cli_json_test.cpp)
target_link_libraries(sinew_cli_json_test PRIVATE sinew_io nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sinew_cli_json_test PRIVATE SINEW_BIN="$<TARGET_FILE:sinew>"
                                                      SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                      SINEW_BALL_ARM="${BALL_ARM}")
add_dependencies(sinew_cli_json_test sinew)
gtest_discover_tests(sinew_cli_json_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# The README's library example runs and prints what it promises.
add_test(NAME example.quickstart COMMAND ${CMAKE_COMMAND}
  "-DARGS=$<TARGET_FILE:sinew_quickstart>|${PROJECT_SOURCE_DIR}/models" -DEXIT=0
  "-DSTDOUT=elbow at 35.0 degrees.*left hand is at height 1\\.89 m"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)

# `sinew render`, headless through EGL on the machine's Mesa.
find_package(PNG REQUIRED)
add_executable(sinew_render_test render_test.cpp)
target_link_libraries(sinew_render_test PRIVATE PNG::PNG GTest::gtest_main)
target_compile_definitions(sinew_render_test PRIVATE SINEW_BIN="$<TARGET_FILE:sinew>"
                                                     SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                     SINEW_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(sinew_render_test sinew)
# Mesa's drivers keep a few allocations to process exit, which LeakSanitizer would report in the
# sanitizer build; leak checking stays on for every other test.
gtest_discover_tests(sinew_render_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS render TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
                                RESOURCE_LOCK display)  # one virtual X server at a time

# export: bad arguments fail with exit 2 before any work, and leave no file behind.
sinew_cli_test(export_help EXIT 0 STDOUT "glTF 2.0.*BVH.*--animation.*--fps.*OUT.gltf, OUT.glb or OUT.bvh.*--start.*--end" ARGS export --help)
sinew_cli_test(export_bad_extension EXIT 2 STDERR "sinew: error: -o 'x.fbx': write a .gltf \\(glTF 2.0, buffer embedded\\), a .glb \\(binary glTF\\) or a .bvh"
  ARGS export ${M}/arm.xml -o x.fbx)
sinew_cli_test(export_no_output EXIT 2 STDERR "--output is required" ARGS export ${M}/arm.xml)
sinew_cli_test(export_missing_folder EXIT 2 STDERR "-o '/no/such/dir/a.glb': the folder '/no/such/dir' does not exist"
  ARGS export ${M}/arm.xml -o /no/such/dir/a.glb)
sinew_cli_test(export_unwritable EXIT 2 STDERR "-o '/proc/a.glb': cannot write in '/proc'" ARGS export ${M}/arm.xml -o /proc/a.glb)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/folder.glb)
sinew_cli_test(export_to_folder EXIT 2 STDERR "-o '.*/folder.glb' is a folder; name a file in it"
  ARGS export ${M}/arm.xml -o ${CMAKE_CURRENT_BINARY_DIR}/folder.glb)
sinew_cli_test(export_fps_zero EXIT 2 STDERR "--fps 0 is out of range"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --fps 0 -o x.glb)
sinew_cli_test(export_fps_nan EXIT 2 STDERR "--fps 'nan' is not a finite number"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --fps nan -o x.glb)
sinew_cli_test(export_fps_without_clip EXIT 2 STDERR "--fps samples a clip: give --animation" ARGS export ${M}/arm.xml --fps 30 -o x.glb)
sinew_cli_test(export_end_before_start EXIT 2 STDERR "--end 1 comes before --start 2"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --start 2 --end 1 -o x.glb)
sinew_cli_test(export_start_negative EXIT 2 STDERR "--start -1 is out of range"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --start -1 -o x.glb)
sinew_cli_test(export_range_without_clip EXIT 2 STDERR "--start and --end play a clip" ARGS export ${M}/arm.xml --end 1 -o x.bvh)
sinew_cli_test(export_time_and_range EXIT 2 STDERR "--time exports one frame"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --time 1 --end 2 -o x.bvh)
sinew_cli_test(export_too_many_frames EXIT 2 STDERR "that is 60000001 frames; at most 100000: lower --fps or shorten --start..--end"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --end 1e6 -o x.bvh)
sinew_cli_test(export_bvh EXIT 0 STDOUT "wrote .*wave.bvh: 31 frames at 30 fps, 21 bones"
  ARGS export ${M}/human.xml --animation ${M}/clips/wave.xml --fps 30 --end 1 -o ${CMAKE_CURRENT_BINARY_DIR}/wave.bvh)
# A failed export (a clip for another skeleton) leaves neither the file nor a temporary one.
add_test(NAME cli.export_failure_leaves_no_file COMMAND sh -c
  "d=$(mktemp -d) && ! $<TARGET_FILE:sinew> export ${M}/arm.xml --animation ${M}/clips/wave.xml -o $d/a.glb 2>/dev/null && test -z \"$(ls -A $d)\" && rmdir $d")
set_tests_properties(cli.export_failure_leaves_no_file PROPERTIES LABELS cli)

# sinew simulate
sinew_cli_test(simulate_help EXIT 0 STDOUT "--time.*--fps.*--hash" ARGS simulate --help)
sinew_cli_test(simulate_cliff EXIT 0 STDOUT "\"scene\": \"cliff\".*\"id\": \"victim\".*\"bones\"" ARGS simulate ${M}/scenes/cliff.xml --time 0.25)
sinew_cli_test(simulate_hash EXIT 0 STDOUT "^[0-9a-f]+\n$" ARGS simulate ${M}/scenes/stairs.xml --time 0.25 --hash)
sinew_cli_test(simulate_bad_scene EXIT 2 NO_STDOUT
  STDERR "bad_scene.xml:2:29: error: half must be three numbers in .0.001, 1000000..*bad_scene.xml:4:39: error: character has no bone 'chset' \\(did you mean 'chest'\\?\\).*bad_scene.xml:5:22: error: shape=.cube. is not one of sphere, box"
  ARGS simulate ${D}/bad_scene.xml)
# A number outside its range (docs/format.md) is an error at its place, not a null in the output.
sinew_cli_test(simulate_far_character EXIT 2 NO_STDOUT
  STDERR "far_scene.xml:2:64: error: translate=.1e308 0 0. is out of range; each coordinate must lie in \\[-1000000, 1000000\\] m"
  ARGS simulate ${D}/far_scene.xml)
sinew_cli_test(validate_far_character EXIT 2 NO_STDOUT STDERR "far_scene.xml:2:64: error: translate=" ARGS validate ${D}/far_scene.xml)
sinew_cli_test(simulate_not_a_scene EXIT 2 STDERR "human.xml:[0-9]+:[0-9]+: error: expected root element <scene>, found <skeleton>"
  ARGS simulate ${M}/human.xml)
sinew_cli_test(simulate_missing EXIT 2 STDERR "cannot open '/no/such.xml'" ARGS simulate /no/such.xml)
sinew_cli_test(simulate_bad_time EXIT 2 STDERR "--time -1 is out of range" ARGS simulate ${M}/scenes/cliff.xml --time -1)
sinew_cli_test(simulate_bad_fps EXIT 2 STDERR "--fps 0 is out of range" ARGS simulate ${M}/scenes/cliff.xml --fps 0)
add_executable(sinew_cli_simulate_test simulate_json_test.cpp)
target_link_libraries(sinew_cli_simulate_test PRIVATE sinew_scene nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sinew_cli_simulate_test PRIVATE SINEW_BIN="$<TARGET_FILE:sinew>"
                                                          SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(sinew_cli_simulate_test sinew)
gtest_discover_tests(sinew_cli_simulate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 300)
# sinew render SCENE.xml: simulated, then drawn with its colliders and projectiles (headless EGL).
sinew_cli_test(render_scene EXIT 0 NO_STDOUT ARGS render ${M}/scenes/projectile_heavy.xml --time 0.3 --size 160x90
  -o ${CMAKE_CURRENT_BINARY_DIR}/scene.png)
sinew_cli_test(render_scene_frames EXIT 0 NO_STDOUT ARGS render ${M}/scenes/wall.xml --start 0 --end 0.1 --fps 20 --size 160x90
  -o ${CMAKE_CURRENT_BINARY_DIR}/scene_%02d.png)
sinew_cli_test(render_scene_mp4 EXIT 2 STDERR "a scene renders one frame to a .png" ARGS render ${M}/scenes/wall.xml -o x.mp4)
sinew_cli_test(render_scene_set EXIT 2 STDERR "--set poses a skeleton; a scene file sets its own characters"
  ARGS render ${M}/scenes/wall.xml --set biceps_l=1)
set_tests_properties(cli.render_scene cli.render_scene_frames PROPERTIES LABELS render ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
# export SCENE.xml: a simulated character; options that pose a skeleton or bad ranges exit 2.
set(SC ${M}/scenes/cliff.xml)
sinew_cli_test(export_scene_help EXIT 0 STDOUT "physics scene \\(SCENE.xml\\).*--character.*default the first"
  ARGS export --help)
sinew_cli_test(export_scene_bvh EXIT 0 STDOUT "wrote .*cliff.bvh: character 'victim' of scene 'cliff', 31 frames at 30 fps, 21 bones"
  ARGS export ${SC} --fps 30 --end 1 -o ${CMAKE_CURRENT_BINARY_DIR}/cliff.bvh)
sinew_cli_test(export_scene_unknown_character EXIT 2
  STDERR "--character 'vitcim': scene 'cliff' has no such character \\(did you mean 'victim'\\?\\); its characters are 'victim'"
  ARGS export ${SC} --character vitcim -o x.glb)
sinew_cli_test(export_scene_animation EXIT 2 STDERR "--animation poses a skeleton; a scene file sets its own characters"
  ARGS export ${SC} --animation ${M}/clips/wave.xml -o x.glb)
sinew_cli_test(export_scene_end_before_start EXIT 2 STDERR "--end 1 comes before --start 2: give T0 <= T1"
  ARGS export ${SC} --start 2 --end 1 -o x.glb)
sinew_cli_test(export_scene_end_too_late EXIT 2 STDERR "--end 4000 is out of range"
  ARGS export ${SC} --end 4000 -o x.glb)
sinew_cli_test(export_scene_time_and_range EXIT 2 STDERR "--time exports one frame"
  ARGS export ${SC} --time 1 --end 2 -o x.gltf)
sinew_cli_test(export_scene_too_many_frames EXIT 2 STDERR "that is 360001 frames; at most 100000"
  ARGS export ${SC} --end 3600 --fps 100 -o x.gltf)
sinew_cli_test(export_character_without_scene EXIT 2 STDERR "--character picks a character of a scene; '.*arm.xml' is a skeleton"
  ARGS export ${M}/arm.xml --character victim -o x.glb)

set(kWaveArgs ${M}/human.xml --animation ${M}/clips/wave.xml)
# Work caps (docs/format.md, "Work caps"): estimated before the first step, refused with exit 2
# over the cap, naming the product and --max-work. The formula is exact at the boundary: cliff
# for 1 s is 240 steps x 8 substeps x 3 iterations x 23 bodies (1 + 21 bones + 1 box) = 132480.
sinew_cli_test(work_scene_rate EXIT 2 NO_STDOUT
  STDERR "that is 1.73e10 units of work \\(360000000 steps x 8 substeps x 3 iterations x 2 bodies\\), more than the work cap of 2e8; .*raise the cap with --max-work N"
  ARGS simulate ${D}/huge_rate_scene.xml)
sinew_cli_test(work_scene_passes EXIT 2 NO_STDOUT
  STDERR "that is 1.9e12 units of work \\(864000 steps x 1000 substeps x 100 iterations x 22 bodies\\)"
  ARGS simulate ${D}/huge_passes_scene.xml)
sinew_cli_test(work_scene_export EXIT 2 NO_STDOUT STDERR "that is 5.28e10 units of work \\(24000 steps x 1000 substeps x 100 iterations x 22 bodies\\), more than the work cap of 2e8; lower --end"
  ARGS export ${D}/huge_passes_scene.xml --end 100 -o ${CMAKE_CURRENT_BINARY_DIR}/never.glb)
sinew_cli_test(work_scene_render EXIT 2 NO_STDOUT STDERR "that is 1.73e10 units of work .*; give a shorter --time"
  ARGS render ${D}/huge_rate_scene.xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.png)
sinew_cli_test(work_scene_at_cap EXIT 0 STDOUT "^[0-9a-f]+\n$" ARGS simulate ${M}/scenes/cliff.xml --time 1 --hash --max-work 132480)
sinew_cli_test(work_scene_over_cap EXIT 2 NO_STDOUT STDERR "cliff.xml: that is 132480 units of work \\(240 steps x 8 substeps x 3 iterations x 23 bodies\\), more than the work cap of 132479; lower --time or --fps"
  ARGS simulate ${M}/scenes/cliff.xml --time 1 --hash --max-work 132479)
# A pose: 60 updates of the human with the wave clip, x (1 + 21 bones + 41 tendons + 82 muscles + 9 tracks).
sinew_cli_test(work_pose_at_cap EXIT 0 STDOUT "\"skeleton\": \"human\"" ARGS pose ${kWaveArgs} --time 1 --max-work 9240)
sinew_cli_test(work_pose_over_cap EXIT 2 NO_STDOUT STDERR "that is 9240 units of work \\(60 updates x 154 elements: 1 \\+ bones, tendons, muscles and clip tracks\\), more than the work cap of 9239; lower --time or --fps, or raise the cap with --max-work N"
  ARGS pose ${kWaveArgs} --time 1 --max-work 9239)
# render and export count the frames they sample after the first: 1 + 30 more at 30 fps.
sinew_cli_test(work_export_frames EXIT 2 STDERR "\\(31 updates x 154 elements.*lower --start, --end or --fps"
  ARGS export ${kWaveArgs} --fps 30 --end 1 --max-work 2800 -o ${CMAKE_CURRENT_BINARY_DIR}/never.bvh)
sinew_cli_test(work_bad_cap EXIT 2 STDERR "--max-work 0 is out of range; give a value in \\[1, 1e\\+18\\]"
  ARGS simulate ${M}/scenes/cliff.xml --max-work 0)
sinew_cli_test(work_help EXIT 0 STDOUT "--max-work N.*--quiet.*steps x substeps x iterations x bodies" ARGS simulate --help)
# The default cap lets every bundled scene run its whole duration, with either solver.
file(GLOB bundled_scenes CONFIGURE_DEPENDS ${M}/scenes/*.xml)
foreach(scene ${bundled_scenes})
  get_filename_component(name ${scene} NAME_WE)
  foreach(solver articulated xpbd)
    sinew_cli_test(work_default_${name}_${solver} EXIT 0 STDOUT "^[0-9a-f]+\n$" ARGS simulate ${scene} --solver ${solver} --hash)
  endforeach()
endforeach()

# Outputs verified whole (a stand-in ffmpeg fails as real ones do), signals and the progress bar.
add_executable(sinew_cli_outputs_test outputs_test.cpp)
target_include_directories(sinew_cli_outputs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(sinew_cli_outputs_test PRIVATE sinew_io GTest::gmock GTest::gtest_main)
target_compile_definitions(sinew_cli_outputs_test PRIVATE SINEW_BIN="$<TARGET_FILE:sinew>"
                                                         SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                         SINEW_FAKE_FFMPEG_DIR="${D}/fake_ffmpeg")
add_dependencies(sinew_cli_outputs_test sinew)
gtest_discover_tests(sinew_cli_outputs_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
                                RESOURCE_LOCK display)  # one label: a list here would be split into
                                                        # words and eat the properties after it
