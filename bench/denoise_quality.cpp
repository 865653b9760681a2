// denoise_quality: the figures of docs/denoise.md. Not a test; asserts nothing.
//   denoise_quality error REF.exr A.exr [B.exr ...]
//     relative MSE of each image's RGB against the reference, mean over pixels
//     and channels of (a - r)^2 / (r^2 + 0.01) (the floor as in Rousselle et al. 2011)
//   denoise_quality flicker PATTERN FIRST LAST [--features PATTERN]
//     mean |frame t - frame t+1 reprojected into t| over the pixels that pass the
//     reprojection tests, with depth, normals and albedo from --features (default:
//     the sequence itself, which then needs the denoise AOVs)
//   denoise_quality ghosting PATTERN CENTRE RADIUS REF.exr A.exr [B.exr ...]
//     relative MSE of each image against the reference over the disoccluded pixels
//     of frame CENTRE of PATTERN (a sequence with the denoise AOVs): surface
//     pixels whose point lies inside the image of a frame within RADIUS but is
//     hidden there (no reprojection tap passes the tests), and over the others;
//     also over the pixels hidden in at least half of the RADIUS * 2 neighbours
//     (what a pillar moving one way uncovers is hidden on one side)
//   denoise_quality split FRAME.exr
//     the specular share of the colour and the largest |diffuse + specular - colour|
//     of a frame rendered with the diffuse / specular AOVs
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "camanim/denoise/feature_frame.hpp"
#include "camanim/denoise/temporal.hpp"
#include "camanim/image/linear_image.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace {

using namespace camanim;

double relative_mse(const LinearImage& reference, const LinearImage& image) {
  if (reference.width != image.width || reference.height != image.height)
    throw std::runtime_error("sizes differ");
  const std::size_t pixels = static_cast<std::size_t>(reference.width * reference.height);
  double sum = 0.0;
  for (std::size_t p = 0; p < pixels; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      const double r = reference.pixels[p * static_cast<std::size_t>(reference.channels) + c];
      const double a = image.pixels[p * static_cast<std::size_t>(image.channels) + c];
      sum += (a - r) * (a - r) / (r * r + 0.01);
    }
  return sum / static_cast<double>(pixels * 3);
}

std::vector<glm::vec3> colour_of(const FrameBuffer& buffer) {
  std::vector<glm::vec3> colour(static_cast<std::size_t>(buffer.width * buffer.height));
  for (std::size_t p = 0; p < colour.size(); ++p) colour[p] = {buffer.rgba[4 * p], buffer.rgba[4 * p + 1], buffer.rgba[4 * p + 2]};
  return colour;
}

double flicker(const std::string& pattern, const std::string& features_pattern, int first, int last) {
  double total = 0.0;
  std::size_t count = 0;
  for (int frame = first; frame < last; ++frame) {
    const auto load = [&](const std::string& which, int f) { return denoise::read_stored_frame(frame_output_path(which, f)); };
    const denoise::StoredFrame a = load(pattern, frame), b = load(pattern, frame + 1);
    const denoise::StoredFrame fa = load(features_pattern, frame), fb = load(features_pattern, frame + 1);
    const auto features = [](const denoise::StoredFrame& stored) {
      const FrameBuffer& buffer = stored.buffer;
      return denoise::make_feature_frame(buffer, denoise::camera_from_metadata(stored.metadata, buffer.width, buffer.height),
                                         stored.transparent, "features");
    };
    const denoise::FeatureFrame target = features(fa), source = features(fb);
    denoise::TemporalSettings settings;
    settings.max_view_angle_degrees = 180.0f;  // measure every surface point the two frames share
    const std::vector<glm::vec3> colour_a = colour_of(a.buffer);
    const denoise::Reprojected moved = denoise::reproject(target, source, colour_of(b.buffer), nullptr, settings);
    for (std::size_t p = 0; p < colour_a.size(); ++p) {
      if (moved.valid[p] == 0) continue;
      const glm::vec3 d = glm::abs(colour_a[p] - moved.value[p]);
      total += static_cast<double>(d.x + d.y + d.z) / 3.0;
      ++count;
    }
  }
  return count > 0 ? total / static_cast<double>(count) : 0.0;
}

denoise::FeatureFrame features_of(const std::string& file) {
  const denoise::StoredFrame stored = denoise::read_stored_frame(file);
  const FrameBuffer& buffer = stored.buffer;
  return denoise::make_feature_frame(buffer, denoise::camera_from_metadata(stored.metadata, buffer.width, buffer.height),
                                     stored.transparent, file);
}

// Per pixel of `centre`, the neighbours in whose view its surface point is but hidden (above).
std::vector<std::uint8_t> disocclusion_mask(const std::string& pattern, int centre, int radius) {
  const denoise::FeatureFrame target = features_of(frame_output_path(pattern, centre).string());
  std::vector<std::uint8_t> mask(target.pixels(), 0);
  for (int frame = centre - radius; frame <= centre + radius; ++frame) {
    const std::filesystem::path file = frame_output_path(pattern, frame);
    if (frame == centre || !std::filesystem::exists(file)) continue;
    const denoise::FeatureFrame source = features_of(file.string());
    const denoise::ReprojectionTaps taps = denoise::reprojection_taps(target, source, {});
    for (int y = 0; y < target.height; ++y)
      for (int x = 0; x < target.width; ++x) {
        const auto p = static_cast<std::size_t>(y * target.width + x);
        if (!target.surface(p) || taps.taps[p].count > 0) continue;
        const Ray ray = generate_ray(target.camera, {x + 0.5, y + 0.5});
        const glm::dvec3 point = ray.origin + ray.direction * static_cast<double>(target.depth[p]);
        const std::optional<Projected> projected = project_point(source.camera, point);
        if (projected && projected->pixel.x >= 1.0 && projected->pixel.y >= 1.0 && projected->pixel.x <= source.width - 1.0 &&
            projected->pixel.y <= source.height - 1.0)
          ++mask[p];
      }
  }
  return mask;
}

