// `camanim lint PATH`: reports suspicious moves in a camera path.
#include <iostream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/sequence/lint.hpp"

namespace camanim::app {

void add_lint_command(CLI::App& app, CommandAction& action) {
  auto path_file = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("lint", "Check a camera path for sharp turns, spikes and overshoot");
  command->add_option("PATH", *path_file, "Camera path file (JSON)")->required();
  command->footer(
      "Checks: consecutive keys more than 120 degrees apart; look-at up vectors within 5 degrees of the "
      "view direction; speed or angular-speed spikes (over 3x the median); samples leaving the keys' "
      "bounding box by more than 10% of its size; vfov leaving (0, 180).\n"
      "Exit codes: 0 clean, 1 findings, 2 bad input.");
  command->callback([path_file, &action] {
    action = [path_file] {
      const CameraPath path = load_path_file(*path_file);
      print_warnings(path.warnings);
      const std::vector<LintFinding> findings = lint_path(path);
      for (const LintFinding& finding : findings)
        std::cout << path.source << ": " << finding.item << ": " << finding.message << '\n';
      if (findings.empty()) {
        std::cout << path.source << ": ok (" << path.keyframes.size() << " keyframes)\n";
        return static_cast<int>(ExitCode::ok);
      }
      std::cout << path.source << ": " << findings.size() << " finding" << (findings.size() == 1 ? "" : "s") << '\n';
      return static_cast<int>(ExitCode::check_failed);
    };
  });
}

}  // namespace camanim::app
