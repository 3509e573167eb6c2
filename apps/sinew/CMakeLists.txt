# The headless OpenGL context and PNG writer of the tools (an edge: the libraries make no contexts).
add_library(sinew_headless STATIC headless.cpp)
target_include_directories(sinew_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_headless PUBLIC sinew_core PRIVATE sinew_io PkgConfig::EPOXY PNG::PNG)

# The viewer's window: GLFW and Dear ImGui (Debian's libimgui ships its GLFW and OpenGL3 backends).
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(sinew main.cpp cli.cpp posing.cpp cmd_validate.cpp cmd_info.cpp cmd_pose.cpp cmd_render.cpp
                     cmd_export.cpp cmd_view.cpp cmd_simulate.cpp render_scene.cpp encoder.cpp progress.cpp
                     signals.cpp work.cpp
                     ${PROJECT_SOURCE_DIR}/apps/viewer/viewer.cpp)
target_link_libraries(sinew PRIVATE sinew_io sinew_scene sinew_render sinew_headless sinew_viewer_session CLI11::CLI11
                                    nlohmann_json::nlohmann_json glfw PkgConfig::IMGUI PkgConfig::EPOXY ${CMAKE_DL_LIBS})
# Where `sinew render` and `sinew view` find the bundled human when no MODEL is given: installed,
# ../share/sinew/models beside the executable (cli.cpp); in the build tree, the sources' models.
target_compile_definitions(sinew PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
if(SINEW_INSTALL)
  install(TARGETS sinew RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

