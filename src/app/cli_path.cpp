// `camanim path import SCENE -o path.json` and `camanim path export PATH -o camera.gltf`:
// camera paths to and from glTF cameras.
#include <filesystem>
#include <iostream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/interchange/camera_export.hpp"
#include "camanim/interchange/camera_import.hpp"
#include "camanim/path/path_file.hpp"

namespace camanim::app {

namespace {

struct ImportOptions {
  std::filesystem::path scene, output;
  CameraImportOptions import;
  bool overwrite = false;
};

struct ExportOptions {
  std::filesystem::path path_file;
  CameraExportOptions export_options;
  std::filesystem::path scene;
};

void add_import(CLI::App& path_command, CommandAction& action) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App* command = path_command.add_subcommand("import", "Turn a glTF scene's camera (and its animation) into a path file");
  command->add_option("SCENE", o->scene, "glTF 2.0 file (.gltf or .glb)")->required();
  command->add_option("-o,--output", o->output, "Path file to write (JSON)")->required();
  command->add_option("--camera", o->import.choice.camera,
                      "Camera node or camera name, or a camera index (default: the first node with a camera)");
  command->add_option("--animation", o->import.choice.animation,
                      "Animation name or index (default: the first that moves the camera)");
  command->add_option("--fps", o->import.fps, "Frames per second of the path (default 24)")->check(CLI::Range(1e-3, 1000.0));
  command->add_flag("--resample", o->import.resample,
                    "Sample the animation even when the camera holds a path stored by `camanim path export`");
  command->add_flag("--overwrite", o->overwrite, "Replace an existing path file");
  command->footer(
      "The camera node's world transform (ancestors' animations included) is evaluated with each sampler's own "
      "interpolation (STEP, LINEAR, CUBICSPLINE) at every frame, so the path passes through the glTF pose at every "
      "frame time; yfov follows KHR_animation_pointer. A camera that does not move becomes a 1 s still shot.\n"
      "Exit codes: 0 ok, 2 bad input.");
  command->callback([o, &action] {
    action = [o] {
      if (!o->overwrite && std::filesystem::exists(o->output))
        throw InputError(located_message(o->output.string(), "", "exists; pass --overwrite to replace it"));
      const CameraImport imported = import_gltf_camera(o->scene, o->import);
      print_warnings(imported.warnings);
      parse_path_text(imported.path_text, o->output.string());  // what is written always reads back
      write_file_atomically(o->output, imported.path_text);
      for (const std::string& note : imported.notes) command_log() << "camanim: " << note << '\n';
      return static_cast<int>(ExitCode::ok);
    };
  });
}

void add_export(CLI::App& path_command, CommandAction& action) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* command = path_command.add_subcommand("export", "Write a path as an animated glTF camera (.gltf or .glb)");
  command->add_option("PATH", o->path_file, "Camera path file (JSON)")->required();
  command->add_option("-o,--output", o->export_options.output, "glTF file to write: .gltf (self-contained) or .glb")->required();
  command->add_option("--scene", o->scene, "Write a copy of this glTF scene with the camera added");
  command->add_option("--fps", o->export_options.fps, "Frames per second (default: the path's)")->check(CLI::Range(1e-3, 1000.0));
  command->add_flag("--overwrite", o->export_options.overwrite, "Replace an existing file");
  command->footer(
      "One camera node animated per frame (LINEAR translation and rotation), yfov and aspectRatio from the path, "
      "yfov animated through KHR_animation_pointer when it changes; the path file goes into the node's "
      "extras.camanim_path, so `camanim path import` gives it back.\nExit codes: 0 ok, 2 bad input.");
  command->callback([o, &action] {
    action = [o] {
      if (!o->scene.empty()) o->export_options.scene = o->scene;
      write_gltf_camera(o->path_file, o->export_options);
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace

void add_path_command(CLI::App& app, CommandAction& action) {
  CLI::App* command = app.add_subcommand("path", "Exchange camera paths with glTF tools (import, export)");
  command->require_subcommand(1);
  add_import(*command, action);
  add_export(*command, action);
}

}  // namespace camanim::app
