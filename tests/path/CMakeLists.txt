target_sources(camanim_tests PRIVATE test_path_file.cpp test_path_lens.cpp)
