# Render: the OpenGL 3.3 core renderer over the core's draw list; it draws into whatever context
# the caller made and makes none itself.
add_library(sinew_render renderer.cpp)
target_link_libraries(sinew_render PUBLIC sinew_core PRIVATE PkgConfig::EPOXY)
