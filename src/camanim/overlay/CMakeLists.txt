# Drawing a shot over rendered views: projection, path plots, overviews, overlays, contact sheets.
target_sources(camanim_core PRIVATE projection.cpp path_plot.cpp overview.cpp label_layout.cpp display_units.cpp
                                    overview_annotations.cpp path_overlay.cpp contact_sheet.cpp)
