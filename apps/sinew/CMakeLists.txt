add_executable(sinew main.cpp cli.cpp posing.cpp cmd_validate.cpp cmd_info.cpp cmd_pose.cpp cmd_render.cpp
                     headless.cpp)
target_link_libraries(sinew PRIVATE sinew_io sinew_render CLI11::CLI11 nlohmann_json::nlohmann_json
                                    PkgConfig::EPOXY PNG::PNG)
