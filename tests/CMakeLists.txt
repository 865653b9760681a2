# Unit tests: one Catch2 executable over the core library; tests/<module>/
# tests src/camanim/<module>/ and adds its own sources. The modules below image
# need no Embree, OpenImageIO or tinygltf, so they also run with
# CAMANIM_RENDERING=OFF. Tags give the tier: [unit], [render], [slow].
add_executable(camanim_tests)
target_include_directories(camanim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
target_link_libraries(camanim_tests PRIVATE camanim_core Catch2::Catch2WithMain camanim_warnings)

# The shared third-party glTF corpus (Khronos validator assets, tinygltf's
# bounds-checking models), used from where it is. Under CI (the CI environment
# variable set) a missing corpus fails the corpus tests instead of skipping them.
set(corpus_default "${PROJECT_SOURCE_DIR}/../shared/corpus/gltf")
if(NOT IS_DIRECTORY "${corpus_default}" AND IS_DIRECTORY "/work/shared/corpus/gltf")
  set(corpus_default "/work/shared/corpus/gltf")  # a clone outside the project's workspace
endif()
set(CAMANIM_CORPUS_DIR "${corpus_default}" CACHE PATH "The shared glTF robustness corpus")
target_compile_definitions(camanim_tests PRIVATE
  CAMANIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  CAMANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAMANIM_CORPUS_DIR="${CAMANIM_CORPUS_DIR}")

add_subdirectory(architecture)
add_subdirectory(base)
add_subdirectory(anim)
add_subdirectory(camera)
add_subdirectory(path)
add_subdirectory(sequence)
add_subdirectory(interchange)
if(CAMANIM_RENDERING)
  add_subdirectory(image)
  add_subdirectory(scene)
  add_subdirectory(render)
  add_subdirectory(denoise)
  add_subdirectory(overlay)
  add_subdirectory(video)
  add_subdirectory(pipeline)
  add_subdirectory(regress)
endif()

catch_discover_tests(camanim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The camanim program itself, run on fixtures (exit codes, stderr, outputs).
add_subdirectory(cli)
if(CAMANIM_RENDERING)
  add_subdirectory(farm)  # workers sharing a frame list, and a real Slurm cluster
  add_subdirectory(hostile)
  add_subdirectory(faults)  # SIGKILL and resume, a full disk, an unwritable output folder
endif()
