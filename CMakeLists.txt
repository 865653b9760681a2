cmake_minimum_required(VERSION 3.25)
project(camanim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Camera keyframes to ray-traced fly-through animations")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# OFF builds only the animation layer (splines, path files, sample, lint), which
# needs GLM, nlohmann-json and CLI11 but not Embree, OpenImageIO or tinygltf.
option(CAMANIM_RENDERING "Build the glTF loader, Embree renderer and image I/O" ON)
option(CAMANIM_TESTS "Build the Catch2 tests" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CamanimDependencies)
include(CamanimWarnings)

add_subdirectory(src)
add_subdirectory(tools)
add_subdirectory(bench)

if(CAMANIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
