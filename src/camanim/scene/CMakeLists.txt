target_sources(camanim_core PRIVATE scene.cpp gltf_loader.cpp gltf_context.cpp gltf_validation.cpp gltf_document.cpp
  gltf_accessors.cpp gltf_meshes.cpp gltf_materials.cpp gltf_nodes.cpp gltf_lights.cpp gltf_animations.cpp gltf_resources.cpp mesh_build.cpp scene_animation.cpp)
target_link_libraries(camanim_core PRIVATE TinyGLTF::TinyGLTF)
