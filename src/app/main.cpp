// camanim: turns argv into a job and runs it; exceptions become exit codes here only.
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 ok, 1 check failed (lint findings, comparison failed, shot not complete), "
    "2 bad input or usage, 3 internal error.";

int code(camanim::ExitCode exit_code) { return static_cast<int>(exit_code); }

}  // namespace

int main(int argc, char** argv) {
  using camanim::ExitCode;
  CLI::App app{"camanim: camera keyframes to ray-traced fly-through animations"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", std::string("camanim ") + CAMANIM_VERSION);
  app.require_subcommand(1);

  camanim::app::CommandAction action;
  camanim::app::add_sample_command(app, action);
  camanim::app::add_lint_command(app, action);
  camanim::app::add_path_command(app, action);
#if CAMANIM_RENDERING
  camanim::app::add_info_command(app, action);
  camanim::app::add_render_command(app, action);
  camanim::app::add_compare_command(app, action);
  camanim::app::add_regress_command(app, action);
  camanim::app::add_preview_command(app, action);
  camanim::app::add_status_command(app, action);
  camanim::app::add_farm_command(app, action);
  camanim::app::add_encode_command(app, action);
  camanim::app::add_denoise_command(app, action);

#endif
  camanim::app::add_verbosity_options(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << camanim::app::usage_error_message(app, e) << '\n';
    return code(ExitCode::bad_input);
  }

  try {
    return action();
  } catch (const camanim::InputError& e) {
    std::cerr << "camanim: error: " << e.what() << '\n';
    return code(ExitCode::bad_input);
  } catch (const camanim::OutputError& e) {
    std::cerr << "camanim: error: " << e.what() << '\n';
    return code(ExitCode::bad_input);
  } catch (const std::bad_alloc&) {
    std::cerr << "camanim: error: out of memory\n";
    return code(ExitCode::internal);
  } catch (const std::exception& e) {
    std::cerr << "camanim: internal error: " << e.what() << '\n';
    return code(ExitCode::internal);
  }
}
