# Unit tests: one Catch2 executable over the core library. The anim/path/cli
# tests need no Embree, OpenImageIO or tinygltf, so they also run with
# CAMANIM_RENDERING=OFF. Each tests/<module>/CMakeLists.txt adds its sources.
add_executable(camanim_tests)
target_link_libraries(camanim_tests PRIVATE camanim_core Catch2::Catch2WithMain camanim_warnings)
target_compile_definitions(camanim_tests PRIVATE
  CAMANIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  CAMANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAMANIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_subdirectory(anim)
add_subdirectory(path)
add_subdirectory(sequence)
if(CAMANIM_RENDERING)
  add_subdirectory(scene)
  add_subdirectory(render)
  add_subdirectory(image)
  add_subdirectory(overlay)
  add_subdirectory(regress)
endif()

catch_discover_tests(camanim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The camanim program itself, run on fixtures (exit codes, stderr, outputs).
add_subdirectory(cli)
