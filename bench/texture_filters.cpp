// texture_filters: camanim's own mip pyramid (render/texture_sampler) against
// OpenImageIO 2.4's TextureSystem on the same texture and the same lookups:
// nanoseconds per lookup on one thread, error against a supersampled box
// footprint, and whether TextureSystem's results depend on the thread that
// looks up (docs/rendering.md). Not a test: it asserts nothing.
//
//   texture_filters IMAGE [--lookups N] [--anisotropy N]
//
// OpenImageIO is used directly here, outside the library's layering (bench/ is
// not a module): the point is to measure it before deciding to depend on it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <unistd.h>

#include "camanim/image/image_decode.hpp"
#include "camanim/image/srgb.hpp"
#include "camanim/render/sampling.hpp"
#include "camanim/render/texture_sampler.hpp"

using namespace camanim;

namespace {

struct Lookup {
  float s, t, dsdx, dtdx, dsdy, dtdy;
};

// Footprints as a grazing floor produces them: 0.1 to 64 texels wide, stretched
// by up to 16 along a random direction.
std::vector<Lookup> make_lookups(int count, int width) {
  render::Pcg32 rng(5, 9);
  std::vector<Lookup> lookups;
  for (int i = 0; i < count; ++i) {
    const float size = std::pow(2.0f, -3.3f + 9.3f * rng.next_float()) / static_cast<float>(width);
    const float stretch = 1.0f + 15.0f * rng.next_float() * rng.next_float();
    const float angle = 6.2831853f * rng.next_float();
    const glm::vec2 major = glm::vec2(std::cos(angle), std::sin(angle)) * size * stretch;
    const glm::vec2 minor = glm::vec2(-std::sin(angle), std::cos(angle)) * size;
    lookups.push_back({rng.next_float(), rng.next_float(), major.x, major.y, minor.x, minor.y});
  }
  return lookups;
}

// The box footprint's mean, 16 x 16 bilinear level-0 samples over the parallelogram.
glm::vec3 supersampled(const render::TextureSet& textures, const TextureRef& ref, const Lookup& l) {
  TextureRef level0 = ref;
  level0.mipmap = MipmapMode::none;
  glm::vec3 sum(0.0f);
  constexpr int n = 16;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float a = (static_cast<float>(i) + 0.5f) / n - 0.5f, b = (static_cast<float>(j) + 0.5f) / n - 0.5f;
      const glm::vec2 uv(l.s + a * l.dsdx + b * l.dsdy, l.t + a * l.dtdx + b * l.dtdy);
      sum += glm::vec3(textures.sample(level0, uv, {}, true));
    }
  return sum / static_cast<float>(n * n);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"camanim's mip pyramid against OpenImageIO's TextureSystem"};
  std::string image_file;
  int count = 200000, anisotropy = render::kMaxAnisotropy;
  app.add_option("IMAGE", image_file, "an 8-bit sRGB colour texture (PNG, JPEG, ...)")->required();
  app.add_option("--lookups", count, "lookups per run");
  app.add_option("--anisotropy", anisotropy, "OIIO's maximum anisotropy (camanim's is fixed)");
  CLI11_PARSE(app, argc, argv);

  Scene scene;
  scene.images.push_back(read_texture_file(image_file));
  const TextureImage& image = scene.images[0];
  Material material;
  material.base_color_texture.image = 0;
  scene.materials.push_back(material);
  const TextureRef& ref = scene.materials[0].base_color_texture;

  auto start = std::chrono::steady_clock::now();
  const render::TextureSet textures(scene);
  const double own_build = seconds_since(start);

  // OIIO: linear half floats (so its filtering is in linear light, like camanim's), box-filtered mips, 64 x 64 tiles.
  start = std::chrono::steady_clock::now();
  OIIO::ImageBuf linear(OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT));
  std::vector<float> pixels(image.rgba.size());
  for (std::size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = i % 4 == 3 ? static_cast<float>(image.rgba[i]) / 255.0f : srgb_eotf(static_cast<float>(image.rgba[i]) / 255.0f);
  linear.set_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, pixels.data());
  const std::string tx = (std::filesystem::temp_directory_path() / ("camanim-texture-filters-" + std::to_string(::getpid()) + ".tx")).string();
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  config.format = OIIO::TypeDesc::HALF;
  config.attribute("maketx:filtername", "box");
  config.attribute("wrapmodes", "periodic,periodic");
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, linear, tx, config)) {
    std::fprintf(stderr, "make_texture failed: %s\n", OIIO::geterror().c_str());
    return 1;
  }
  const double oiio_build = seconds_since(start);
  OIIO::TextureSystem* system = OIIO::TextureSystem::create(false);
  system->attribute("max_memory_MB", 512.0f);
  OIIO::TextureSystem::TextureHandle* handle = system->get_texture_handle(OIIO::ustring(tx));
  OIIO::TextureOpt options;
  options.swrap = options.twrap = OIIO::TextureOpt::WrapPeriodic;
  options.mipmode = OIIO::TextureOpt::MipModeAniso;
  options.interpmode = OIIO::TextureOpt::InterpBilinear;
  options.anisotropic = anisotropy;

  const std::vector<Lookup> lookups = make_lookups(count, image.width);
  std::vector<glm::vec3> own(lookups.size()), oiio(lookups.size());
  const auto run_own = [&] {
    for (std::size_t i = 0; i < lookups.size(); ++i) {
      const Lookup& l = lookups[i];
      own[i] = glm::vec3(textures.sample(ref, {l.s, l.t}, {{l.dsdx, l.dtdx}, {l.dsdy, l.dtdy}}, true));
    }
  };
  const auto run_oiio = [&](std::vector<glm::vec3>& out, bool reverse) {
    OIIO::TextureSystem::Perthread* thread = system->get_perthread_info();
    for (std::size_t k = 0; k < lookups.size(); ++k) {
      const std::size_t i = reverse ? lookups.size() - 1 - k : k;
      const Lookup& l = lookups[i];
      float rgb[3];
      system->texture(handle, thread, options, l.s, l.t, l.dsdx, l.dtdx, l.dsdy, l.dtdy, 3, rgb);
      out[i] = {rgb[0], rgb[1], rgb[2]};
    }
  };
  run_own();
  run_oiio(oiio, false);  // warm both caches
  double own_seconds = 1e30, oiio_seconds = 1e30;
  for (int round = 0; round < 3; ++round) {  // interleaved, best of three
    start = std::chrono::steady_clock::now();
    run_own();
    own_seconds = std::min(own_seconds, seconds_since(start));
    start = std::chrono::steady_clock::now();
    run_oiio(oiio, false);
    oiio_seconds = std::min(oiio_seconds, seconds_since(start));
  }

  // Thread independence: the same lookups from another thread, in reverse order.
  std::vector<glm::vec3> other(lookups.size());
  std::thread worker([&] { run_oiio(other, true); });
  worker.join();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < lookups.size(); ++i) differing += other[i] != oiio[i] ? 1 : 0;

  const std::size_t checked = std::min<std::size_t>(lookups.size(), 20000);
  double own_error = 0.0, oiio_error = 0.0, own_bias = 0.0, oiio_bias = 0.0;
  for (std::size_t i = 0; i < checked; ++i) {
    const glm::vec3 truth = supersampled(textures, ref, lookups[i]);
    const glm::vec3 a = own[i] - truth, b = oiio[i] - truth;
    own_error += glm::dot(a, a) / 3.0;
    oiio_error += glm::dot(b, b) / 3.0;
    own_bias += (a.x + a.y + a.z) / 3.0;
    oiio_bias += (b.x + b.y + b.z) / 3.0;
  }
  const double n = static_cast<double>(checked);
  std::printf("texture %s %dx%d\n", image_file.c_str(), image.width, image.height);
  std::printf("build_seconds camanim %.3f oiio_make_texture %.3f\n", own_build, oiio_build);
  std::printf("ns_per_lookup camanim %.1f oiio %.1f ratio %.2f\n", 1e9 * own_seconds / count, 1e9 * oiio_seconds / count,
              oiio_seconds / own_seconds);
  std::printf("rms_error_vs_box camanim %.5f oiio %.5f\n", std::sqrt(own_error / n), std::sqrt(oiio_error / n));
  std::printf("mean_bias camanim %.5f oiio %.5f\n", own_bias / n, oiio_bias / n);
  std::printf("oiio_lookups_differing_by_thread %zu of %zu\n", differing, lookups.size());
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0) std::printf("load_average %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  OIIO::TextureSystem::destroy(system);
  std::filesystem::remove(tx);
  return 0;
}
