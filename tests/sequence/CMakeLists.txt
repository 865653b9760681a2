# Frame lists, output patterns, progress and fingerprints: no Embree, OIIO or
# tinygltf, so these also run with CAMANIM_RENDERING=OFF.
target_sources(camanim_tests PRIVATE test_frame_list.cpp test_progress.cpp test_lint.cpp test_shot_limits.cpp test_aim_track.cpp)
