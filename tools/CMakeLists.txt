# Developer tools that are not part of the camanim binary.
if(CAMANIM_RENDERING)
  # Needs OpenImageIO (PNG encoding), which only rendering builds look for.
  add_subdirectory(scenegen)
endif()
