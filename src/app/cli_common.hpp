// Helpers shared by the subcommands: warnings to stderr in one format.
#pragma once

#include <iostream>
#include <string>
#include <vector>

namespace camanim::app {

inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::cerr << "camanim: warning: " << warning << '\n';
}

}  // namespace camanim::app
