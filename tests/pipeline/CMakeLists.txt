target_sources(camanim_tests PRIVATE test_render_job.cpp test_preview_job.cpp test_shot_session.cpp test_frame_claim.cpp
                                     test_shot_status.cpp test_write_queue.cpp test_scene_lint.cpp test_default_look.cpp
                                     test_motion_blur.cpp test_lens_keys.cpp test_animated_scene.cpp
                                     test_animated_lint.cpp)
