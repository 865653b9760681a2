# Overlay drawing sources (issue 4).
target_sources(camanim_core PRIVATE projection.cpp path_plot.cpp overview.cpp path_overlay.cpp preview_job.cpp contact_sheet.cpp)