void print_ghosting(const std::string& pattern, int centre, int radius, const std::string& reference,
                    const std::vector<std::string>& images) {
  const std::vector<std::uint8_t> hidden_in = disocclusion_mask(pattern, centre, radius);
  const LinearImage ref = read_linear_image(reference);
  for (const int least : {1, radius}) {
    std::vector<std::uint8_t> mask(hidden_in.size());
    for (std::size_t p = 0; p < mask.size(); ++p) mask[p] = hidden_in[p] >= least ? 1 : 0;
    const std::size_t hidden = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
    std::printf("hidden in at least %d neighbours: %zu of %zu pixels\n", least, hidden, mask.size());
    for (const std::string& file : images) {
      const LinearImage image = read_linear_image(file);
      if (image.width != ref.width || image.height != ref.height || mask.size() != static_cast<std::size_t>(ref.width * ref.height))
        throw std::runtime_error(file + ": size differs from the reference or the sequence");
      std::array<double, 2> sum{0.0, 0.0};
      for (std::size_t p = 0; p < mask.size(); ++p)
        for (std::size_t c = 0; c < 3; ++c) {
          const double r = ref.pixels[p * static_cast<std::size_t>(ref.channels) + c];
          const double a = image.pixels[p * static_cast<std::size_t>(image.channels) + c];
          sum[mask[p]] += (a - r) * (a - r) / (r * r + 0.01);
        }
      const auto mean = [](double total, std::size_t n) { return n > 0 ? total / static_cast<double>(3 * n) : 0.0; };
      std::printf("relmse %s disoccluded %.6g others %.6g\n", file.c_str(), mean(sum[1], hidden),
                  mean(sum[0], mask.size() - hidden));
    }
  }
}

void print_split(const std::string& file) {
  const FrameBuffer buffer = denoise::read_stored_frame(file).buffer;
  if (buffer.specular.empty() || buffer.diffuse.empty()) throw std::runtime_error(file + ": no diffuse / specular channels");
  double colour = 0.0, specular = 0.0, worst = 0.0;
  for (std::size_t p = 0; p < buffer.rgba.size() / 4; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      const double rgb = buffer.rgba[4 * p + c];
      colour += rgb;
      specular += buffer.specular[3 * p + c];
      worst = std::max(worst, std::abs(buffer.diffuse[3 * p + c] + buffer.specular[3 * p + c] - rgb) / std::max(1.0, std::abs(rgb)));
    }
  std::printf("split %s specular_share %.4f max_sum_error %.3g\n", file.c_str(), colour > 0.0 ? specular / colour : 0.0, worst);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"denoise_quality: error and flicker figures for docs/denoise.md"};
  app.require_subcommand(1);
  std::string reference;
  std::vector<std::string> images;
  CLI::App* error = app.add_subcommand("error", "relative MSE against a reference");
  error->add_option("REF", reference)->required();
  error->add_option("IMAGES", images)->required();
  std::string pattern, features;
  int first = 0, last = 0;
  CLI::App* flicker_cmd = app.add_subcommand("flicker", "mean reprojected difference of consecutive frames");
  flicker_cmd->add_option("PATTERN", pattern)->required();
  flicker_cmd->add_option("FIRST", first)->required();
  flicker_cmd->add_option("LAST", last)->required();
  flicker_cmd->add_option("--features", features);
  std::string split_file;
  CLI::App* split_cmd = app.add_subcommand("split", "specular share and diffuse + specular - colour of one frame");
  split_cmd->add_option("FRAME", split_file)->required();
  int centre = 0, radius = 4;
  CLI::App* ghost_cmd = app.add_subcommand("ghosting", "relative MSE over the pixels disoccluded within the window");
  ghost_cmd->add_option("PATTERN", pattern)->required();
  ghost_cmd->add_option("CENTRE", centre)->required();
  ghost_cmd->add_option("RADIUS", radius)->required();
  ghost_cmd->add_option("REF", reference)->required();
  ghost_cmd->add_option("IMAGES", images)->required();
  CLI11_PARSE(app, argc, argv);
  try {
    if (*error) {
      const LinearImage ref = read_linear_image(reference);
      for (const std::string& image : images)
        std::printf("relmse %s %.6g\n", image.c_str(), relative_mse(ref, read_linear_image(image)));
    } else if (*ghost_cmd) {
      print_ghosting(pattern, centre, radius, reference, images);
    } else if (*split_cmd) {
      print_split(split_file);
    } else {
      std::printf("flicker %s %.6g\n", pattern.c_str(), flicker(pattern, features.empty() ? pattern : features, first, last));
    }
  } catch (const std::exception& e) {
    std::cerr << "denoise_quality: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
