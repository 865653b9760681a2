// Subcommand registration for the camanim executable. Each add_*_command()
// declares its options on `app` and stores the action to run after parsing.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace camanim::app {

// Runs the chosen subcommand and returns its exit code (see ExitCode).
using CommandAction = std::function<int()>;

void add_sample_command(CLI::App& app, CommandAction& action);
void add_lint_command(CLI::App& app, CommandAction& action);
void add_path_command(CLI::App& app, CommandAction& action);
#if CAMANIM_RENDERING
void add_info_command(CLI::App& app, CommandAction& action);
void add_render_command(CLI::App& app, CommandAction& action);
void add_compare_command(CLI::App& app, CommandAction& action);
void add_regress_command(CLI::App& app, CommandAction& action);
void add_preview_command(CLI::App& app, CommandAction& action);
void add_status_command(CLI::App& app, CommandAction& action);
void add_farm_command(CLI::App& app, CommandAction& action);
void add_encode_command(CLI::App& app, CommandAction& action);
void add_denoise_command(CLI::App& app, CommandAction& action);

#endif

}  // namespace camanim::app

#if CAMANIM_RENDERING
namespace camanim {
struct VideoOptions;
}
namespace camanim::app {
// --codec and --crf, shared by encode and render --video (cli_encode.cpp).
void add_video_options(CLI::App& command, VideoOptions& video, std::string& codec);
void apply_video_codec(VideoOptions& video, const std::string& codec);
}  // namespace camanim::app
#endif
