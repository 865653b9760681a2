# The camanim program as a user runs it: exit codes, messages and outputs.
set(cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)

# Tests that read what another test wrote: ctest runs the writer first, also
# when only the reader is selected (-R), and skips the reader if it failed.
function(tests_need writer)
  set_property(TEST ${writer} APPEND PROPERTY FIXTURES_SETUP "${writer}")
  set_property(TEST ${ARGN} APPEND PROPERTY FIXTURES_REQUIRED "${writer}")
endfunction()

# cli_test(NAME CODE [STDERR re] [STDOUT re] [EXPECTED file] [ONE_LINE] [EMPTY_STDERR] ARGS ...)
function(cli_test name code)
  cmake_parse_arguments(PARSE_ARGV 2 arg "ONE_LINE;EMPTY_STDERR" "STDERR;STDOUT;EXPECTED" "ARGS")
  # Arguments travel as one "|"-separated string: add_test would split a ";" list.
  list(JOIN arg_ARGS "|" joined_args)
  set(defines -DPROGRAM=$<TARGET_FILE:camanim> "-DARGS=${joined_args}" -DEXPECT_CODE=${code}
              -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR})
  if(arg_STDERR)
    list(APPEND defines "-DSTDERR_REGEX=${arg_STDERR}")
  endif()
  if(arg_STDOUT)
    list(APPEND defines "-DSTDOUT_REGEX=${arg_STDOUT}")
  endif()
  if(arg_EXPECTED)
    list(APPEND defines -DEXPECTED_STDOUT=${arg_EXPECTED})
  endif()
  if(arg_ONE_LINE)
    list(APPEND defines -DONE_LINE_ERROR=1)
  endif()
  if(arg_EMPTY_STDERR)
    list(APPEND defines -DEMPTY_STDERR=1)
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${run_cli})
endfunction()

cli_test(help 0 STDOUT "sample" ARGS --help)
cli_test(version 0 STDOUT "camanim [0-9]" ARGS --version)
cli_test(no_command 2 STDERR "camanim: " ARGS)
cli_test(unknown_option 2 ONE_LINE STDERR "camanim: error: sample: unknown option '--bogus'; see camanim sample --help"
         ARGS sample paths/orbit.json --bogus)
cli_test(unknown_option_suggestion 2 ONE_LINE STDERR "unknown option '--fsp' \\(did you mean '--fps'\\?\\)"
         ARGS sample paths/orbit.json --fsp 30)
cli_test(sample_scene_as_path 2 ONE_LINE STDERR "colonnade.glb: is a glTF binary scene, not a path file"
         ARGS sample scenes/colonnade.glb)
cli_test(sample_help 0 STDOUT "--format" ARGS sample --help)
cli_test(lint_help 0 STDOUT "Exit codes" ARGS lint --help)
cli_test(sample_quiet 0 EMPTY_STDERR STDOUT "frame" ARGS sample tests/cli/data/unnormalised.json -q)
cli_test(path_export_help_quiet 0 STDOUT "--quiet" ARGS path export --help)

# Golden exports of a committed example path (regenerate with the command in the message).
cli_test(sample_jsonl 0 EXPECTED ${cli_data}/example.sample.jsonl ARGS sample tests/cli/data/example.json)
cli_test(sample_csv 0 EXPECTED ${cli_data}/example.sample.csv ARGS sample tests/cli/data/example.json --format csv --fps 5)
cli_test(sample_bad_format 2 STDERR "format" ARGS sample tests/cli/data/example.json --format xml)
cli_test(sample_bad_fps 2 STDERR "fps" ARGS sample tests/cli/data/example.json --fps -3)

# Bad input: one line naming the file and the item, exit code 2.
cli_test(sample_missing_file 2 ONE_LINE STDERR "no_such.json: cannot open" ARGS sample tests/cli/data/no_such.json)
cli_test(sample_bad_vfov 2 ONE_LINE STDERR "bad_vfov.json: keyframes\\[1\\].vfov: must be in \\(0, 180\\)"
         ARGS sample tests/cli/data/bad_vfov.json)
cli_test(sample_typo 2 ONE_LINE STDERR "typo.json: keyframes\\[0\\]: unknown field 'postion' \\(did you mean 'position'\\?\\)"
         ARGS sample tests/cli/data/typo.json)
