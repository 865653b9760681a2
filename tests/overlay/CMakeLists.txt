target_sources(camanim_tests PRIVATE test_overlay_geometry.cpp test_overlay_drawing.cpp test_overlay_layout.cpp)
# The drawing tests read and write reference images with OpenImageIO directly.
target_link_libraries(camanim_tests PRIVATE OpenImageIO::OpenImageIO)
# Where failing image comparisons write their actual and diff images.
target_compile_definitions(camanim_tests PRIVATE CAMANIM_OVERLAY_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}")
