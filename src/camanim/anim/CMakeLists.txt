target_sources(camanim_core PRIVATE bezier.cpp quat_math.cpp catmull_rom.cpp quat_spline.cpp camera_track.cpp timing.cpp monotone_spline.cpp key_sampler.cpp)
