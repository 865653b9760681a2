// `camanim preview SCENE PATH -o OUT`: overview images, frame overlays and a contact sheet of a shot.
#include <iostream>
#include <sstream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/pipeline/preview_job.hpp"

namespace camanim::app {

namespace {

struct PreviewOptions {
  PreviewJob job;
  std::string views;
  std::string resolution;
  std::string colour_by = "speed";
  std::string from, look_at;
  std::string units;
  int camera = -1;
  bool no_contact_sheet = false;
};

glm::dvec3 parse_point(const std::string& text, const std::string& option) {
  std::istringstream stream(text);
  glm::dvec3 p;
  char comma1 = 0, comma2 = 0;
  std::string rest;
  if (!(stream >> p.x >> comma1 >> p.y >> comma2 >> p.z) || comma1 != ',' || comma2 != ',' || (stream >> rest))
    throw InputError(located_message("", option, "expected X,Y,Z, got '" + text + "'"));
  return p;
}

void apply_options(PreviewOptions& o) {
  PreviewJob& job = o.job;
  if (!o.views.empty()) {
    job.views.clear();
    std::istringstream views(o.views);
    for (std::string name; std::getline(views, name, ',');) {
      const auto view = parse_overview_view(name);
      if (!view) throw InputError(located_message("", "--views", "unknown view '" + name + "' (expected top, side, three_quarter)"));
      job.views.push_back(*view);
    }
  }
  if (!o.resolution.empty()) std::tie(job.width, job.height) = parse_resolution(o.resolution);
  job.colour_by = *parse_colour_by(o.colour_by);
  if (o.from.empty() != o.look_at.empty())
    throw InputError(located_message("", o.from.empty() ? "--look-at" : "--from", "--from and --look-at go together"));
  if (!o.from.empty()) job.from_look_at = std::pair{parse_point(o.from, "--from"), parse_point(o.look_at, "--look-at")};
  if (o.camera >= 0) job.scene_camera = o.camera;
  if (job.scene_camera && job.from_look_at)
    throw InputError(located_message("", "--camera", "give either --camera or --from/--look-at, not both"));
  job.contact_sheet = !o.no_contact_sheet;
  if (!o.units.empty()) job.units = *parse_length_unit(o.units);
}

}  // namespace

void add_preview_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<PreviewOptions>();
  PreviewJob& job = o->job;
  CLI::App* command = app.add_subcommand("preview", "Draw a camera path over quick renders of the scene: overviews, frame overlays, a contact sheet");
  command->add_option("SCENE", job.shot.scene_file, "glTF 2.0 scene (.gltf or .glb)")->required()->check(CLI::ExistingFile);
  command->add_option("PATH", job.shot.path_file, "Camera path file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", job.output_dir,
                      "Output directory: overview_top.png, overview_side.png, overview_three_quarter.png "
                      "(or overview_camera.png), frame_####.png, contact_sheet.png")
      ->required();
  command->add_option("--views", o->views, "Overviews to draw, comma-separated: top,side,three_quarter (default: all)");
  command->add_option("--camera", o->camera, "One overview from the scene's glTF camera N instead (see `camanim info`)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--from", o->from, "X,Y,Z: one overview from this point instead (with --look-at)");
  command->add_option("--look-at", o->look_at, "X,Y,Z: the point the --from view looks at");
  command->add_option("--vfov", job.vfov_degrees, "Vertical field of view of the --from view, degrees")
      ->check(CLI::Range(1.0, 170.0))
      ->capture_default_str();
  command->add_option("--resolution", o->resolution, "WxH of the overview images (default 1280x720)");
  command->add_option("--color-by", o->colour_by, "Path colour: speed (scene units per second, see --units) or time (s)")
      ->check(CLI::IsMember({"speed", "time"}))
      ->capture_default_str();
  command->add_option("--units", o->units,
                      "The scene's length unit, for path lengths, speeds and the scale bar: " + names(kLengthUnits) +
                          " (default m, glTF's unit; the numbers are the scene's, only the unit label changes)")
      ->check(CLI::IsMember(name_list(kLengthUnits)));
  command->add_option("--frustum-every", job.frustum_every, "Draw a camera frustum every N frames besides the keys' (0 = keys only)")
      ->check(CLI::Range(0, 1 << 20))
      ->capture_default_str();
  command->add_option("--frames", job.frames,
                      "Also render these frames (e.g. 0,48,96-120:12) at the path's resolution with the upcoming path, "
                      "next keys and a frame/time stamp drawn in");
  command->add_flag("--no-contact-sheet", o->no_contact_sheet, "Do not write contact_sheet.png");
  command->add_option("--sheet-every", job.sheet_every, "Contact sheet: every Nth frame (default: about 24 thumbnails)")
      ->check(CLI::Range(0, 1 << 20));
  command->add_option("--sheet-columns", job.sheet_columns, "Contact sheet: thumbnails per row")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--thumbnail-width", job.thumbnail_width, "Contact sheet: thumbnail width in pixels")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  command->add_option("--spp", job.shot.settings.spp, "Samples per pixel of the preview renders (default 4)")->check(CLI::Range(1, 1 << 16));
  command->add_option("--threads", job.shot.threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 4096))->capture_default_str();
  command->add_option("--scene", job.shot.scene_index, "glTF scene index (default: the file's default scene)");
  command->add_option("--animation", job.shot.animation,
                      "The scene's node animation the renders show: all (the default), none (the rest pose), or one "
                      "animation's name or index, as `camanim render --animation`");
  command->add_option("--scene-time-offset", job.shot.scene_time_offset,
                      "Seconds added to the path's time to get the scene animation's time (default 0)")
      ->check(CLI::Range(-1e9, 1e9));
  command->add_flag("--lenient", job.shot.lenient, "Render with missing textures (warn instead of failing)");
  command->add_flag("--allow-outside-uris", job.shot.allow_outside_uris,
                    "Let the scene's buffers and images lie outside its folder");
  command->add_flag("--overwrite", job.overwrite, "Replace existing files in OUT (otherwise they are an error)");
  command->footer(
      "Renders with the fast preview integrator. Parts of the path that scene geometry hides from a view are "
      "drawn dashed and faded. Files are written atomically; existing files are never replaced unless --overwrite.\n"
      "Exit codes: 0 ok, 2 bad input or output error, 3 internal error.");
  command->callback([o, &action] {
    action = [o] {
      apply_options(*o);
      o->job.verbose = verbose();
      run_preview_job(o->job, command_log(), log_is_terminal());
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
