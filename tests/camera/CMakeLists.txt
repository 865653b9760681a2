target_sources(camanim_tests PRIVATE test_camera.cpp)
