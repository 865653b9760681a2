// `camanim sample PATH`: prints the camera of every frame for other tools.
#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/sample_export.hpp"
#include "app/cli_common.hpp"

namespace camanim::app {

namespace {

struct SampleJob {
  std::string path_file;
  std::optional<double> fps;
  std::string format = "jsonl";
};

}  // namespace

void add_sample_command(CLI::App& app, CommandAction& action) {
  auto job = std::make_shared<SampleJob>();
  CLI::App* command = app.add_subcommand(
      "sample", "Print one line per frame: frame, time, position, rotation [x,y,z,w], vfov, speed");
  command->add_option("PATH", job->path_file, "Camera path file (JSON)")->required();
  command->add_option("--fps", job->fps, "Frames per second (default: the path's fps)")
      ->check(CLI::PositiveNumber & CLI::Range(0.0, kMaxFps));
  command->add_option("--format", job->format, "Output format")
      ->check(CLI::IsMember({"jsonl", "csv"}))
      ->capture_default_str();
  command->footer("Numbers are printed in full double precision. Exit codes: 0 ok, 2 bad input.");
  command->callback([job, &action] {
    action = [job] {
      const CameraPath path = load_path_file(job->path_file);
      print_warnings(path.warnings);
      const Shot shot(path, job->fps);
      write_samples(shot, *parse_sample_format(job->format), std::cout);
      std::cout.flush();
      if (!std::cout) throw OutputError("standard output: write failed");
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
