# Regression-testing sources (issue 5): manifests, pose goldens, the statistical
# block test, the run itself and its reports. Image comparison is in image/.
target_sources(camanim_core PRIVATE manifest.cpp block_test.cpp pose_check.cpp regress.cpp report.cpp)
target_link_libraries(camanim_core PRIVATE nlohmann_json::nlohmann_json)
