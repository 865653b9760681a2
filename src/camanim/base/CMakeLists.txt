target_sources(camanim_core PRIVATE errors.cpp text.cpp hash.cpp files.cpp json_fields.cpp process.cpp)
target_link_libraries(camanim_core PUBLIC nlohmann_json::nlohmann_json)
