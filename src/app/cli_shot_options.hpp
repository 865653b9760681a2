// The options that say what a shot is: SCENE PATH -o PATTERN, the frames and
// every setting that changes pixels. `render`, `status` and `farm` declare the
// same ones, so all three mean the same frames and the same fingerprints.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "camanim/pipeline/render_job.hpp"

namespace camanim::app {

// The help group of the shot options; farm forwards exactly this group.
inline constexpr const char* kShotOptionsGroup = "Shot options";

// Choice options start from the ShotSpec defaults, the ones manifests use too.
struct ShotOptions {
  RenderJob job;
  std::string resolution;
  std::string integrator{to_string(job.shot.settings.integrator)};
  std::string tone_map{to_string(job.shot.output.tone_map)};
  std::string aovs;
  std::string environment{to_string(job.shot.settings.lighting.environment.kind)};
  std::vector<float> environment_color;
  std::string pixel;
  std::string overlay;
  std::string shutter_position{to_string(job.shot.shutter.position)};
  std::string shutter_curve = "box";
  int max_spp = 0;
  bool no_default_sun = false;
};

// Declares the shot options on `command` (in kShotOptionsGroup), filling `o`.
void add_shot_options(CLI::App* command, ShotOptions& o);
// Turns the parsed text options into the job. Throws InputError naming the option.
void apply_shot_options(ShotOptions& o);
// --claim-timeout SECONDS, shared by render, status and farm.
void add_claim_timeout_option(CLI::App* command, double& seconds);
// The shot options given on `command`'s command line, as words that repeat
// them: SCENE PATH -o PATTERN first, then --name=value for each option given.
std::vector<std::string> given_shot_arguments(const CLI::App& command);

}  // namespace camanim::app
