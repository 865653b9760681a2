target_sources(camanim_tests PRIVATE test_denoise.cpp test_denoise_job.cpp test_split_nfor.cpp)
