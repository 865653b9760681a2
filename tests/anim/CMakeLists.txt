target_sources(camanim_tests PRIVATE test_bezier.cpp test_catmull_rom.cpp test_quaternion.cpp test_timing.cpp test_key_sampler.cpp)
