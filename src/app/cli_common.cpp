#include "app/cli_common.hpp"

#include <unistd.h>

#include <charconv>
#include <string_view>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim::app {

namespace {

bool parse_positive(std::string_view text, int& value) {
  const std::size_t begin = text.find_first_not_of(' ');
  const std::size_t end = text.find_last_not_of(' ');
  if (begin == std::string_view::npos) return false;
  text = text.substr(begin, end - begin + 1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && value >= 1;
}

struct Verbosity {
  bool quiet = false;
  bool verbose = false;
};

Verbosity& verbosity() {
  static Verbosity chosen;
  return chosen;
}

void add_verbosity_to_leaves(CLI::App& command) {
  const std::vector<CLI::App*> subcommands = command.get_subcommands([](CLI::App*) { return true; });
  if (subcommands.empty() && command.get_parent() != nullptr) {
    CLI::Option* quiet = command.add_flag("-q,--quiet", verbosity().quiet, "Print errors only: no progress, notes or warnings");
    command.add_flag("-v,--verbose", verbosity().verbose, "Also print the settings, load times and each frame's time")
        ->excludes(quiet);
    return;
  }
  for (CLI::App* subcommand : subcommands) add_verbosity_to_leaves(*subcommand);
}

// The command the user named: the deepest subcommand that was parsed.
const CLI::App* parsed_command(const CLI::App& app) {
  const CLI::App* command = &app;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
  return command;
}

// "render", "path import"; "" for camanim itself.
std::string command_path(const CLI::App* command) {
  std::string path;
  for (; command->get_parent() != nullptr; command = command->get_parent())
    path = command->get_name() + (path.empty() ? "" : " ") + path;
  return path;
}

}  // namespace

void add_verbosity_options(CLI::App& app) { add_verbosity_to_leaves(app); }

std::ostream& command_log() {
  static std::ostream discard(nullptr);  // no buffer: every write is dropped
  return verbosity().quiet ? discard : std::cerr;
}

bool verbose() { return verbosity().verbose; }

bool log_is_terminal() { return !verbosity().quiet && isatty(STDERR_FILENO) != 0; }

std::pair<int, int> parse_resolution(const std::string& text, const std::string& option) {
  const std::size_t separator = text.find_first_of("xX,");
  int width = 0, height = 0;
  if (separator == std::string::npos || !parse_positive(std::string_view(text).substr(0, separator), width) ||
      !parse_positive(std::string_view(text).substr(separator + 1), height))
    throw InputError(located_message("", option, "expected WxH (or W,H) with positive integers, got '" + text + "'"));
  return {width, height};
}

std::string usage_error_message(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App* command = parsed_command(app);
  const std::string name = command_path(command);
  const std::string prefix = "camanim: error: " + (name.empty() ? "" : name + ": ");
  const std::string help = name.empty() ? "camanim --help" : "camanim " + name + " --help";
  {  // An unknown option explains most other errors too (its value taken as SCENE, ...).
    std::vector<std::string> option_names;
    for (const CLI::Option* option : command->get_options()) {
      for (const std::string& long_name : option->get_lnames()) option_names.push_back("--" + long_name);
      for (const std::string& short_name : option->get_snames()) option_names.push_back("-" + short_name);
    }
    const std::vector<std::string_view> candidates(option_names.begin(), option_names.end());
    for (const std::string& word : command->remaining()) {
      if (!word.starts_with("-")) continue;
      const std::string given = word.substr(0, word.find('='));
      const std::string suggestion = closest_match(given, candidates);
      std::string message = prefix + "unknown option '" + given + "'";
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      return message + "; see " + help;
    }
  }
  return prefix + first_line(error.what()) + " (see " + help + ")";
}

}  // namespace camanim::app
