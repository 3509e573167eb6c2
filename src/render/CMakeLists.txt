# Render: the OpenGL 3.3 core renderer over the core's draw list; it draws into whatever context
# the caller made and makes none itself.
add_library(sinew_render renderer.cpp)
add_library(sinew::render ALIAS sinew_render)
set_target_properties(sinew_render PROPERTIES EXPORT_NAME render)
target_link_libraries(sinew_render PUBLIC sinew_core PRIVATE PkgConfig::EPOXY)
