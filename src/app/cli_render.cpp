// `camanim render SCENE PATH -o OUT_PATTERN`: renders a shot to an image sequence.
#include <unistd.h>

#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/sequence/render_job.hpp"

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

struct RenderOptions {
  RenderJob job;
  std::string resolution;
  std::string integrator = "path";
  std::string tone_map = "aces";
  std::string aovs;
  std::string environment = "sky";
  std::vector<float> environment_color;
  std::string pixel;
  std::string overlay;
};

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
  RenderJob& job = o.job;
  if (!o.resolution.empty()) {
    const auto [w, h] = parse_pair(o.resolution, 'x', "--resolution");
    job.width = w;
    job.height = h;
  }
  job.settings.integrator = *parse_integrator(o.integrator);
  job.output.tone_map = *parse_tone_map(o.tone_map);
  std::istringstream aovs(o.aovs);
  for (std::string aov; std::getline(aovs, aov, ',');) {
    if (aov == "depth") job.settings.aov_depth = true;
    else if (aov == "normal") job.settings.aov_normal = true;
    else if (aov == "albedo") job.settings.aov_albedo = true;
    else if (aov == "alpha") job.output.write_alpha = true;
    else if (!aov.empty())
      throw InputError(located_message("", "--aov", "unknown '" + aov + "' (expected depth, normal, albedo, alpha)"));
  }
  EnvironmentSettings& environment = job.settings.environment;
  if (o.environment == "sky") {
    environment.kind = EnvironmentKind::sky;
  } else if (o.environment == "constant") {
    environment.kind = EnvironmentKind::constant;
  } else {
    environment.kind = EnvironmentKind::map;
    environment.map = o.environment;
  }
  if (!o.environment_color.empty()) {
    if (o.environment_color.size() != 3) throw InputError(located_message("", "--environment-color", "expected R,G,B"));
    environment.color = {o.environment_color[0], o.environment_color[1], o.environment_color[2]};
  }
  if (!o.pixel.empty()) job.pixel = parse_pair(o.pixel, ',', "--pixel");
  job.overlay_path = o.overlay == "path";
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderOptions>();
  RenderJob& job = o->job;
  job.output.write_alpha = false;
  CLI::App* command = app.add_subcommand("render", "Render a camera path through a glTF scene to an image sequence");
  command->add_option("SCENE", job.scene_file, "glTF 2.0 scene (.gltf or .glb)")->required()->check(CLI::ExistingFile);
  command->add_option("PATH", job.path_file, "Camera path file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", job.output_pattern,
                      "Output pattern with #### or %04d for the frame number; the extension picks the format "
                      "(png, exr, jpg, tif)")
      ->required();
  command->add_option("--frames", job.frames, "Frames to render, e.g. 0-100,120,200-300:5 (default: all; frames count from 0)");
  command->add_option("--resolution", o->resolution, "WxH (default: the path's resolution)");
  command->add_option("--integrator", o->integrator, integrator_help())
      ->check(CLI::IsMember({"preview", "path", "eyelight", "ao"}))
      ->capture_default_str();
  command->add_option("--spp", job.settings.spp, "Samples per pixel (default: per integrator)")->check(CLI::Range(1, 1 << 20));
  command->add_option("--max-bounces", job.settings.max_bounces, "Path tracing: scattering events per path")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_option("--threads", job.threads, "Worker threads (0 = all cores); never changes the pixels")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  command->add_option("--seed", job.settings.seed, "Random seed")->capture_default_str();
  command->add_flag("--skip-existing", job.skip_existing,
                    "Keep frames whose stored fingerprint (scene, path, settings, frame) matches; re-render stale ones");
  command->add_flag("--overwrite", job.overwrite, "Replace existing frames (otherwise existing files are an error)");
  command->add_option("--aov", o->aovs, "Extra outputs: depth,normal,albedo,alpha (EXR channels, or .<aov>.exr files)");
  command->add_option("--tonemap", o->tone_map, "Tone map for 8/16-bit outputs: " + names(kToneMaps))
      ->check(CLI::IsMember({"none", "aces", "reinhard"}))
      ->capture_default_str();
  command->add_option("--exposure", job.output.exposure_ev, "Exposure in stops (EV)")->capture_default_str();
  command->add_option("--bits", job.output.bits, "Bits per channel: png/tif 8 or 16, exr 16 (half) or 32 (float)");
  command->add_option("--environment", o->environment, "sky, constant, or an equirectangular HDR/EXR file")
      ->capture_default_str();
  command->add_option("--environment-color", o->environment_color, "R,G,B tint (linear)")->delimiter(',');
  command->add_option("--environment-intensity", job.settings.environment.intensity, "Environment multiplier")
      ->capture_default_str();
  command->add_option("--environment-rotation", job.settings.environment.rotation_degrees, "Degrees about +Y");
  command->add_flag("!--no-default-sun", job.settings.default_sun, "Do not add a sun to scenes without lights");
  command->add_option("--clamp", job.settings.clamp_indirect, "Largest indirect contribution per path, as in Cycles (0 = off)")
      ->capture_default_str();
  command->add_option("--ao-distance", job.settings.ao_distance, "Occlusion reach in scene units (default 10% of the scene)");
  command->add_option("--scene", job.scene_index, "glTF scene index (default: the file's default scene)");
  command->add_flag("--lenient", job.lenient, "Render with missing textures (warn instead of failing)");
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
      run_render_job(o->job, std::cerr, isatty(STDERR_FILENO) != 0);
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
