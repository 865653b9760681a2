target_sources(camanim_core PRIVATE camera_motion.cpp frame_camera.cpp look_at.cpp shutter.cpp)
