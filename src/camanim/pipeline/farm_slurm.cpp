#include "camanim/pipeline/farm_slurm.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/pipeline/shot_status.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

// The first line after the shebang of every script camanim writes: what may be replaced.
constexpr std::string_view kMarker = "# Written by camanim farm slurm";

// The arguments as shell words; `without_frames` drops the shot's own --frames (a task names its chunk).
std::string words(const std::vector<std::string>& arguments, bool without_frames = false) {
  std::string text;
  for (const std::string& argument : arguments)
    if (!without_frames || argument.rfind("--frames=", 0) != 0) text.append(" ").append(shell_quote(argument));
  return text;
}

std::string directives(const SlurmFarmJob& job, std::string_view name, const fs::path& log) {
  std::ostringstream text;
  text << "#SBATCH --job-name=" << name << "\n#SBATCH --output=" << log.string() << "\n#SBATCH --chdir="
       << job.working_directory.string() << '\n';
  if (!job.partition.empty()) text << "#SBATCH --partition=" << job.partition << '\n';
  if (!job.time_limit.empty()) text << "#SBATCH --time=" << job.time_limit << '\n';
  if (job.cpus_per_task > 0) text << "#SBATCH --cpus-per-task=" << job.cpus_per_task << '\n';
  return text.str();
}

std::string render_script(const SlurmFarmJob& job, const SlurmScripts& scripts) {
  std::ostringstream text;
  text << "#!/bin/bash\n" << kMarker << ": each array task renders its chunk of frames.\n"
       << "# Frames are claimed beside their files, so tasks, re-submissions and other workers\n"
       << "# never render a frame twice; re-run `camanim farm slurm` to schedule what is left.\n"
       << "#SBATCH --array=0-" << scripts.chunks.size() - 1;
  if (job.max_parallel > 0) text << '%' << job.max_parallel;
  text << '\n' << directives(job, "camanim-render", scripts.log_folder / "render_%A_%a.log") << "set -euo pipefail\nchunks=(\n";
  for (const std::string& chunk : scripts.chunks) text << "  " << shell_quote(chunk) << '\n';
  text << ")\nframes=\"${chunks[$SLURM_ARRAY_TASK_ID]}\"\n"
       << "echo \"camanim farm: task $SLURM_ARRAY_TASK_ID on $(hostname -s) renders frames $frames\"\n"
       << "exec " << shell_quote(job.program.string()) << " render" << words(job.shot_arguments, true) << " --claim --claim-timeout "
       << job.claim_timeout_seconds << " --frames \"$frames\"";
  if (!job.threads_given) text << " --threads \"${SLURM_CPUS_PER_TASK:-0}\"";
  text << '\n';
  return text.str();
}

std::string status_script(const SlurmFarmJob& job, const SlurmScripts& scripts) {
  std::ostringstream text;
  text << "#!/bin/bash\n" << kMarker << ": after every render task has ended, is the shot complete?\n"
       << directives(job, "camanim-status", scripts.log_folder / "status_%j.log") << "set -euo pipefail\n"
       << shell_quote(job.program.string()) << " status" << words(job.shot_arguments) << " --claim-timeout "
       << job.claim_timeout_seconds << '\n';
  if (!job.then.empty()) text << "# The shot is complete: what comes next.\n" << job.then << '\n';
  return text.str();
}

void write_script(const fs::path& file, const std::string& contents) {
  std::error_code error;
  if (fs::exists(file, error)) {
    std::ifstream in(file);
    std::string shebang, marker;
    std::getline(in, shebang);
    std::getline(in, marker);
    if (marker.rfind(kMarker, 0) != 0)
      throw OutputError(located_message(file.string(), "", "exists and was not written by camanim farm slurm; choose another --script"));
  }
  write_file_atomically(file, contents);
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add, error);
}

// Runs a shell command, returning its exit status and what it printed (both streams).
std::pair<int, std::string> run_command(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw InternalError("cannot run '" + command + "'");
  std::string output;
  char buffer[512];
  while (const std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  const int status = ::pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, output};
}

// sbatch --parsable prints "ID" or "ID;CLUSTER".
std::string submit(const std::string& arguments, const fs::path& script) {
  const auto [code, output] = run_command("sbatch --parsable " + arguments + shell_quote(script.string()));
  const std::string last_line = output.substr(output.find_last_of('\n') == std::string::npos ? 0 : output.find_last_of('\n') + 1);
  const std::string id = last_line.substr(0, last_line.find(';'));
  if (code != 0 || id.empty() || !std::all_of(id.begin(), id.end(), ::isdigit))
    throw InputError(located_message(script.string(), "sbatch", code == 127 ? "sbatch not found (is Slurm installed?)"
                                                                           : "refused the job: " + output));
  return id;
}

}  // namespace

std::vector<std::string> chunk_frame_lists(std::span<const int> frames, int chunk) {
  std::vector<std::string> lists;
  for (std::size_t start = 0; start < frames.size(); start += static_cast<std::size_t>(chunk))
    lists.push_back(format_frame_list(frames.subspan(start, std::min<std::size_t>(static_cast<std::size_t>(chunk), frames.size() - start))));
  return lists;
}

std::string shell_quote(std::string_view text) {
  const bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("-_./:=,+@%").find(c) != std::string_view::npos;
  });
  if (safe) return std::string(text);
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

SlurmScripts write_slurm_scripts(const SlurmFarmJob& job) {
  if (job.frames.empty()) throw InputError("farm slurm: no frames to render");
  SlurmScripts scripts;
  scripts.render_script = fs::absolute(job.script);
  scripts.status_script = scripts.render_script.parent_path() /
                          (scripts.render_script.stem().string() + "-status" + scripts.render_script.extension().string());
  scripts.log_folder = scripts.render_script.parent_path() / "logs";
  scripts.chunks = chunk_frame_lists(job.frames, job.chunk);
  create_parent_folders(scripts.log_folder / "x");
  write_script(scripts.render_script, render_script(job, scripts));
  write_script(scripts.status_script, status_script(job, scripts));
  return scripts;
}

SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts) {
  SlurmSubmission submission;
  submission.render_job = submit("", scripts.render_script);
  submission.status_job = submit("--dependency=afterany:" + submission.render_job + " ", scripts.status_script);
  return submission;
}

}  // namespace camanim
