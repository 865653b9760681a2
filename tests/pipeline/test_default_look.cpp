// The default look (docs/output.md): the README's fly-through through the
// default view transform is neither washed out nor clipped, and the sun
// outweighs the sky, which the first version got wrong (mean display luma
// 0.73-0.75 with ACES and the old sky, 0.05-0.13% of the pixels near white;
// bench/frame_look at 480x270, docs/output.md).
#include <catch2/catch.hpp>

#include <sstream>

#include "camanim/image/display_statistics.hpp"
#include "camanim/pipeline/shot_session.hpp"

using namespace camanim;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;

ShotSpec default_shot() {
  ShotSpec spec;  // render's defaults: path tracing, the built-in sky, agx
  spec.scene_file = kSource / "scenes" / "colonnade.glb";
  spec.path_file = kSource / "paths" / "flythrough.json";
  spec.width = 160;
  spec.height = 90;
  spec.settings.spp = 32;
  return spec;
}

}  // namespace

TEST_CASE("default look: the fly-through is mid-toned, unclipped, and lit by the sun more than the sky", "[render]") {
  SceneLibrary library;
  std::ostringstream log;
  ShotSpec spec = default_shot();
  REQUIRE(spec.output.tone_map == ToneMap::agx);
  const ShotSession session(ShotPlan(spec), library, log);
  for (const int frame : {0, 144, 250}) {
    const DisplayStatistics stats = display_statistics(session.render(frame).image.rgba, spec.output);
    INFO("frame " << frame << ": mean luma " << stats.mean_luma << ", near white " << stats.near_white_fraction
                  << ", clipped " << stats.clipped_fraction << ", near black " << stats.near_black_fraction);
    CHECK(stats.mean_luma > 0.45);
    CHECK(stats.mean_luma < 0.65);
    CHECK(stats.near_white_fraction < 0.002);
    CHECK(stats.clipped_fraction < 0.005);
    CHECK(stats.near_black_fraction < 0.01);
  }
}

TEST_CASE("default look: the sky gives less light than the sun and lamps on the fly-through", "[render]") {
  // Frame 250 (the long sunlit wall and the arcade) with and without the sky,
  // in mean linear luminance: the sky's share was 0.43 with the old sky
  // (--environment-intensity 2 now).
  SceneLibrary library;
  std::ostringstream log;
  const auto mean_luminance = [&](float sky_intensity) {
    ShotSpec spec = default_shot();
    spec.settings.spp = 8;
    spec.settings.lighting.environment.intensity = sky_intensity;
    const ShotSession session(ShotPlan(spec), library, log);
    const std::vector<float> rgba = session.render(250).image.rgba;
    double sum = 0.0;
    for (std::size_t p = 0; p < rgba.size(); p += 4)
      sum += 0.2126 * rgba[p] + 0.7152 * rgba[p + 1] + 0.0722 * rgba[p + 2];
    return sum / static_cast<double>(rgba.size() / 4);
  };
  const double with_sky = mean_luminance(1.0f), without_sky = mean_luminance(0.0f);
  const double sky_share = 1.0 - without_sky / with_sky;
  INFO("mean luminance " << with_sky << " with the sky, " << without_sky << " without: sky share " << sky_share);
  CHECK(sky_share > 0.1);   // the sky still fills the shadows
  CHECK(sky_share < 0.4);
}
