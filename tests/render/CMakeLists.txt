target_sources(camanim_tests PRIVATE test_bsdf.cpp test_render.cpp test_environment.cpp test_adaptive.cpp test_light_tree.cpp)
