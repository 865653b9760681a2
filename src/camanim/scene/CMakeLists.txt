target_sources(camanim_core PRIVATE scene.cpp gltf_loader.cpp mesh_build.cpp)
target_link_libraries(camanim_core PRIVATE TinyGLTF::TinyGLTF)
