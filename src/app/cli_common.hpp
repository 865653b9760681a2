// Helpers shared by the subcommands: -q/-v and the log they choose, warnings
// in one format, name tables as option choices.
#pragma once

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace camanim::app {

// Adds -q/--quiet and -v/--verbose to every command of `app` (each leaf
// subcommand); call once after registering the commands. The choice is the
// process's, like std::cerr itself: read it with command_log() and verbose().
void add_verbosity_options(CLI::App& app);

// Where commands write progress, notes and warnings: std::cerr, or with
// --quiet a stream that drops everything (errors still reach std::cerr, from main).
std::ostream& command_log();
// --verbose: also the settings, load times and every frame's time.
bool verbose();
// Whether progress may rewrite its line: stderr is a terminal and not --quiet.
bool log_is_terminal();

inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) command_log() << "camanim: warning: " << warning << '\n';
}

// "a|b|c" from a name table (kIntegrators, kToneMaps, ...), for --help.
std::string names(const auto& table) {
  std::string text;
  for (const auto& info : table) text += (text.empty() ? "" : "|") + std::string(info.name);
  return text;
}

// The table's names, for CLI::IsMember.
std::vector<std::string> name_list(const auto& table) {
  std::vector<std::string> list;
  for (const auto& info : table) list.emplace_back(info.name);
  return list;
}

// "WxH", "WXH" or "W,H" with positive integers. Throws InputError naming `option`.
std::pair<int, int> parse_resolution(const std::string& text, const std::string& option = "--resolution");

// One line for a command-line error: the command, the problem and, for an
// unknown option, the closest known one ("did you mean ...").
std::string usage_error_message(const CLI::App& app, const CLI::ParseError& error);

}  // namespace camanim::app
