target_sources(camanim_tests PRIVATE
  test_gltf_loader.cpp
  test_gltf_clearcoat.cpp
  test_gltf_corpus.cpp
  test_gltf_hostile.cpp
  test_gltf_resources.cpp
  test_milk_truck.cpp
)
