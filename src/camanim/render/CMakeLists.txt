target_sources(camanim_core PRIVATE
  render_settings.cpp sampling.cpp pixel_kernel.cpp camera_coverage.cpp adaptive_sampling.cpp preview_blocks.cpp preview_shading.cpp preview_lights.cpp preview_filter.cpp scene_geometry.cpp ray_tracer.cpp scene_probes.cpp instance_motion.cpp surface.cpp ray_footprint.cpp texture_sampler.cpp bsdf.cpp
  environment.cpp light_tree.cpp lights.cpp integrators.cpp renderer.cpp)
target_link_libraries(camanim_core PRIVATE embree TBB::tbb)
