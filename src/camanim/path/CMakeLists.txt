target_sources(camanim_core PRIVATE path_file.cpp path_lens.cpp)
target_link_libraries(camanim_core PRIVATE nlohmann_json::nlohmann_json)
