target_sources(camanim_core PRIVATE frame_camera.cpp look_at.cpp)
