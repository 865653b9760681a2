// Running an external program (ffmpeg, ffprobe) as a child process: argv
// passed as is (no shell), stdin and stdout from/to /dev/null, stderr kept in a
// file so that a failure can be reported in one line.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace camanim {

// The program's full path: `name` itself when it contains a '/', otherwise the
// first executable match in $PATH; nullopt when there is none.
std::optional<std::filesystem::path> find_program(std::string_view name);

struct ProgramResult {
  int exit_code = 0;        // the program's exit status; 128 + N when killed by signal N
  std::string last_error;   // the last non-empty line it wrote to stderr
  std::string output;       // its stdout, when captured
};

// Runs `program` with `arguments` and waits for it. With `capture_stdout` the
// child's stdout is returned (ffprobe); otherwise it goes to /dev/null.
// `stderr_file` receives the child's stderr. Throws OutputError when the
// process cannot be started.
ProgramResult run_program(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                          const std::filesystem::path& stderr_file, bool capture_stdout = false);

}  // namespace camanim
