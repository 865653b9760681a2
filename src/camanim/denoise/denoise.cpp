#include "camanim/denoise/denoise.hpp"

#include "camanim/base/text.hpp"

namespace camanim::denoise {

std::string describe_denoise_settings(const DenoiseSettings& settings) {
  const SpatialSettings& s = settings.spatial;
  const TemporalSettings& t = settings.temporal;
  KeyValueText text;
  text.add("denoise", "atrous")
      .add("firefly_sigma", format_double(settings.firefly_sigma))
      .add("iterations", std::to_string(s.iterations))
      .add("sigma_luminance", format_double(s.sigma_luminance))
      .add("sigma_normal", format_double(s.sigma_normal))
      .add("sigma_depth", format_double(s.sigma_depth))
      .add("sigma_albedo", format_double(s.sigma_albedo))
      .add("temporal", std::to_string(t.radius));
  if (t.radius > 0)
    text.add("max_plane_distance", format_double(t.max_plane_distance))
        .add("min_normal_cosine", format_double(t.min_normal_cosine))
        .add("max_albedo_difference", format_double(t.max_albedo_difference))
        .add("max_view_angle", format_double(t.max_view_angle_degrees))
        .add("consistency_sigma", format_double(t.consistency_sigma));
  return text.str();
}

DenoisedFrame denoise_frame(const FeatureFrame& centre, const FrameBuffer& original,
                            const std::vector<const FeatureFrame*>& neighbours, const DenoiseSettings& settings) {
  DenoisedFrame result;
  std::vector<std::uint8_t> reused;
  const FeatureFrame accumulated =
      neighbours.empty() ? centre : accumulate_temporal(centre, neighbours, settings.temporal, &reused);
  result.buffer = remodulate(centre, filter_spatial(accumulated, settings.spatial), original);
  std::size_t surfaces = 0, total = 0;
  for (std::size_t p = 0; p < reused.size(); ++p)
    if (centre.surface(p)) {
      ++surfaces;
      total += reused[p];
    }
  result.mean_frames_reused = surfaces > 0 ? static_cast<double>(total) / static_cast<double>(surfaces) : 0.0;
  return result;
}

FrameBuffer denoise_buffer(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                           const DenoiseSettings& settings) {
  FeatureFrame frame = make_feature_frame(buffer, camera, transparent, "render --denoise");
  clamp_fireflies(frame, settings.firefly_sigma);
  return remodulate(frame, filter_spatial(frame, settings.spatial), buffer);
}

}  // namespace camanim::denoise
