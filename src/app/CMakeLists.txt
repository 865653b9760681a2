add_executable(camanim)
target_sources(camanim PRIVATE main.cpp cli_common.cpp cli_sample.cpp cli_lint.cpp cli_path.cpp)
if(CAMANIM_RENDERING)
  target_sources(camanim PRIVATE cli_info.cpp cli_shot_options.cpp cli_render.cpp cli_compare.cpp cli_regress.cpp
                                  cli_preview.cpp cli_status.cpp cli_farm.cpp cli_encode.cpp cli_denoise.cpp)
endif()
target_include_directories(camanim PRIVATE ${PROJECT_SOURCE_DIR}/src)
# nlohmann-json: --json of lint, info and status.
target_link_libraries(camanim PRIVATE camanim_core CLI11::CLI11 nlohmann_json::nlohmann_json camanim_warnings)
