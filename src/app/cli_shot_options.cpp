#include "app/cli_shot_options.hpp"

#include <set>
#include <sstream>

#include "app/cli_common.hpp"
#include "camanim/base/errors.hpp"

namespace camanim::app {

namespace {


std::string integrator_help() {
  std::string text = "Integrator:";
  for (const IntegratorInfo& info : kIntegrators)
    text += "\n  " + std::string(info.name) + " (default spp " + std::to_string(info.default_spp) + "): " +
            std::string(info.help);
  return text;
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

}  // namespace

void apply_shot_options(ShotOptions& o) {
  ShotSpec& shot = o.job.shot;
  if (shot.path_file.empty() == shot.scene_camera.empty())
    throw InputError(located_message("", "PATH", "give a path file or --camera, not both or neither"));
  if (!o.resolution.empty()) {
    const auto [w, h] = parse_resolution(o.resolution);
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
    else if (aov == "variance") shot.settings.aov_variance = true;
    else if (aov == "diffuse" || aov == "specular") shot.settings.aov_specular = true;
    else if (aov == "denoise")
      shot.settings.aov_depth = shot.settings.aov_normal = shot.settings.aov_albedo = shot.settings.aov_variance =
          shot.settings.aov_specular = true;
    else if (aov == "alpha") shot.output.write_alpha = true;
    else if (!aov.empty())
      throw InputError(located_message(
          "", "--aov", "unknown '" + aov + "' (expected depth, normal, albedo, variance, diffuse, specular, denoise, alpha)"));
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
  shot.shutter.position = *parse_shutter_position(o.shutter_position);
  std::string curve_problem;
  const std::optional<ShutterCurve> curve = parse_shutter_curve(o.shutter_curve, curve_problem);
  if (!curve) throw InputError(located_message("", "--shutter-curve", curve_problem));
  shot.shutter.curve = *curve;
  if (o.no_default_sun) shot.settings.lighting.default_sun = false;
  if (!o.pixel.empty()) o.job.pixel = parse_pair(o.pixel, ',', "--pixel");
  o.job.output.overlay_path = o.overlay == "path";
}


void add_shot_options(CLI::App* command, ShotOptions& options) {
  ShotOptions* const o = &options;
  RenderJob& job = options.job;
  ShotSpec& shot = job.shot;
  const std::vector<CLI::Option*> before = command->get_options();
  const std::set<const CLI::Option*> existing(before.begin(), before.end());
  command->add_option("SCENE", shot.scene_file, "glTF 2.0 scene (.gltf or .glb)")->required()->check(CLI::ExistingFile);
  command->add_option("PATH", shot.path_file, "Camera path file (JSON); or --camera")->check(CLI::ExistingFile);
  command->add_option("--camera", shot.scene_camera,
                      "Render through the scene's own camera (node or camera name, or a camera index) and its "
                      "animation instead of a path file, as `camanim path import` reads it");
  command->add_option("-o,--output", job.output.pattern,
                      "Output pattern with #### or %04d for the frame number; the extension picks the format "
                      "(png, exr, jpg, tif)")
      ->required();
  command->add_option("--frames", shot.frames, "Frames to render, e.g. 0-100,120,200-:5 (200- runs to the end; 1..3 works too; default: all; frames count from 0)");
  command->add_option("--resolution", o->resolution, "WxH (default: the path's resolution)");
  command->add_option("--integrator", o->integrator, integrator_help())
      ->check(CLI::IsMember(name_list(kIntegrators)))
      ->capture_default_str();
  command->add_option("--spp", shot.settings.spp, "Samples per pixel (default: per integrator)")->check(CLI::Range(1, 1 << 20));
  command->add_flag("--adaptive", shot.settings.adaptive.enabled,
                    "Adaptive sampling (path, ao): pixels stop once their relative error is below "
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
  command->add_option("--shutter", shot.shutter.open,
                      "Motion blur: the fraction of the frame interval the shutter is open (0.5 = a 180-degree "
                      "shutter; 0 = none, the default); every camera sample takes its pose from the path at its own "
                      "time within the exposure")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--shutter-position", o->shutter_position,
                      "Where the exposure sits around the frame's time: " + names(kShutterPositions))
      ->check(CLI::IsMember(name_list(kShutterPositions)))
      ->capture_default_str();
  command->add_option("--shutter-curve", o->shutter_curve,
                      "How light is weighted over the opening: box, triangle, or weights at evenly spaced times "
                      "from opening to closing, e.g. 0,1,1,0 (linear between them)")
      ->capture_default_str();
  command->add_option("--rolling-shutter", shot.shutter.rolling,
                      "Rolling shutter: rows open one after another over this fraction of the frame interval, the "
                      "top row first (0 = a global shutter, the default); combines with --shutter")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--animation", shot.animation,
                      "The scene's node animation that plays: all (every animation at once, the default), none "
                      "(the rest pose), or one animation's name or index; skins and morph targets never play")
      ->capture_default_str();
  command->add_option("--scene-time-offset", shot.scene_time_offset,
                      "Seconds added to the path's time to get the scene animation's time (default 0: a path key at "
                      "t = 2 s sees the scene at 2 s); under a shutter each camera sample sees the scene at its own time")
      ->check(CLI::Range(-1e9, 1e9));
  command->add_option("--threads", shot.threads, "Worker threads (0 = all cores); never changes the pixels")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  command->add_option("--seed", shot.settings.seed, "Random seed")->capture_default_str();
  command->add_option("--aov", o->aovs, "Extra outputs: depth,normal,albedo,variance,diffuse/specular (both, with their half-sample means),alpha, or denoise for all but alpha (EXR channels, or .<aov>.exr files)");
  command->add_flag("--denoise", shot.denoise,
                    "Denoise each frame spatially before writing it (feature-guided à-trous, docs/denoise.md); "
                    "for reuse along the path render EXR with --aov denoise and run camanim denoise --temporal");
  command->add_option("--tonemap", o->tone_map, "Tone map for 8/16-bit outputs: " + names(kToneMaps))
      ->check(CLI::IsMember(name_list(kToneMaps)))
      ->capture_default_str();
  command->add_option("--exposure", shot.output.exposure_ev, "Exposure in stops (EV)")->capture_default_str();
  command->add_option("--bits", shot.output.bits, "Bits per channel: png/tif 8 or 16, exr 16 (half) or 32 (float)");
  command->add_flag("--fast-encode", shot.output.fast_encode,
                    "PNG without row filters: several times faster to write (for previews and quick looks), the "
                    "same pixels, files the same size or larger");
  command->add_option("--environment", o->environment, "sky, constant, or an equirectangular HDR/EXR file")
      ->capture_default_str();
  command->add_option("--environment-color", o->environment_color, "R,G,B tint (linear)")->delimiter(',');
  command->add_option("--environment-intensity", shot.settings.lighting.environment.intensity, "Environment multiplier")
      ->capture_default_str();
  command->add_option("--environment-rotation", shot.settings.lighting.environment.rotation_degrees, "Degrees about +Y");
  command->add_flag("--no-default-sun", o->no_default_sun, "Do not add a sun to scenes without lights");
  command->add_flag("--light-tree", shot.settings.lighting.light_tree,
                    "Path: one light per bounce, from a light tree over the emitters (power, distance, orientation) "
                    "or the punctual lights by contribution, instead of an emissive triangle by power plus a punctual "
                    "light; pays with many emitters, see docs/rendering.md");
  command->add_option("--clamp", shot.settings.clamp_indirect, "Largest indirect contribution per path, as in Cycles (0 = off)")
      ->capture_default_str();
  command->add_option("--ao-distance", shot.settings.ao_distance, "Occlusion reach in scene units (default 10% of the scene)");
  command->add_option("--scene", shot.scene_index, "glTF scene index (default: the file's default scene)");
  command->add_flag("--lenient", shot.lenient, "Render with missing textures (warn instead of failing)");
  command->add_flag("--allow-outside-uris", shot.allow_outside_uris,
                    "Let the scene's buffers and images lie outside its folder");
  command->add_option("--overlay", o->overlay,
                      "path: draw the upcoming path, the next keys and a frame/time stamp into the frames (review copies)")
      ->check(CLI::IsMember({"path"}));
  for (CLI::Option* option : command->get_options())
    if (!existing.contains(option)) option->group(kShotOptionsGroup);
}

void add_claim_timeout_option(CLI::App* command, double& seconds) {
  command->add_option("--claim-timeout", seconds,
                      "Seconds without a heartbeat after which a frame's claim counts as abandoned and may be taken "
                      "over (claims are refreshed every timeout/6 s, at most every 30 s; a claim of a process that is "
                      "gone from this host is abandoned at once)")
      ->check(CLI::Range(1.0, 1e7))
      ->capture_default_str();
}

std::vector<std::string> given_shot_arguments(const CLI::App& command) {
  std::vector<std::string> positionals, named;
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_group() != kShotOptionsGroup || option->count() == 0) continue;
    if (option->get_positional() && !option->nonpositional()) {
      for (const std::string& value : option->results()) positionals.push_back(value);
    } else if (option->get_expected_max() == 0) {  // a flag
      for (std::size_t i = 0; i < option->count(); ++i) named.push_back(option->get_name());
    } else {
      for (const std::string& value : option->results()) named.push_back(option->get_name() + "=" + value);
    }
  }
  positionals.insert(positionals.end(), named.begin(), named.end());
  return positionals;
}

}  // namespace camanim::app
