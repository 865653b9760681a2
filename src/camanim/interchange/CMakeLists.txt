# Interchange with other tools: glTF cameras in and out, dataset camera poses.
target_sources(camanim_core PRIVATE gltf_file.cpp gltf_camera.cpp camera_import.cpp camera_export.cpp dataset_poses.cpp)
target_link_libraries(camanim_core PRIVATE nlohmann_json::nlohmann_json)
