# Every dependency is a Debian 12 package found by its own CMake config.
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB REQUIRED)

if(CAMANIM_RENDERING)
  find_package(embree 3 REQUIRED)
  find_package(TinyGLTF CONFIG REQUIRED)
  find_package(OpenImageIO CONFIG REQUIRED)
  # Debian's OIIO export names /usr/include/opencv4 as an include directory even
  # though OpenCV is optional; drop it so that configuring works without OpenCV.
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${property})
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv4")
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${dirs}")
    endif()
  endforeach()
endif()

if(CAMANIM_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
