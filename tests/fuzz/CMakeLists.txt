# The fuzz targets, one a reader (fuzz_TARGET.cpp, each an LLVMFuzzerTestOneInput):
#   skeleton  the skeleton reader, compile, updates and the batch kernel
#   clip      the clip reader, alone and bound to the bundled rigs
#   scene     the scene reader over the bundled models, and a few steps with both solvers
#   script    the viewer's script reader, and the script run on a session
# With SINEW_FUZZ (clang): sinew_fuzz_TARGET, libFuzzer executables (scripts/fuzz.sh runs them).
# With SINEW_BUILD_TESTS: sinew_fuzz_replay_TARGET, the same entry function fed each seed
# (seeds.txt) and each saved regression input (regressions/TARGET) by ctest (fuzz.replay.TARGET).
set(_fuzz_targets skeleton clip scene script)

function(_sinew_fuzz_link exe target)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE SINEW_FUZZ_MODELS="${PROJECT_SOURCE_DIR}/models"
                                           SINEW_FUZZ_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(target STREQUAL "scene")
    target_link_libraries(${exe} PRIVATE sinew_scene pugixml::pugixml)
  elseif(target STREQUAL "script")
    target_link_libraries(${exe} PRIVATE sinew_viewer_session)
  else()
    target_link_libraries(${exe} PRIVATE sinew_io)
  endif()
endfunction()

# Seed files a target, as seeds.txt lists them.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt _fuzz_seed_lines REGEX "^[a-z]")
foreach(target IN LISTS _fuzz_targets)
  set(_fuzz_seeds_${target})
endforeach()
foreach(line IN LISTS _fuzz_seed_lines)
  string(REGEX MATCH "^([a-z]+) +(.+)$" _m "${line}")
  file(GLOB _files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_2})
  list(APPEND _fuzz_seeds_${CMAKE_MATCH_1} ${_files})
endforeach()

foreach(target IN LISTS _fuzz_targets)
  if(target STREQUAL "script" AND NOT TARGET sinew_viewer_session)
    continue()  # the viewer's session is built with the apps
  endif()
  if(SINEW_FUZZ)
    add_executable(sinew_fuzz_${target} fuzz_${target}.cpp)
    _sinew_fuzz_link(sinew_fuzz_${target} ${target})
    target_link_options(sinew_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
  if(SINEW_BUILD_TESTS)
    add_executable(sinew_fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
    _sinew_fuzz_link(sinew_fuzz_replay_${target} ${target})
    add_test(NAME fuzz.replay.${target}
             COMMAND sinew_fuzz_replay_${target} ${_fuzz_seeds_${target}}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
