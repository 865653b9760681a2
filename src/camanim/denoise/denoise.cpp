#include "camanim/denoise/denoise.hpp"

#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"

namespace camanim::denoise {

std::string_view to_string(SpatialFilter filter) { return name_in(kSpatialFilters, filter); }
std::optional<SpatialFilter> parse_spatial_filter(std::string_view name) { return value_in(kSpatialFilters, name); }

std::string describe_denoise_settings(const DenoiseSettings& settings) {
  const SpatialSettings& s = settings.spatial;
  const TemporalSettings& t = settings.temporal;
  KeyValueText text;
  text.add("denoise", std::string(to_string(settings.filter))).add("firefly_sigma", format_double(settings.firefly_sigma));
  if (settings.filter == SpatialFilter::nfor)
    text.add("nfor_radius", std::to_string(settings.nfor.radius))
        .add("nfor_patch", std::to_string(settings.nfor.patch_radius))
        .add("nfor_stride", std::to_string(settings.nfor.stride))
        .add("nfor_fit_stride", std::to_string(settings.nfor.fit_stride))
        .add("nfor_first_fit_stride", std::to_string(settings.nfor.first_fit_stride))
        .add("nfor_bandwidth", format_double(settings.nfor.bandwidth))
        .add("nfor_wide_bandwidth", format_double(settings.nfor.wide_bandwidth))
        .add("nfor_selection_radius", std::to_string(settings.nfor.selection_radius))
        .add("nfor_passes", settings.nfor.second_pass ? "2" : "1");
  text.add("iterations", std::to_string(s.iterations))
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
        .add("specular_view_angle", format_double(settings.specular_view_angle_degrees))
        .add("consistency_sigma", format_double(t.consistency_sigma));
  return text.str();
}

namespace {

// Each of `signals` of the centre averaged with the neighbours' (both halves
// apart, so they stay independent), under its own view-angle limit, every
// neighbour reprojected once; each variance measured again from the two results.
// `reused` receives the frames taken per pixel by the first signal's half a.
std::vector<HalfSignal> accumulate_halves(const FeatureFrame& centre, const std::vector<const HalfSignal*>& signals,
                                          const std::vector<float>& max_view_angles_degrees,
                                          const std::vector<const FeatureFrame*>& frames,
                                          const std::vector<std::vector<const HalfSignal*>>& neighbour_signals,
                                          const TemporalSettings& settings, std::vector<std::uint8_t>* reused) {
  std::vector<Signal> centre_halves;
  std::vector<float> angles;
  for (std::size_t s = 0; s < signals.size(); ++s)
    for (std::vector<glm::vec3> HalfSignal::*half : {&HalfSignal::a, &HalfSignal::b}) {
      centre_halves.push_back({&(signals[s]->*half), &signals[s]->variance});
      angles.push_back(max_view_angles_degrees[s]);
    }
  std::vector<std::vector<Signal>> others(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (const HalfSignal* other : neighbour_signals[i])
      for (std::vector<glm::vec3> HalfSignal::*half : {&HalfSignal::a, &HalfSignal::b})
        others[i].push_back({&(other->*half), &other->variance});
  std::vector<AccumulatedSignal> accumulated = accumulate_signals(centre, centre_halves, angles, frames, others, settings);
  std::vector<HalfSignal> results(signals.size());
  for (std::size_t s = 0; s < signals.size(); ++s) {
    results[s].a = std::move(accumulated[2 * s].value);
    results[s].b = std::move(accumulated[2 * s + 1].value);
    results[s].variance = half_variance(centre, results[s]);
  }
  if (reused) *reused = std::move(accumulated.front().reused);
  return results;
}

std::vector<glm::vec3> filter_signal(const FeatureFrame& frame, const HalfSignal& signal, const DenoiseSettings& settings) {
  if (settings.filter == SpatialFilter::nfor) return filter_nfor(frame, signal, settings.nfor);
  std::vector<float> variance = signal.variance;  // of one half; the mean of two has half of it
  for (float& v : variance) v *= 0.5f;
  return filter_spatial(frame, signal.mean(), variance, settings.spatial);
}

double mean_reused(const FeatureFrame& centre, const std::vector<std::uint8_t>& reused) {
  std::size_t surfaces = 0, total = 0;
  for (std::size_t p = 0; p < reused.size(); ++p)
    if (centre.surface(p)) {
      ++surfaces;
      total += reused[p];
    }
  return surfaces > 0 ? static_cast<double>(total) / static_cast<double>(surfaces) : 0.0;
}

}  // namespace

DenoisedFrame denoise_frame(const FeatureFrame& centre, const FrameBuffer& original,
                            const std::vector<const FeatureFrame*>& neighbours, const DenoiseSettings& settings) {
  DenoisedFrame result;
  std::vector<std::uint8_t> reused;
  const FeatureFrame accumulated =
      neighbours.empty() ? centre : accumulate_temporal(centre, neighbours, settings.temporal, &reused);
  result.buffer = remodulate(centre, filter_spatial(accumulated, settings.spatial), original);
  result.mean_frames_reused = mean_reused(centre, reused);
  return result;
}

DenoisedFrame denoise_input(const DenoiseInput& centre, const FrameBuffer& original,
                            const std::vector<DenoiseInput>& neighbours, const DenoiseSettings& settings) {
  std::vector<const FeatureFrame*> frames;
  if (!centre.split) {
    for (const DenoiseInput& neighbour : neighbours) frames.push_back(neighbour.features);
    return denoise_frame(*centre.features, original, frames, settings);
  }
  const FeatureFrame& frame = *centre.features;
  std::vector<const HalfSignal*> diffuse, specular;
  for (const DenoiseInput& neighbour : neighbours)
    if (neighbour.split) {
      frames.push_back(neighbour.features);
      diffuse.push_back(&neighbour.split->diffuse);
      specular.push_back(&neighbour.split->specular);
    }
  DenoisedFrame result;
  result.split = true;
  std::vector<glm::vec3> filtered_diffuse, filtered_specular;
  if (frames.empty()) {
    filtered_diffuse = filter_signal(frame, centre.split->diffuse, settings);
    filtered_specular = filter_signal(frame, centre.split->specular, settings);
  } else {
    // Diffuse light does not depend on the view; specular light is reused within its angle, if at all.
    const bool reuse_specular = settings.specular_view_angle_degrees > 0.0f;
    std::vector<const HalfSignal*> signals{&centre.split->diffuse};
    std::vector<float> angles{180.0f};
    if (reuse_specular) {
      signals.push_back(&centre.split->specular);
      angles.push_back(settings.specular_view_angle_degrees);
    }
    std::vector<std::vector<const HalfSignal*>> neighbour_signals;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      neighbour_signals.push_back({diffuse[i]});
      if (reuse_specular) neighbour_signals.back().push_back(specular[i]);
    }
    std::vector<std::uint8_t> reused;
    const std::vector<HalfSignal> accumulated =
        accumulate_halves(frame, signals, angles, frames, neighbour_signals, settings.temporal, &reused);
    filtered_diffuse = filter_signal(frame, accumulated[0], settings);
    filtered_specular = filter_signal(frame, reuse_specular ? accumulated[1] : centre.split->specular, settings);
    result.mean_frames_reused = mean_reused(frame, reused);
  }
  result.buffer = remodulate_split(frame, filtered_diffuse, filtered_specular, original);
  return result;
}

FrameBuffer denoise_buffer(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                           const DenoiseSettings& settings) {
  FeatureFrame frame = make_feature_frame(buffer, camera, transparent, "render --denoise");
  if (has_split_aovs(buffer)) {
    const SplitFrame split = make_split_frame(frame, buffer, settings.firefly_sigma);
    return denoise_input({&frame, &split}, buffer, {}, settings).buffer;
  }
  clamp_fireflies(frame, settings.firefly_sigma);
  return remodulate(frame, filter_spatial(frame, settings.spatial), buffer);
}

}  // namespace camanim::denoise
