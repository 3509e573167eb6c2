# The headless OpenGL context and PNG writer of the tools (an edge: the libraries make no contexts).
add_library(sinew_headless STATIC headless.cpp)
target_include_directories(sinew_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_headless PUBLIC sinew_core PRIVATE PkgConfig::EPOXY PNG::PNG)

add_executable(sinew main.cpp cli.cpp posing.cpp cmd_validate.cpp cmd_info.cpp cmd_pose.cpp cmd_render.cpp)
target_link_libraries(sinew PRIVATE sinew_io sinew_render sinew_headless CLI11::CLI11
                                    nlohmann_json::nlohmann_json)

# sinew simulate: physics scenes.
target_sources(sinew PRIVATE cmd_simulate.cpp)
target_link_libraries(sinew PRIVATE sinew_scene)
target_sources(sinew PRIVATE render_scene.cpp)
