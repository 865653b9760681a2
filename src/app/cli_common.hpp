// Helpers shared by the subcommands: warnings to stderr in one format, name
// tables as option choices.
#pragma once

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace camanim::app {

inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::cerr << "camanim: warning: " << warning << '\n';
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
