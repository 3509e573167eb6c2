# IO: the edge between files and the core: the one file reader and atomic writer, XML readers and
# writers for skeletons and clips (pugixml), the glTF (nlohmann_json) and BVH exports.
add_library(sinew_io
  file.cpp
  line_index.cpp
  text.cpp
  xml.cpp
  xml_write.cpp
  recording.cpp
  gltf.cpp
  bvh.cpp)
add_library(sinew::io ALIAS sinew_io)
set_target_properties(sinew_io PROPERTIES EXPORT_NAME io)
target_link_libraries(sinew_io PUBLIC sinew_core PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json)

# Scenes: the XML reader for physics scenes (pugixml), over the physics world and the readers.
add_library(sinew_scene scene.cpp)
add_library(sinew::scene ALIAS sinew_scene)
set_target_properties(sinew_scene PROPERTIES EXPORT_NAME scene)
target_link_libraries(sinew_scene PUBLIC sinew_physics sinew_io PRIVATE pugixml::pugixml)
