# camanim_scenegen: writes scenes/colonnade.glb, the default scene. It stands
# apart from camanim_core (it renders nothing) and uses OpenImageIO only to
# encode the floor textures as PNG; the GLB is written with nlohmann-json.
add_executable(camanim_scenegen
  main.cpp
  architecture.cpp
  colonnade.cpp
  glb_writer.cpp
  mesh.cpp
  scene.cpp
  textures.cpp)
target_compile_features(camanim_scenegen PRIVATE cxx_std_20)
target_link_libraries(camanim_scenegen PRIVATE
  glm::glm nlohmann_json::nlohmann_json CLI11::CLI11 OpenImageIO::OpenImageIO camanim_warnings)
