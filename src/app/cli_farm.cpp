// `camanim farm slurm SCENE PATH -o PATTERN [render options]`: a Slurm job array
// that renders the frames not done yet with claims, and a final status job.
#include <iostream>

#include "app/cli_common.hpp"
#include "app/cli_shot_options.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/pipeline/farm_slurm.hpp"
#include "camanim/pipeline/shot_status.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim::app {

namespace {

namespace fs = std::filesystem;

struct FarmOptions {
  ShotOptions shot;
  SlurmFarmJob farm;
  std::string script;
  std::string program;
  bool submit = false;
};

// Directive values go into #SBATCH lines unquoted: one word, nothing a shell or Slurm would split.
void check_word(const std::string& value, const char* option) {
  for (const char c : value)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == ',' || c == '.'))
      throw InputError(located_message("", option, "'" + value + "' is not a plain Slurm value"));
}

int run_farm_slurm(FarmOptions& o, const CLI::App& command) {
  apply_shot_options(o.shot);
  check_word(o.farm.partition, "--partition");
  check_word(o.farm.time_limit, "--time");
  ImageSequenceOptions output = o.shot.job.output;
  output.skip_existing = true;  // finished frames are what the farm keeps
  const ShotPlan plan(o.shot.job.shot);
  print_warnings(plan.path().warnings);
  ImageSequenceSink(output).check(plan);
  const ShotStatus status = shot_status(plan, output, o.farm.claim_timeout_seconds);
  o.farm.frames = status.not_done();
  if (o.farm.frames.empty()) {
    std::cout << output.pattern << ": all " << status.frames.size() << " frames are done; nothing to submit\n";
    return static_cast<int>(ExitCode::ok);
  }
  o.farm.shot_arguments = given_shot_arguments(command);
  o.farm.threads_given = command.get_option("--threads")->count() > 0;
  o.farm.working_directory = fs::current_path();
  o.farm.program = o.program.empty() ? fs::read_symlink("/proc/self/exe") : fs::absolute(o.program);
  o.farm.script = o.script.empty() ? frame_output_path(output.pattern, 0).parent_path() / "farm" / "render.sbatch" : fs::path(o.script);
  const SlurmScripts scripts = write_slurm_scripts(o.farm);
  std::cout << "wrote " << scripts.render_script.string() << " (" << count_of(scripts.chunks.size(), "array task") << " for "
            << o.farm.frames.size() << " of " << count_of(status.frames.size(), "frame") << ") and " << scripts.status_script.string()
            << "; logs go to " << scripts.log_folder.string() << '\n';
  if (!o.submit) {
    std::cout << "submit with: id=$(sbatch --parsable " << shell_quote(scripts.render_script.string())
              << ") && sbatch --dependency=afterany:$id " << shell_quote(scripts.status_script.string()) << '\n';
    return static_cast<int>(ExitCode::ok);
  }
  const SlurmSubmission submission = submit_slurm_scripts(scripts);
  std::cout << "render job " << submission.render_job << " (" << count_of(scripts.chunks.size(), "array task") << ")\n"
            << "status job " << submission.status_job << " (after " << submission.render_job << ")\n";
  return static_cast<int>(ExitCode::ok);
}

}  // namespace

void add_farm_command(CLI::App& app, CommandAction& action) {
  CLI::App* farm = app.add_subcommand("farm", "Split a shot over many machines (docs/farm.md)");
  farm->require_subcommand(1);
  auto o = std::make_shared<FarmOptions>();
  o->farm.claim_timeout_seconds = kDefaultClaimTimeoutSeconds;
  CLI::App* command = farm->add_subcommand(
      "slurm", "Write (and with --submit, submit) a Slurm job array that renders the frames not done yet, "
               "with claims, and a final job that runs `camanim status`");
  add_shot_options(command, o->shot);
  command->add_option("--chunk", o->farm.chunk, "Frames per array task")->check(CLI::Range(1, 100000))->capture_default_str();
  command->add_option("--max-parallel", o->farm.max_parallel, "Array tasks running at once (default: no limit)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--partition", o->farm.partition, "Slurm partition (default: the cluster's)");
  command->add_option("--time", o->farm.time_limit, "Time limit per array task, HH:MM:SS (default: the partition's)");
  command->add_option("--cpus-per-task", o->farm.cpus_per_task, "CPUs per array task; each renders with as many threads")
      ->check(CLI::Range(1, 4096));
  command->add_option("--script", o->script, "The job array script (default: <frames folder>/farm/render.sbatch); "
                                             "the status script goes beside it as <name>-status.sbatch");
  command->add_option("--program", o->program, "The camanim the nodes run (default: this one; it must be on a shared path)");
  command->add_option("--then", o->farm.then, "Shell command the final job runs once the shot is complete (e.g. an encode)");
  add_claim_timeout_option(command, o->farm.claim_timeout_seconds);
  command->add_flag("--submit", o->submit, "Submit both jobs with sbatch and print their ids");
  command->footer(
      "Give the same render options as to `render`. Only frames that are not done (stale, missing, abandoned, or "
      "claimed by a worker that may still finish them) are scheduled, so re-running after a failure renders what is "
      "left. Paths stay as given: the jobs run in this directory (#SBATCH --chdir).\n"
      "Exit codes: 0 ok (scripts written, jobs submitted, or nothing left to do), 2 bad input or sbatch refused.");
  command->callback([o, command, &action] { action = [o, command] { return run_farm_slurm(*o, *command); }; });
}

}  // namespace camanim::app
