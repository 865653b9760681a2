# camanim_core: the one library that does the work. Each module adds its own
# sources and links its own third-party library privately.
add_library(camanim_core STATIC)
target_compile_features(camanim_core PUBLIC cxx_std_20)
target_include_directories(camanim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camanim_core PUBLIC glm::glm PRIVATE camanim_warnings)
target_compile_definitions(camanim_core PUBLIC
  CAMANIM_VERSION="${PROJECT_VERSION}"
  $<$<BOOL:${CAMANIM_RENDERING}>:CAMANIM_RENDERING=1>)
# Pixels must not depend on the machine: no fused multiply-adds where the source
# says a * b + c (GCC contracts by default wherever the target has FMA).
target_compile_options(camanim_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

add_subdirectory(camanim/base)
add_subdirectory(camanim/anim)
add_subdirectory(camanim/camera)
add_subdirectory(camanim/path)
add_subdirectory(camanim/sequence)
add_subdirectory(camanim/interchange)
if(CAMANIM_RENDERING)
  add_subdirectory(camanim/image)
  add_subdirectory(camanim/scene)
  add_subdirectory(camanim/render)
  add_subdirectory(camanim/denoise)
  add_subdirectory(camanim/overlay)
  add_subdirectory(camanim/video)
  add_subdirectory(camanim/pipeline)
  add_subdirectory(camanim/regress)
endif()

add_subdirectory(app)
