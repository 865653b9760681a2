target_sources(camanim_tests PRIVATE test_camera.cpp test_shutter.cpp)
