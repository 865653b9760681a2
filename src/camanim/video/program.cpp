#include "camanim/video/program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "camanim/base/errors.hpp"

extern char** environ;

namespace camanim {
namespace fs = std::filesystem;

std::optional<fs::path> find_program(std::string_view name) {
  if (name.find('/') != std::string_view::npos) {
    if (access(std::string(name).c_str(), X_OK) == 0) return fs::path(name);
    return std::nullopt;
  }
  const char* path_variable = std::getenv("PATH");
  std::istringstream folders(path_variable ? path_variable : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (folder.empty()) continue;
    const fs::path candidate = fs::path(folder) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

namespace {

std::string last_line_of(const fs::path& file) {
  std::ifstream stream(file);
  std::string line, last;
  while (std::getline(stream, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  while (!last.empty() && (last.back() == '\r' || last.back() == ' ')) last.pop_back();
  return last;
}

// posix_spawn's file actions, released on every path out.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
};

}  // namespace

ProgramResult run_program(const fs::path& program, const std::vector<std::string>& arguments,
                          const fs::path& stderr_file, bool capture_stdout) {
  std::vector<std::string> argv_text{program.string()};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_text) argv.push_back(argument.data());
  argv.push_back(nullptr);

  int stdout_pipe[2] = {-1, -1};
  if (capture_stdout && pipe2(stdout_pipe, O_CLOEXEC) != 0)
    throw OutputError(program.string() + ": cannot create a pipe: " + std::strerror(errno));

  SpawnActions spawn;
  posix_spawn_file_actions_addopen(&spawn.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (capture_stdout) posix_spawn_file_actions_adddup2(&spawn.actions, stdout_pipe[1], STDOUT_FILENO);
  else posix_spawn_file_actions_addopen(&spawn.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&spawn.actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

  pid_t child = 0;
  const int spawn_error = posix_spawn(&child, program.c_str(), &spawn.actions, nullptr, argv.data(), environ);
  if (capture_stdout) close(stdout_pipe[1]);
  if (spawn_error != 0) {
    if (capture_stdout) close(stdout_pipe[0]);
    throw OutputError(program.string() + ": cannot start: " + std::strerror(spawn_error));
  }

  ProgramResult result;
  if (capture_stdout) {
    char buffer[4096];
    for (ssize_t n; (n = read(stdout_pipe[0], buffer, sizeof buffer)) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        break;
      }
      result.output.append(buffer, static_cast<std::size_t>(n));
    }
    close(stdout_pipe[0]);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) throw OutputError(program.string() + ": lost the process: " + std::strerror(errno));
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  result.last_error = last_line_of(stderr_file);
  return result;
}

}  // namespace camanim
