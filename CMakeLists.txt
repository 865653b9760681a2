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

# Sanitizers apply to every target (library, program, tests, fuzzers), so they
# are the one global flag: -DCAMANIM_SANITIZE=address,undefined (scripts/sanitize.sh).
set(CAMANIM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(CAMANIM_SANITIZE)
  add_compile_options(-fsanitize=${CAMANIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CAMANIM_SANITIZE})
endif()
# libFuzzer targets in fuzz/ (docs/reliability.md); clang only. Everything is
# built with coverage instrumentation so the fuzzer sees into the library.
option(CAMANIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(CAMANIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CAMANIM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CamanimDependencies)
include(CamanimWarnings)

add_subdirectory(src)
add_subdirectory(tools)
add_subdirectory(bench)
if(CAMANIM_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CAMANIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
