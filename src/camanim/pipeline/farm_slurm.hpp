// Render farms on Slurm: a job array whose tasks each render a chunk of frames
// with claims (`camanim render --claim`), and a final job that runs `camanim
// status` once every task has ended (--dependency=afterany). Slurm is the
// engine; camanim only writes the scripts and, when asked, calls sbatch.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace camanim {

struct SlurmFarmJob {
  std::filesystem::path program;            // the camanim the nodes run (a shared path)
  std::filesystem::path working_directory;  // where relative paths in the arguments resolve (--chdir)
  // SCENE PATH -o PATTERN and the options that decide pixels, as given (--frames=LIST
  // as one word); both jobs run with them, the array tasks with their chunk's --frames instead.
  std::vector<std::string> shot_arguments;
  bool threads_given = false;  // else each task uses its allocation's $SLURM_CPUS_PER_TASK
  std::vector<int> frames;     // the frames to render (those not done)
  int chunk = 8;               // frames per array task
  int max_parallel = 0;        // tasks running at once (the array's %M), 0 = no limit
  std::string partition;       // empty = the cluster's default
  std::string time_limit;      // HH:MM:SS per task, empty = the partition's
  int cpus_per_task = 0;       // 0 = the cluster's default
  double claim_timeout_seconds = 0.0;
  std::filesystem::path script;  // the array script; the status script is <stem>-status<ext> beside it
  std::string then;              // a shell command the final job runs once the shot is complete
};

struct SlurmScripts {
  std::filesystem::path render_script, status_script, log_folder;
  std::vector<std::string> chunks;  // each task's --frames
};

// The frames split into runs of `chunk` (in order), each as a --frames list.
std::vector<std::string> chunk_frame_lists(std::span<const int> frames, int chunk);

// `text` as one word for bash (single-quoted unless plainly safe).
std::string shell_quote(std::string_view text);

// Writes both scripts (executable) and creates the log folder. Refuses, with
// OutputError naming the file, to replace a file that camanim did not write.
SlurmScripts write_slurm_scripts(const SlurmFarmJob& job);

struct SlurmSubmission {
  std::string render_job, status_job;  // Slurm job ids
};

// Submits the array and then the final job after it. Throws InputError with
// sbatch's own message when sbatch is missing or refuses a job.
SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts);

}  // namespace camanim
