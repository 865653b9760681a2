// `camanim regress MANIFEST`: renders the manifest's cases and compares them with
// their reference frames and pose goldens; --update rewrites what is missing or fails.
#include <iostream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/regress/regress.hpp"

namespace camanim::app {

namespace {

struct RegressCliOptions {
  std::string manifest;
  RegressOptions options;
  std::string report, junit;
};

int run_regress_command(RegressCliOptions& o) {
  o.options.report_dir = o.report;
  o.options.junit_file = o.junit;
  const Manifest manifest = load_manifest(o.manifest);
  o.options.verbose = verbose();
  o.options.log_is_terminal = log_is_terminal();
  const RegressRun run = run_regress(manifest, o.options, command_log());
  print_regress_table(run, std::cout);
  for (const std::string& line : run.changed) std::cout << "regress: " << line << '\n';
  write_regress_outputs(run, manifest, o.options);
  if (!o.report.empty()) std::cout << "regress: report " << (std::filesystem::path(o.report) / "index.html").string() << '\n';
  if (!o.junit.empty()) std::cout << "regress: JUnit " << o.junit << '\n';
  if (run.failures() > 0) {
    std::cout << "regress: " << run.failures() << " failed; if the change is intended, rerun with --update to rewrite "
                 "the failing references (see docs/regress.md)\n";
    return static_cast<int>(ExitCode::check_failed);
  }
  return static_cast<int>(ExitCode::ok);
}

}  // namespace

void add_regress_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RegressCliOptions>();
  CLI::App* command = app.add_subcommand("regress", "Render a manifest of cases and compare them with reference frames");
  command->add_option("MANIFEST", o->manifest, "Regression manifest (JSON, docs/regress.md)")->required()->check(CLI::ExistingFile);
  command->add_flag("--update", o->options.update,
                    "Write the references and pose goldens that are missing or fail (and list every file written); "
                    "passing references are never touched");
  command->add_option("--report", o->report, "Folder for the HTML report (index.html with new, reference and diff images)");
  command->add_option("--junit", o->junit, "JUnit XML file for CI systems");
  command->add_option("--case", o->options.cases, "Run only this case (repeatable)");
  command->footer(
      "Without --update, references are only read: a missing reference fails.\n"
      "Exit codes: 0 every check passed, 1 a frame or pose check failed, 2 bad manifest or input, 3 internal error.");
  command->callback([o, &action] { action = [o] { return run_regress_command(*o); }; });
}

}  // namespace camanim::app
