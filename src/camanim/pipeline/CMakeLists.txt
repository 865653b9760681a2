# The shot pipeline: specs and plans, the scene library, sessions, frame sinks
# and the render and preview jobs built from them.
target_sources(camanim_core PRIVATE
  shot_plan.cpp shot_fingerprint.cpp scene_library.cpp scene_lint.cpp shot_session.cpp frame_sink.cpp image_sequence_sink.cpp write_queue.cpp
  frame_claim.cpp shot_status.cpp farm_slurm.cpp
  render_job.cpp preview_job.cpp)
