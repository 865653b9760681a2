# camanim_benchmark: timings and peak memory of camanim's rendering on fixed
# scenes and cameras (bench/README.md). Not a test: it asserts nothing.
if(CAMANIM_RENDERING)
  add_executable(camanim_benchmark
    ${CMAKE_CURRENT_LIST_DIR}/camanim_benchmark.cpp
    ${CMAKE_CURRENT_LIST_DIR}/generated_scene.cpp)
  target_compile_features(camanim_benchmark PRIVATE cxx_std_20)
  target_link_libraries(camanim_benchmark PRIVATE
    camanim_core CLI11::CLI11 nlohmann_json::nlohmann_json camanim_warnings)
  target_compile_definitions(camanim_benchmark PRIVATE
    CAMANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# denoise_quality: relative MSE and flicker of denoised frames (docs/denoise.md).
if(CAMANIM_RENDERING)
  add_executable(denoise_quality ${CMAKE_CURRENT_LIST_DIR}/denoise_quality.cpp)
  target_compile_features(denoise_quality PRIVATE cxx_std_20)
  target_link_libraries(denoise_quality PRIVATE camanim_core CLI11::CLI11 camanim_warnings)
endif()

# texture_filters: camanim's mip pyramid against OpenImageIO's TextureSystem (docs/rendering.md).
if(CAMANIM_RENDERING)
  add_executable(texture_filters ${CMAKE_CURRENT_LIST_DIR}/texture_filters.cpp)
  target_compile_features(texture_filters PRIVATE cxx_std_20)
  target_link_libraries(texture_filters PRIVATE camanim_core CLI11::CLI11 OpenImageIO::OpenImageIO camanim_warnings)
endif()

# frame_look: display statistics of frames under each tone map and exposure (docs/output.md).
if(CAMANIM_RENDERING)
  add_executable(frame_look ${CMAKE_CURRENT_LIST_DIR}/frame_look.cpp)
  target_compile_features(frame_look PRIVATE cxx_std_20)
  target_link_libraries(frame_look PRIVATE camanim_core CLI11::CLI11 camanim_warnings)
endif()

# animation_cost: posing animated instances per frame against an eyelight frame (docs/rendering.md).
if(CAMANIM_RENDERING)
  add_executable(animation_cost ${CMAKE_CURRENT_LIST_DIR}/animation_cost.cpp)
  target_compile_features(animation_cost PRIVATE cxx_std_20)
  target_include_directories(animation_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # scene/milk_truck.hpp
  target_link_libraries(animation_cost PRIVATE camanim_core CLI11::CLI11 nlohmann_json::nlohmann_json camanim_warnings)
endif()
