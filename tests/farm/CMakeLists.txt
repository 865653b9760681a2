# Farms (docs/farm.md): workers sharing one frame list through claims, and a
# real one-node Slurm cluster the Slurm tests bring up and stop themselves
# (slurm_cluster.sh). They skip (exit 77) without slurm-wlm and munge, and
# fail instead when the environment variable CI is set.
foreach(test concurrent_workers killed_worker slurm_farm slurm_resubmit)
  add_test(NAME farm.${test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh $<TARGET_FILE:camanim> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(farm.${test} PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
# One test cluster at a time: two share the node's CPUs badly.
set_tests_properties(farm.slurm_farm farm.slurm_resubmit PROPERTIES RESOURCE_LOCK slurm_cluster)
