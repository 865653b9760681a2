// Typed exceptions thrown inside camanim; only main() turns them into exit codes.
// Messages are one line and start with the file and the item they are about.
#pragma once

#include <stdexcept>
#include <string>

namespace camanim {

// Process exit codes, documented in README.md and docs/cli.md.
enum class ExitCode : int {
  ok = 0,            // success
  check_failed = 1,  // the command ran and found problems (lint, compare, regress)
  bad_input = 2,     // bad input or usage: unreadable, malformed or invalid files, bad options
  internal = 3,      // a failure that is camanim's or the system's fault
};

// Bad input or usage; the message names the file, the item and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output could not be written (disk full, permissions); also exit code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A third-party library failed in a way the input does not explain.
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds "file: item: problem", leaving out empty parts.
std::string located_message(const std::string& file, const std::string& item,
                            const std::string& problem);

}  // namespace camanim
