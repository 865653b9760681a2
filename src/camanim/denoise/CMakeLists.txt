target_sources(camanim_core PRIVATE feature_frame.cpp split_frame.cpp atrous_filter.cpp nfor_filter.cpp temporal.cpp denoise.cpp denoise_job.cpp)
target_link_libraries(camanim_core PRIVATE TBB::tbb)
