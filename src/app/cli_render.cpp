// `camanim render SCENE PATH -o OUT_PATTERN`: renders a shot to an image sequence.
#include <unistd.h>

#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/pipeline/render_job.hpp"

namespace camanim::app {

namespace {

std::string names(const auto& table) {
  std::string text;
  for (const auto& info : table) text += (text.empty() ? "" : "|") + std::string(info.name);
  return text;
}

std::string integrator_help() {
  std::string text = "Integrator:";
  for (const IntegratorInfo& info : kIntegrators)
    text += "\n  " + std::string(info.name) + " (default spp " + std::to_string(info.default_spp) + "): " +
            std::string(info.help);
  return text;
}

// Choice options start from the ShotSpec defaults, the ones manifests use too.
struct RenderOptions {
  RenderJob job;
  std::string resolution;
  std::string integrator{to_string(job.shot.settings.integrator)};
  std::string tone_map{to_string(job.shot.output.tone_map)};
  std::string aovs;
  std::string environment{to_string(job.shot.settings.lighting.environment.kind)};
  std::vector<float> environment_color;
  std::string pixel;
  std::string overlay;
  int max_spp = 0;
};

std::vector<std::string> name_list(const auto& table) {
  std::vector<std::string> list;
  for (const auto& info : table) list.emplace_back(info.name);
  return list;
}

std::pair<int, int> parse_pair(const std::string& text, char separator, const std::string& option) {
  std::istringstream stream(text);
  int a = 0, b = 0;
  char sep = 0;
  std::string rest;
  if (!(stream >> a >> sep >> b) || sep != separator || (stream >> rest))
    throw InputError(located_message("", option, "expected A" + std::string(1, separator) + "B, got '" + text + "'"));
  return {a, b};
}

void apply_options(RenderOptions& o) {
  ShotSpec& shot = o.job.shot;
  if (!o.resolution.empty()) {
    const auto [w, h] = parse_pair(o.resolution, 'x', "--resolution");
    shot.width = w;
    shot.height = h;
  }
  shot.settings.integrator = *parse_integrator(o.integrator);
  shot.output.tone_map = *parse_tone_map(o.tone_map);
  std::istringstream aovs(o.aovs);
  for (std::string aov; std::getline(aovs, aov, ',');) {
    if (aov == "depth") shot.settings.aov_depth = true;
    else if (aov == "normal") shot.settings.aov_normal = true;
    else if (aov == "albedo") shot.settings.aov_albedo = true;
    else if (aov == "alpha") shot.output.write_alpha = true;
    else if (!aov.empty())
      throw InputError(located_message("", "--aov", "unknown '" + aov + "' (expected depth, normal, albedo, alpha)"));
  }
  EnvironmentSettings& environment = shot.settings.lighting.environment;
  environment = environment_from_text(o.environment, environment);
  if (!o.environment_color.empty()) {
    if (o.environment_color.size() != 3) throw InputError(located_message("", "--environment-color", "expected R,G,B"));
    environment.color = {o.environment_color[0], o.environment_color[1], o.environment_color[2]};
  }
  if (o.max_spp > 0) {
    if (shot.settings.spp > 0 && shot.settings.spp != o.max_spp)
      throw InputError(located_message("", "--max-spp", "differs from --spp; give one of them"));
    shot.settings.spp = o.max_spp;
  }
  const AdaptiveSettings& adaptive = shot.settings.adaptive;
  if (!adaptive.enabled && (adaptive.min_spp > 0 || adaptive.time_limit > 0.0 || o.max_spp > 0))
    throw InputError(located_message("", adaptive.min_spp > 0 ? "--min-spp" : o.max_spp > 0 ? "--max-spp" : "--time-limit",
                                     "only applies with --adaptive"));
  if (!o.pixel.empty()) o.job.pixel = parse_pair(o.pixel, ',', "--pixel");
  o.job.output.overlay_path = o.overlay == "path";
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderOptions>();
  RenderJob& job = o->job;
  ShotSpec& shot = job.shot;
  CLI::App* command = app.add_subcommand("render", "Render a camera path through a glTF scene to an image sequence");
  command->add_option("SCENE", shot.scene_file, "glTF 2.0 scene (.gltf or .glb)")->required()->check(CLI::ExistingFile);
  command->add_option("PATH", shot.path_file, "Camera path file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", job.output.pattern,
                      "Output pattern with #### or %04d for the frame number; the extension picks the format "
                      "(png, exr, jpg, tif)")
      ->required();
  command->add_option("--frames", shot.frames, "Frames to render, e.g. 0-100,120,200-300:5 (default: all; frames count from 0)");
  command->add_option("--resolution", o->resolution, "WxH (default: the path's resolution)");
  command->add_option("--integrator", o->integrator, integrator_help())
      ->check(CLI::IsMember(name_list(kIntegrators)))
      ->capture_default_str();
  command->add_option("--spp", shot.settings.spp, "Samples per pixel (default: per integrator)")->check(CLI::Range(1, 1 << 20));
  command->add_flag("--adaptive", shot.settings.adaptive.enabled,
                    "Adaptive sampling (path, preview, ao): pixels stop once their relative error is below "
                    "--noise-threshold; --spp (or --max-spp) is then the most a pixel takes; writes a sample-count AOV");
  command->add_option("--noise-threshold", shot.settings.adaptive.noise_threshold,
                      "Adaptive sampling: relative standard error at which a pixel stops")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  command->add_option("--min-spp", shot.settings.adaptive.min_spp,
                      "Adaptive sampling: samples every pixel takes first (default: the power of two >= sqrt(max))")
      ->check(CLI::Range(1, 1 << 20));
  command->add_option("--max-spp", o->max_spp, "Adaptive sampling: the most samples a pixel takes (the same as --spp)")
      ->check(CLI::Range(1, 1 << 20));
  command->add_option("--time-limit", shot.settings.adaptive.time_limit,
                      "Adaptive sampling: seconds per frame after which no new round starts (pixels then depend on "
                      "the machine's speed)")
      ->check(CLI::Range(0.0, 1e9));
  command->add_option("--max-bounces", shot.settings.max_bounces, "Path tracing: scattering events per path")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_option("--threads", shot.threads, "Worker threads (0 = all cores); never changes the pixels")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  command->add_option("--seed", shot.settings.seed, "Random seed")->capture_default_str();
  command->add_flag("--skip-existing", job.output.skip_existing,
                    "Keep frames whose stored fingerprint (scene, path, settings, frame) matches; re-render stale ones");
  command->add_flag("--overwrite", job.output.overwrite, "Replace existing frames (otherwise existing files are an error)");
  command->add_option("--aov", o->aovs, "Extra outputs: depth,normal,albedo,alpha (EXR channels, or .<aov>.exr files)");
  command->add_option("--tonemap", o->tone_map, "Tone map for 8/16-bit outputs: " + names(kToneMaps))
      ->check(CLI::IsMember(name_list(kToneMaps)))
      ->capture_default_str();
  command->add_option("--exposure", shot.output.exposure_ev, "Exposure in stops (EV)")->capture_default_str();
  command->add_option("--bits", shot.output.bits, "Bits per channel: png/tif 8 or 16, exr 16 (half) or 32 (float)");
  command->add_option("--environment", o->environment, "sky, constant, or an equirectangular HDR/EXR file")
      ->capture_default_str();
  command->add_option("--environment-color", o->environment_color, "R,G,B tint (linear)")->delimiter(',');
  command->add_option("--environment-intensity", shot.settings.lighting.environment.intensity, "Environment multiplier")
      ->capture_default_str();
  command->add_option("--environment-rotation", shot.settings.lighting.environment.rotation_degrees, "Degrees about +Y");
  command->add_flag("!--no-default-sun", shot.settings.lighting.default_sun, "Do not add a sun to scenes without lights");
  command->add_flag("!--no-light-tree", shot.settings.lighting.light_tree,
                    "Path: pick emissive triangles by power alone, not by the light tree (for comparisons)");
  command->add_option("--clamp", shot.settings.clamp_indirect, "Largest indirect contribution per path, as in Cycles (0 = off)")
      ->capture_default_str();
  command->add_option("--ao-distance", shot.settings.ao_distance, "Occlusion reach in scene units (default 10% of the scene)");
  command->add_option("--scene", shot.scene_index, "glTF scene index (default: the file's default scene)");
  command->add_flag("--lenient", shot.lenient, "Render with missing textures (warn instead of failing)");
  command->add_option("--overlay", o->overlay,
                      "path: draw the upcoming path, the next keys and a frame/time stamp into the frames (review copies)")
      ->check(CLI::IsMember({"path"}));
  command->add_option("--pixel", o->pixel, "X,Y: print this pixel's value for each frame instead of writing files");
  command->footer(
      "Frames are written atomically with the camera pose and a settings fingerprint in the header. "
      "Existing frames are never replaced unless --overwrite or --skip-existing is given.\n"
      "Exit codes: 0 ok, 2 bad input or output error, 3 internal error.");
  command->callback([o, &action] {
    action = [o] {
      apply_options(*o);
      run_render_job(o->job, std::cerr, isatty(STDERR_FILENO) != 0, std::cout);
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
