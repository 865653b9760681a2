target_sources(camanim_core PRIVATE errors.cpp text.cpp)
target_sources(camanim_core PRIVATE hash.cpp)
