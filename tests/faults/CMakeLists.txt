# Faults during a sequence (docs/reliability.md): the camanim program killed
# with SIGKILL in the middle of a frame and resumed, a disk that fills up (a
# small tmpfs, root only: skipped otherwise), an output folder that cannot be
# written. Each script skips with exit 77 and says why when it cannot run here.
foreach(test killed_render full_disk unwritable_output)
  add_test(NAME faults.${test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh $<TARGET_FILE:camanim> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(faults.${test} PROPERTIES LABELS faults SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
