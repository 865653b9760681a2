// frame_look: display statistics of linear frames (EXR) under each tone map and
// a range of exposures, and PNGs to look at (docs/output.md, "The default look").
// Not a test: it prints figures.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "camanim/image/display_statistics.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/image/linear_image.hpp"

int main(int argc, char** argv) {
  CLI::App app("display statistics of EXR frames under each tone map");
  std::vector<std::string> files;
  std::vector<double> exposures{-1.0, -0.5, 0.0};
  std::string png_dir;
  app.add_option("frames", files, "linear EXR frames")->required()->check(CLI::ExistingFile);
  app.add_option("--exposures", exposures, "exposures to try, EV");
  app.add_option("--png", png_dir, "also write each frame under each setting here");
  CLI11_PARSE(app, argc, argv);

  std::printf("%-28s %-9s %6s %10s %10s %10s %10s\n", "frame", "tone_map", "EV", "mean_luma", "near_white",
              "clipped", "near_black");
  for (const auto& file : files) {
    const camanim::LinearImage image = camanim::read_linear_image(file);
    camanim::FrameBuffer buffer;
    buffer.width = image.width;
    buffer.height = image.height;
    buffer.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4, 1.0f);
    const auto channels = static_cast<std::size_t>(image.channels);
    for (std::size_t p = 0; p < buffer.rgba.size() / 4; ++p)
      for (std::size_t c = 0; c < 3 && c < channels; ++c) buffer.rgba[4 * p + c] = image.pixels[p * channels + c];
    for (const auto& tone_map : camanim::kToneMaps) {
      for (const double ev : exposures) {
        camanim::OutputSettings settings;
        settings.tone_map = tone_map.value;
        settings.exposure_ev = ev;
        const auto stats = camanim::display_statistics(buffer.rgba, settings);
        std::printf("%-28s %-9s %6.2f %10.3f %10.4f %10.4f %10.4f\n",
                    std::filesystem::path(file).filename().string().c_str(), std::string(tone_map.name).c_str(), ev,
                    stats.mean_luma, stats.near_white_fraction, stats.clipped_fraction, stats.near_black_fraction);
        if (!png_dir.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "_%s_%+.1f.png", std::string(tone_map.name).c_str(), ev);
          const auto out = std::filesystem::path(png_dir) / (std::filesystem::path(file).stem().string() + name);
          camanim::write_frame(out, buffer, settings, camanim::FrameMetadata{});
        }
      }
    }
  }
  return 0;
}
