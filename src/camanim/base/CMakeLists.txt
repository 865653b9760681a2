target_sources(camanim_core PRIVATE errors.cpp text.cpp)
