target_sources(camanim_tests PRIVATE test_frame_output.cpp test_display_quantizer.cpp test_agx_view.cpp test_image_decode.cpp test_compare.cpp)
# The frame output tests read files back with OpenImageIO itself, independently
# of camanim's writer.
target_link_libraries(camanim_tests PRIVATE OpenImageIO::OpenImageIO)
