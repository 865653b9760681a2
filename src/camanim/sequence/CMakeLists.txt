target_sources(camanim_core PRIVATE shot.cpp aim_track.cpp lens_track.cpp lint_lens.cpp sample_export.cpp lint.cpp frame_list.cpp progress.cpp)
