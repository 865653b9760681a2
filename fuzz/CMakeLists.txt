# libFuzzer targets (docs/reliability.md): each feeds arbitrary bytes to one
# parser and accepts only a result or an InputError; sanitizers catch the rest.
function(camanim_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE camanim_core camanim_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

camanim_fuzz_target(fuzz_path)
camanim_fuzz_target(fuzz_frame_list)
if(CAMANIM_RENDERING)
  camanim_fuzz_target(fuzz_gltf)
  camanim_fuzz_target(fuzz_manifest)
endif()
