target_sources(camanim_core PRIVATE shot.cpp sample_export.cpp lint.cpp frame_list.cpp progress.cpp)
if(CAMANIM_RENDERING)
  target_sources(camanim_core PRIVATE render_job.cpp)
endif()
