target_sources(camanim_tests PRIVATE test_gltf_camera.cpp test_camera_round_trip.cpp test_dataset_poses.cpp)

# The Khronos glTF Validator on `path export` output (npm gltf-validator, installed by
# scripts/install-deps.sh --with-test-data into tools/validator).
add_test(NAME interchange.gltf_validator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_export.sh $<TARGET_FILE:camanim> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/validator_work)
set_tests_properties(interchange.gltf_validator PROPERTIES SKIP_RETURN_CODE 77)

if(CAMANIM_RENDERING)
  # Blender's glTF importer on `path export --scene`: the same frame rendered by Blender
  # (Workbench) through the exported camera and by camanim, silhouette IoU >= 0.99.
  add_test(NAME interchange.blender_silhouette
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.sh $<TARGET_FILE:camanim> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/blender_work)
  set_tests_properties(interchange.blender_silhouette PROPERTIES SKIP_RETURN_CODE 77 LABELS slow)
endif()
