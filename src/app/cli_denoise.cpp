// `camanim denoise IN -o OUT [--frames LIST] [--temporal N]`: the denoise pass
// over a finished EXR sequence rendered with --aov denoise (docs/denoise.md).
#include <iostream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/denoise/denoise_job.hpp"

namespace camanim::app {

namespace {

struct DenoiseOptions {
  DenoiseJob job;
  std::string tone_map = std::string(to_string(OutputSettings{}.tone_map));  // render's default
  std::string filter = std::string(to_string(denoise::SpatialFilter::nfor));
  int nfor_passes = 2;
};

}  // namespace

void add_denoise_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<DenoiseOptions>();
  DenoiseJob& job = o->job;
  denoise::DenoiseSettings& settings = job.settings;
  CLI::App* command = app.add_subcommand("denoise", "Denoise a rendered EXR sequence (render --aov denoise), spatially and along the camera path");
  command->add_option("IN", job.input_pattern, "Input pattern with #### or %04d: EXR frames with the denoise AOVs")->required();
  command->add_option("-o,--output", job.output_pattern,
                      "Output pattern; the extension picks the format (exr keeps the AOVs; png, jpg, tif tone map)")
      ->required();
  command->add_option("--frames", job.frames, "Frames to denoise, e.g. 0-100,120 (default: every input frame found)");
  command->add_option("--temporal", settings.temporal.radius,
                      "Reuse up to N frames on each side, reprojected through depth and the stored poses (0 = spatial only)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  command->add_option("--filter", o->filter, "Spatial filter: " + names(denoise::kSpatialFilters))
      ->check(CLI::IsMember(name_list(denoise::kSpatialFilters)))
      ->capture_default_str();
  command->add_option("--nfor-radius", settings.nfor.radius, "NFOR: window radius in pixels (the window is 2 r + 1 wide)")
      ->check(CLI::Range(1, 32))
      ->capture_default_str();
  command->add_option("--nfor-bandwidth", settings.nfor.bandwidth, "NFOR: colour weight bandwidth k (larger = smoother)")
      ->check(CLI::Range(0.05, 16.0))
      ->capture_default_str();
  command->add_option("--nfor-wide-bandwidth", settings.nfor.wide_bandwidth,
                      "NFOR: bandwidth of the second candidate, chosen per pixel by estimated error (0 = one candidate only)")
      ->check(CLI::Range(0.0, 16.0))
      ->capture_default_str();
  command->add_option("--nfor-stride", settings.nfor.stride,
                      "NFOR: beyond the 7 x 7 core the window takes every S-th row and column (1 = the full window)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  command->add_option("--nfor-fit-stride", settings.nfor.fit_stride,
                      "NFOR: fit every S-th pixel's window and average the overlapping fits (0 = a fit per pixel, its own only)")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  command->add_option("--nfor-first-fit-stride", settings.nfor.first_fit_stride,
                      "NFOR: the same for the first of two passes, which only makes the second's guide")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  command->add_option("--nfor-passes", o->nfor_passes,
                      "NFOR: 2 refits with weights from the first pass's output (the default), 1 does not")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  command->add_option("--iterations", settings.spatial.iterations, "À-trous iterations (0 = no spatial filter)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  command->add_option("--sigma-luminance", settings.spatial.sigma_luminance,
                      "Edge-stopping on luminance, in standard deviations of the noise (larger = smoother)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--firefly-sigma", settings.firefly_sigma,
                      "Clamp pixels brighter than their neighbours' mean + K deviations (0 = off)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--max-view-angle", settings.temporal.max_view_angle_degrees,
                      "Temporal: degrees the view direction of a point may change for its light to be reused")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  command->add_option("--specular-view-angle", settings.specular_view_angle_degrees,
                      "Temporal, with the diffuse/specular AOVs: degrees the view may turn for specular light to be reused "
                      "(0 = never; diffuse light is reused at any angle)")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  command->add_option("--consistency-sigma", settings.temporal.consistency_sigma,
                      "Temporal: drop reprojected light more than K deviations from the frame's own 3x3 neighbourhood (0 = off)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--tonemap", o->tone_map, "Tone map for 8/16-bit outputs: " + names(kToneMaps))
      ->check(CLI::IsMember(name_list(kToneMaps)))
      ->capture_default_str();
  command->add_option("--bits", job.output.bits, "Bits per channel: png/tif 8 or 16, exr 16 (half) or 32 (float)");
  command->add_option("--threads", job.threads, "Worker threads (0 = all cores); never changes the pixels")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  command->add_flag("--overwrite", job.overwrite, "Replace existing output frames (otherwise they are an error)");
  command->footer(
      "Denoised frames keep the input's header (pose, frame, time) and add the denoise settings.\n"
      "Exit codes: 0 ok, 2 bad input or output error, 3 internal error.");
  command->callback([o, &action] {
    action = [o] {
      o->job.output.tone_map = *parse_tone_map(o->tone_map);
      o->job.settings.filter = *denoise::parse_spatial_filter(o->filter);
      o->job.settings.nfor.second_pass = o->nfor_passes == 2;
      run_denoise_job(o->job, command_log(), log_is_terminal());
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
