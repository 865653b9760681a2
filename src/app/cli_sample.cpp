// `camanim sample PATH`: prints the camera of every frame for other tools, or
// writes dataset poses with intrinsics (nerfstudio, COLMAP, TUM).
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/interchange/dataset_poses.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "camanim/sequence/sample_export.hpp"

namespace camanim::app {

namespace {

struct SampleJob {
  std::string path_file;
  std::optional<double> fps;
  std::string format = "jsonl";
  std::string resolution;
  std::string frames;
  std::string output;
  std::string image_pattern = "frame_####.png";
};

std::vector<std::string> format_names() {
  std::vector<std::string> names;
  for (const auto& info : kSampleFormats) names.emplace_back(info.name);
  for (const auto& info : kDatasetFormats) names.emplace_back(info.name);
  return names;
}

void write_dataset(const SampleJob& job, const CameraPath& path, const Shot& shot, DatasetFormat format) {
  DatasetOptions options;
  options.width = path.width;
  options.height = path.height;
  if (!job.resolution.empty()) std::tie(options.width, options.height) = parse_resolution(job.resolution);
  options.frames = parse_frame_list(job.frames, shot.frame_count());
  validate_frame_pattern(job.image_pattern);
  options.image_pattern = job.image_pattern;
  const std::vector<DatasetFile> files = export_dataset_poses(shot, format, options);
  if (job.output.empty()) {
    if (files.size() > 1) throw InputError(located_message("", "-o", "colmap writes three files: give a folder"));
    std::cout << files.front().contents;
    return;
  }
  // colmap always writes into a folder; the others into the named file.
  const std::filesystem::path output(job.output);
  for (const DatasetFile& file : files) {
    const std::filesystem::path target = files.size() > 1 ? output / file.name : output;
    if (std::filesystem::exists(target))
      throw InputError(located_message(target.string(), "", "exists; remove it first (sample never overwrites)"));
  }
  for (const DatasetFile& file : files) write_file_atomically(files.size() > 1 ? output / file.name : output, file.contents);
}

}  // namespace

void add_sample_command(CLI::App& app, CommandAction& action) {
  auto job = std::make_shared<SampleJob>();
  CLI::App* command = app.add_subcommand(
      "sample", "Print one line per frame (frame, time, position, rotation [x,y,z,w], vfov, speed), or write "
                "dataset poses with intrinsics (nerfstudio, colmap, tum)");
  command->add_option("PATH", job->path_file, "Camera path file (JSON)")->required();
  command->add_option("--fps", job->fps, "Frames per second (default: the path's fps)")
      ->check(CLI::PositiveNumber & CLI::Range(0.0, kMaxFps));
  command->add_option("--format", job->format,
                      "jsonl, csv: one line per frame; nerfstudio: transforms.json (OPENCV model, zero distortion, "
                      "OpenGL camera-to-world); colmap: cameras.txt, images.txt, points3D.txt (PINHOLE, "
                      "world-to-camera, OpenCV axes) into the -o folder; tum: timestamp tx ty tz qx qy qz qw")
      ->check(CLI::IsMember(format_names()))
      ->capture_default_str();
  command->add_option("--resolution", job->resolution, "WxH for the intrinsics (default: the path's resolution)");
  command->add_option("--frames", job->frames, "Frames for nerfstudio, colmap, tum, e.g. 0-100:5 (default: all)");
  command->add_option("--image-pattern", job->image_pattern,
                      "File names of the rendered frames in nerfstudio and colmap (render -o)")
      ->capture_default_str();
  command->add_option("-o,--output", job->output, "File (nerfstudio, tum) or folder (colmap) to write; default stdout");
  command->footer("Numbers are printed in full double precision. Conventions: docs/interop.md. "
                  "Exit codes: 0 ok, 2 bad input.");
  command->callback([job, &action] {
    action = [job] {
      const CameraPath path = load_path_file(job->path_file);
      print_warnings(path.warnings);
      const Shot shot(path, job->fps);
      if (const auto dataset = parse_dataset_format(job->format)) {
        write_dataset(*job, path, shot, *dataset);
      } else {
        if (!job->resolution.empty() || !job->frames.empty() || !job->output.empty())
          throw InputError(located_message("", "--format", job->format + " takes no --resolution, --frames or -o"));
        write_samples(shot, *parse_sample_format(job->format), std::cout);
      }
      std::cout.flush();
      if (!std::cout) throw OutputError("standard output: write failed");
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