cli_test(warning_normalised 0 STDERR "warning: .*keyframes\\[1\\].rotation: quaternion has length 2; normalised"
         ARGS sample tests/cli/data/unnormalised.json)

# Lint: 0 clean, 1 findings.
cli_test(lint_clean 0 STDOUT "ok" ARGS lint paths/orbit.json)
cli_test(lint_findings 1 STDOUT "keyframes\\[0\\]->keyframes\\[1\\]: orientation turns 150.0 degrees"
         ARGS lint tests/cli/data/sharp_turn.json)
cli_test(lint_bad_input 2 ONE_LINE STDERR "typo.json" ARGS lint tests/cli/data/typo.json)

cli_test(lint_json 0 STDOUT "\"ok\": true" ARGS lint paths/orbit.json --json)

# Every example path in paths/ is valid and lint-clean, also against the scene it is shot in.
file(GLOB example_paths CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/paths/*.json)
foreach(example ${example_paths})
  get_filename_component(example_name ${example} NAME_WE)
  cli_test(lint_paths_${example_name} 0 STDOUT "ok" ARGS lint ${example})
  if(CAMANIM_RENDERING)
    cli_test(lint_scene_paths_${example_name} 0 STDOUT "ok \\(.*, in scenes/colonnade.glb\\)"
             ARGS lint ${example} --scene scenes/colonnade.glb)
  endif()
endforeach()

if(CAMANIM_RENDERING)
  # Scene-aware lint: a walk through a column of the colonnade.
  cli_test(lint_scene_findings 1 STDOUT "frames 19-21: the path passes through mesh 'column' \\(node 14\\)"
           ARGS lint tests/cli/data/through_column.json --scene scenes/colonnade.glb)
  cli_test(lint_scene_json 1 STDOUT "\"check\": \"inside\",[^}]*\"item\": \"frames 20-28\""
           ARGS lint tests/cli/data/through_column.json --scene scenes/colonnade.glb --json)
  cli_test(lint_scene_missing 2 ONE_LINE STDERR "no_scene.glb" ARGS lint paths/orbit.json --scene tests/cli/data/no_scene.glb)
  cli_test(lint_scene_bad_radius 2 ONE_LINE STDERR "--camera-radius: must be in"
           ARGS lint paths/orbit.json --scene scenes/colonnade.glb --camera-radius -1)
  cli_test(preview_collision 0 STDERR "warning: .*through_column.json: the path collides with the scene in frames 19-29"
           ARGS preview scenes/colonnade.glb tests/cli/data/through_column.json -o ${CMAKE_CURRENT_BINARY_DIR}/preview_collision
           --views top --resolution 160x90 --spp 1 --no-contact-sheet --overwrite)
endif()

if(CAMANIM_RENDERING)
  set(render_out ${CMAKE_CURRENT_BINARY_DIR}/render_out)
  set(assimp_models /usr/share/assimp/models/glTF2)
  cli_test(render_help 0 STDOUT "--skip-existing" ARGS render --help)
  cli_test(info_help 0 STDOUT "SCENE" ARGS info --help)
  cli_test(info_colonnade 0 STDOUT "triangles: 52582 unique, 361346 instanced" ARGS info scenes/colonnade.glb)
  cli_test(render_small 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/frame_####.png" --frames 5 --resolution 64x36 --integrator preview --spp 1 --overwrite)
  # -q/--quiet and -v/--verbose on every command; the summary says where the frames went.
  cli_test(render_summary 0 STDERR "frame 1/1 \\(frame 0005\\)[^\n]*\n1 frame in [0-9]+:[0-9][0-9] \\([0-9.]+ s/frame, [0-9.]+ Mrays/s\\), written to [^\n]*render_out/summary_####.png\n$"
           ARGS render scenes/colonnade.glb paths/flythrough.json -o "${render_out}/summary_####.png" --frames 5
           --resolution 32x18 --integrator preview --spp 1 --overwrite)
  cli_test(render_quiet 0 EMPTY_STDERR ARGS render scenes/colonnade.glb paths/flythrough.json -o "${render_out}/quiet_####.png"
           --frames 5,6 --resolution 32x18 --integrator preview --spp 1 --overwrite -q)
  cli_test(render_verbose 0 STDERR "camanim: settings [^\n]*integrator=preview.*frame 2/2 \\(frame 0006\\)[^\n]* took [0-9.]+ s\n"
           ARGS render scenes/colonnade.glb paths/flythrough.json -o "${render_out}/verbose_####.png"
           --frames 5,6 --resolution 32x18 --integrator preview --spp 1 --overwrite --verbose)
  cli_test(render_quiet_verbose 2 ONE_LINE STDERR "--quiet excludes --verbose|--verbose excludes --quiet"
           ARGS render scenes/colonnade.glb paths/flythrough.json -o "${render_out}/qv_####.png" -q -v)
  cli_test(render_quiet_error 2 ONE_LINE STDERR "no_scene.glb" ARGS render tests/cli/data/no_scene.glb paths/orbit.json
           -o "${render_out}/x_####.png" -q)
  cli_test(preview_quiet 0 EMPTY_STDERR ARGS preview scenes/colonnade.glb paths/flythrough.json -o "${render_out}/preview_quiet"
           --resolution 48x27 --spp 1 --no-contact-sheet --views top --overwrite --quiet)
  cli_test(preview_summary 0 STDERR "camanim: preview: 1 file written to [^\n]*preview_summary in [0-9]+:[0-9][0-9]\n$"
           ARGS preview scenes/colonnade.glb paths/flythrough.json -o "${render_out}/preview_summary"
           --resolution 48x27 --spp 1 --no-contact-sheet --views top --overwrite)
  # preview chooses the scene's animation as render does: an unknown one is refused with the choices.
  cli_test(preview_unknown_animation 2 ONE_LINE STDERR "turntable.gltf: --animation: no animation 'spin' \\(the scene has "
           ARGS preview tests/reference/scenes/turntable.gltf tests/reference/paths/turntable_still.json
           -o "${render_out}/preview_animation" --resolution 48x27 --spp 1 --no-contact-sheet --views top --overwrite
           --animation spin)
  cli_test(preview_animation_none 0 ARGS preview tests/reference/scenes/turntable.gltf
           tests/reference/paths/turntable_still.json -o "${render_out}/preview_animation_none" --resolution 48x27
           --spp 1 --no-contact-sheet --views top --frames 6 --overwrite --animation none --scene-time-offset 0.5)
  cli_test(regress_help_quiet 0 STDOUT "-q,--quiet.*-v,--verbose" ARGS regress --help)
  cli_test(render_exr_aovs 0 ARGS render scenes/colonnade.glb paths/flythrough.json
           -o ${render_out}/aov_%04d.exr --frames 5 --resolution 32x18 --integrator eyelight --aov depth,normal,albedo,alpha
           --overwrite)
  cli_test(render_pixel 0 STDOUT "frame 3 pixel 10,5: rgba" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/unused_####.png" --frames 3 --resolution 32x18 --integrator eyelight --pixel 10,5)
  cli_test(render_help_shutter 0 STDOUT "--rolling-shutter" ARGS render --help)
  cli_test(render_shutter 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/shutter_####.png" --frames 5 --resolution 32x18 --integrator eyelight --shutter 0.5
           --shutter-position start --shutter-curve triangle --rolling-shutter 0.25 --overwrite)
  cli_test(render_bad_shutter_curve 2 ONE_LINE STDERR "--shutter-curve: '-1' is not a weight >= 0" ARGS render
           scenes/colonnade.glb paths/orbit.json -o "${render_out}/curve_####.png" --shutter-curve 1,-1)
  cli_test(render_pixel_shutter 0 STDOUT "frame 3 pixel 10,5: rgba" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/unused_####.png" --frames 3 --resolution 32x18 --integrator eyelight --pixel 10,5 --shutter 1)
  cli_test(render_missing_scene 2 ONE_LINE STDERR "no_scene.glb" ARGS render tests/cli/data/no_scene.glb paths/orbit.json
           -o "${render_out}/x_####.png")
  cli_test(render_not_gltf 2 ONE_LINE STDERR "typo.json" ARGS render tests/cli/data/typo.json paths/orbit.json
           -o "${render_out}/y_####.png")
  cli_test(render_bad_frames 2 ONE_LINE STDERR "--frames" ARGS render scenes/colonnade.glb paths/orbit.json
           -o "${render_out}/z_####.png" --frames 9000)
  cli_test(render_no_placeholder 2 ONE_LINE STDERR "placeholder" ARGS render scenes/colonnade.glb paths/orbit.json
           -o ${render_out}/frame.png)
  cli_test(render_bad_extension 2 ONE_LINE STDERR "frame_0000.bmpx" ARGS render scenes/colonnade.glb paths/orbit.json
           -o "${render_out}/frame_####.bmpx")
  cli_test(render_absurd_resolution 2 ONE_LINE STDERR "--resolution" ARGS render scenes/colonnade.glb paths/orbit.json
           -o "${render_out}/r_####.png" --resolution 100000x100000)
  cli_test(render_resolution_comma 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/comma_####.png" --frames 288- --resolution 32,18 --integrator eyelight --overwrite)
  cli_test(render_bad_resolution 2 ONE_LINE STDERR "--resolution: expected WxH \\(or W,H\\)" ARGS render
           scenes/colonnade.glb paths/orbit.json -o "${render_out}/r_####.png" --resolution 32x)
  cli_test(render_range_past_end 2 ONE_LINE STDERR "write '200-' for frames 200 to the end" ARGS render
           scenes/colonnade.glb paths/flythrough.json -o "${render_out}/e_####.png" --frames 200-300)
  cli_test(render_swapped_inputs 2 ONE_LINE STDERR "flythrough.json: is a camanim path file, not a glTF scene" ARGS render
           paths/flythrough.json paths/flythrough.json -o "${render_out}/s_####.png")
  cli_test(render_skip_and_overwrite 2 ONE_LINE STDERR "excludes" ARGS render scenes/colonnade.glb
           paths/flythrough.json -o "${render_out}/k_####.png" --skip-existing --overwrite)
  cli_test(render_unknown_option 2 ONE_LINE STDERR "unknown option '--sp' \\(did you mean '--spp'\\?\\)" ARGS render
           scenes/colonnade.glb paths/flythrough.json -o "${render_out}/u_####.png" --sp 3)
  cli_test(render_help_flags 0 STDOUT "--no-default-sun  +Do not" ARGS render --help)
  cli_test(render_bad_integrator 2 STDERR "integrator" ARGS render scenes/colonnade.glb paths/orbit.json
           -o "${render_out}/i_####.png" --integrator magic)
  if(EXISTS ${assimp_models})
    cli_test(render_recursive_nodes 2 ONE_LINE STDERR "RecursiveNodes" ARGS render
             ${assimp_models}/RecursiveNodes/RecursiveNodes.gltf paths/orbit.json -o "${render_out}/n_####.png")
    cli_test(render_missing_bin 2 ONE_LINE STDERR "MissingBin" ARGS render
             ${assimp_models}/MissingBin/BoxTextured.gltf paths/orbit.json -o "${render_out}/m_####.png")
    cli_test(render_draco 2 ONE_LINE STDERR "extensionsRequired/0: Draco mesh compression \\(KHR_draco_mesh_compression\\) is not supported"
             ARGS render ${assimp_models}/draco/2CylinderEngine.gltf paths/orbit.json -o "${render_out}/d_####.png")
  endif()
  tests_need(cli.render_small cli.render_exr_aovs cli.render_pixel)

  # Denoising (docs/denoise.md): three tiny path-traced frames with the features, then the pass.
  set(denoise_out ${CMAKE_CURRENT_BINARY_DIR}/denoise_out)
  cli_test(denoise_help 0 STDOUT "--temporal" ARGS denoise --help)
  cli_test(denoise_render_features 0 ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${denoise_out}/raw_####.exr" --frames 10-12 --resolution 32x18 --integrator path --spp 4 --aov denoise --overwrite)
  cli_test(denoise_temporal 0 STDERR "denoised 3/3 \\(frame 12, 1 neighbours" ARGS denoise "${denoise_out}/raw_####.exr"
           -o "${denoise_out}/clean_####.png" --temporal 1 --overwrite)
  cli_test(denoise_refuses_existing 2 ONE_LINE STDERR "clean_0010.png: exists" ARGS denoise "${denoise_out}/raw_####.exr"
           -o "${denoise_out}/clean_####.png")
  cli_test(denoise_no_frames 2 ONE_LINE STDERR "no frames match" ARGS denoise "${denoise_out}/none_####.exr"
           -o "${denoise_out}/x_####.png")
  cli_test(denoise_not_exr 2 ONE_LINE STDERR "frame_0005.png: denoise reads EXR frames" ARGS denoise
           "${render_out}/frame_####.png" --frames 5 -o "${denoise_out}/y_####.png")
  cli_test(render_denoise 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${denoise_out}/spatial_####.png" --frames 5 --resolution 32x18 --integrator path --spp 4 --denoise --overwrite)
  tests_need(cli.denoise_render_features cli.denoise_temporal)
  tests_need(cli.denoise_temporal cli.denoise_refuses_existing)
  tests_need(cli.render_small cli.denoise_not_exr)
endif()

# The JSON Schema in docs/ agrees with camanim's validation (python3-jsonschema).
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON)
  add_test(NAME schema.paths COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/tests/schema/validate_paths.py ${PROJECT_SOURCE_DIR})
endif()

if(CAMANIM_RENDERING)
  # Path previews (docs/preview.md).
  cli_test(preview_help 0 STDOUT "--color-by" ARGS preview --help)
  cli_test(preview_small 0 STDERR "wrote .*contact_sheet.png" ARGS preview scenes/colonnade.glb paths/flythrough.json
           -o ${CMAKE_CURRENT_BINARY_DIR}/preview_out --resolution 96x54 --spp 1 --thumbnail-width 32 --sheet-every 96
           --frames 0 --overwrite)
  cli_test(preview_outside_view 0 STDERR "warning: overview_camera: the path is entirely outside the view" ARGS preview
           scenes/colonnade.glb paths/flythrough.json -o ${CMAKE_CURRENT_BINARY_DIR}/preview_away --from 0,2,30
           --look-at 0,2,60 --resolution 96x54 --spp 1 --no-contact-sheet --overwrite)
  cli_test(preview_bad_camera 2 ONE_LINE STDERR "--camera: camera 7 does not exist" ARGS preview scenes/colonnade.glb
           paths/flythrough.json -o ${CMAKE_CURRENT_BINARY_DIR}/preview_bad --camera 7)
  cli_test(preview_unwritable 2 ONE_LINE STDERR "README.md/out: cannot create the output directory" ARGS preview
           scenes/colonnade.glb paths/flythrough.json -o README.md/out)
  cli_test(preview_from_alone 2 STDERR "--from and --look-at go together" ARGS preview scenes/colonnade.glb
           paths/flythrough.json -o x --from 1,2,3)
  cli_test(render_overlay_bad 2 STDERR "overlay" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "x/frame_####.png" --overlay bogus)

  # Image comparison and regression suites (docs/regress.md).
  set(reference_frames tests/reference/colonnade-preview)
  cli_test(compare_help 0 STDOUT "--failpercent" ARGS compare --help)
  cli_test(regress_help 0 STDOUT "--update" ARGS regress --help)
  cli_test(compare_identical 0 STDOUT "PASS" ARGS compare ${reference_frames}/frame_0000.png ${reference_frames}/frame_0000.png)
  cli_test(compare_different 1 STDOUT "FAIL: .* over --fail" ARGS compare ${reference_frames}/frame_0000.png
           ${reference_frames}/frame_0096.png)
  cli_test(compare_size_mismatch 2 ONE_LINE STDERR "image sizes differ: 160x90 vs 2x2" ARGS compare
           ${reference_frames}/frame_0000.png tests/scene/data/rgba8.png)
  cli_test(compare_unreadable 2 ONE_LINE STDERR "cannot read image" ARGS compare ${reference_frames}/frame_0000.png
           tests/cli/data/example.json)
  cli_test(regress_poses_only 0 STDOUT "1 check, 0 failed" ARGS regress tests/reference/manifest.json --case flythrough-poses)
  cli_test(regress_unknown_case 2 ONE_LINE STDERR "no case named 'nope'" ARGS regress tests/reference/manifest.json --case nope)
endif()

if(CAMANIM_RENDERING)
  # Equirectangular environment maps (a small gradient made with oiiotool --pattern).
  cli_test(render_environment_map 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/env_####.png" --frames 30 --resolution 48x27 --integrator path --spp 2
           --environment tests/render/data/gradient_sky.exr --overwrite)
  cli_test(render_environment_missing 2 ONE_LINE STDERR "no_sky.exr" ARGS render scenes/colonnade.glb
           paths/flythrough.json -o "${render_out}/env2_####.png" --frames 30 --environment tests/render/data/no_sky.exr)
  cli_test(render_adaptive_preview_refused 2 ONE_LINE STDERR "--adaptive: applies to the path and ao integrators, not preview"
           ARGS render scenes/colonnade.glb paths/flythrough.json -o "${render_out}/adp_####.png" --frames 30
           --integrator preview --adaptive)
endif()

if(CAMANIM_RENDERING)
  # Farms (docs/farm.md): status and the Slurm script writer; the farms themselves run in tests/farm/.
  cli_test(render_claim_help 0 STDOUT "--claim-timeout" ARGS render --help)
  cli_test(status_help 0 STDOUT "abandoned" ARGS status --help)
  cli_test(farm_slurm_help 0 STDOUT "--max-parallel" ARGS farm slurm --help)
  cli_test(farm_no_backend 2 STDERR "camanim: " ARGS farm)
  cli_test(status_incomplete 1 STDOUT "0 done, 0 stale, 4 missing, 0 claimed, 0 abandoned.*not done: --frames 0-3"
           ARGS status scenes/colonnade.glb paths/flythrough.json -o "${render_out}/never_####.png" --frames 0-3)
  cli_test(status_json 1 STDOUT "\"not_done\": \"0-30:10\"" ARGS status scenes/colonnade.glb paths/flythrough.json
           -o "${render_out}/never_####.png" --frames 0-30:10 --json)
  cli_test(status_no_placeholder 2 ONE_LINE STDERR "placeholder" ARGS status scenes/colonnade.glb paths/orbit.json
           -o ${render_out}/frame.png)
  cli_test(status_bad_path 2 ONE_LINE STDERR "typo.json: keyframes\\[0\\]" ARGS status scenes/colonnade.glb
           tests/cli/data/typo.json -o "${render_out}/typo_####.png")
  cli_test(farm_slurm_script 0 STDOUT "wrote .*farm/render.sbatch \\(2 array tasks for 8 of 8 frames\\)" ARGS farm slurm
           scenes/colonnade.glb paths/flythrough.json -o "${render_out}/farmed/frame_####.png" --frames 0-7 --chunk 4
           --partition main --time 00:10:00 --integrator preview)
  cli_test(farm_slurm_bad_partition 2 ONE_LINE STDERR "--partition: 'a b' is not a plain Slurm value" ARGS farm slurm
           scenes/colonnade.glb paths/flythrough.json -o "${render_out}/farmed/frame_####.png" --partition "a b")
endif()

# Interchange (docs/interop.md): glTF cameras in and out, dataset poses.
set(interop_out ${CMAKE_CURRENT_BINARY_DIR}/interop_out)
file(MAKE_DIRECTORY ${interop_out})
cli_test(path_import_help 0 STDOUT "--animation" ARGS path import --help)
cli_test(path_export_help 0 STDOUT "KHR_animation_pointer" ARGS path export --help)
cli_test(path_no_action 2 STDERR "camanim: " ARGS path)
cli_test(path_export_gltf 0 ARGS path export tests/cli/data/example.json -o ${interop_out}/example.gltf --overwrite)
cli_test(path_import_stored 0 STDERR "stored by `path export`" ARGS path import ${interop_out}/example.gltf
         -o ${interop_out}/example_back.json --overwrite)
cli_test(path_import_resampled 0 STDERR "sampled at every frame at 4 fps" ARGS path import ${interop_out}/example.gltf
         -o ${interop_out}/example_resampled.json --resample --fps 4 --overwrite)
tests_need(cli.path_export_gltf cli.path_import_stored cli.path_import_resampled)
cli_test(path_import_still 0 STDERR "entrance_camera, not animated: a still shot" ARGS path import scenes/colonnade.glb
         -o ${interop_out}/entrance.json --overwrite)
cli_test(path_import_unknown_camera 2 ONE_LINE STDERR "colonnade.glb: --camera: no camera node 'nobody'" ARGS path import
         scenes/colonnade.glb --camera nobody -o ${interop_out}/nobody.json)
cli_test(path_import_not_gltf 2 ONE_LINE STDERR "example.json: asset.version: missing" ARGS path import
         tests/cli/data/example.json -o ${interop_out}/not_gltf.json)
cli_test(path_import_exists 2 ONE_LINE STDERR "example.json: exists; pass --overwrite" ARGS path import
         scenes/colonnade.glb -o tests/cli/data/example.json)
cli_test(path_export_bad_extension 2 ONE_LINE STDERR "camera.fbx: unsupported extension" ARGS path export
         tests/cli/data/example.json -o ${interop_out}/camera.fbx)
cli_test(path_export_bad_path 2 ONE_LINE STDERR "typo.json" ARGS path export tests/cli/data/typo.json -o ${interop_out}/t.gltf)
cli_test(sample_nerfstudio 0 STDOUT "\"fl_x\": 42.89" ARGS sample tests/cli/data/example.json --format nerfstudio
         --resolution 64x40 --frames 0-4:2)
cli_test(sample_colmap_needs_folder 2 ONE_LINE STDERR "-o: colmap writes three files" ARGS sample
         paths/orbit.json --format colmap)
cli_test(sample_tum 0 STDOUT "# timestamp tx ty tz qx qy qz qw\n0 0 1.6 8 " ARGS sample tests/cli/data/example.json --format tum)
cli_test(sample_jsonl_no_output 2 ONE_LINE STDERR "--format: jsonl takes no" ARGS sample paths/orbit.json -o x.txt)
if(CAMANIM_RENDERING)
  cli_test(encode_help 0 STDOUT "--crf" ARGS encode --help)
  cli_test(encode_no_frames 2 ONE_LINE STDERR "none_####.png: no frame files match the pattern" ARGS encode
           "${interop_out}/none_####.png" -o ${interop_out}/none.mp4)
  cli_test(encode_bad_container 2 ONE_LINE STDERR "shot.avi: unsupported video container" ARGS encode
           "${render_out}/frame_####.png" -o ${interop_out}/shot.avi)
  cli_test(encode_crf_for_ffv1 2 ONE_LINE STDERR "--crf: ffv1 takes no --crf" ARGS encode "${render_out}/frame_####.png"
           -o ${interop_out}/shot.mkv --codec ffv1 --crf 3)
  cli_test(render_video 0 STDERR "encoded 2 frames \\(64x36\\) at 24 fps with h264, crf 18" ARGS render
           scenes/colonnade.glb paths/flythrough.json -o "${interop_out}/video_####.png" --frames 0-1 --resolution 64x36
           --integrator eyelight --overwrite --video ${interop_out}/video.mp4)
  cli_test(render_codec_without_video 2 ONE_LINE STDERR "--codec: only applies with --video" ARGS render
           scenes/colonnade.glb paths/flythrough.json -o "${interop_out}/v_####.png" --codec h265)
  # The imported scene camera renders.
  cli_test(render_imported_camera 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb ${interop_out}/entrance.json
           -o "${interop_out}/entrance_####.png" --frames 0 --resolution 64x36 --integrator eyelight --overwrite)
  tests_need(cli.path_import_still cli.render_imported_camera)
  cli_test(render_scene_camera 0 STDERR "1 frame in" ARGS render scenes/colonnade.glb --camera entrance_camera
           -o "${interop_out}/scene_camera_####.png" --frames 0 --resolution 64x36 --integrator eyelight --overwrite)
  # An animated camera of a glTF file (the fly-through exported into a copy of the colonnade) renders.
  cli_test(path_export_scene 0 ARGS path export paths/flythrough.json --scene scenes/colonnade.glb
           -o ${interop_out}/colonnade_camera.glb --overwrite)
  cli_test(render_animated_scene_camera 0 STDERR "2 frames in" ARGS render ${interop_out}/colonnade_camera.glb
           --camera "camanim camera" -o "${interop_out}/animated_####.png" --frames 0,100 --resolution 64x36
           --integrator eyelight --overwrite)
  tests_need(cli.path_export_scene cli.render_animated_scene_camera)
  cli_test(render_scene_camera_unknown 2 ONE_LINE STDERR "colonnade.glb: --camera: no camera node 'left'" ARGS render
           scenes/colonnade.glb --camera left -o "${interop_out}/scene_camera_####.png")
  cli_test(render_path_and_camera 2 ONE_LINE STDERR "PATH: give a path file or --camera" ARGS render
           scenes/colonnade.glb paths/orbit.json --camera 0 -o "${interop_out}/both_####.png")
endif()
