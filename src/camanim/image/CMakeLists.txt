target_sources(camanim_core PRIVATE image_decode.cpp frame_output.cpp frame_header.cpp agx_view.cpp display_statistics.cpp display_quantizer.cpp linear_image.cpp float_image.cpp canvas.cpp compare.cpp mip_pyramid.cpp)
target_link_libraries(camanim_core PRIVATE OpenImageIO::OpenImageIO)
