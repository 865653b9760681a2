// The regression run: validate every case -> for each case: pose golden, then a
// shot session (scenes and BVHs shared through one library) feeding a
// comparison sink: write the new frame -> compare -> (update).
#include "camanim/regress/regress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/pipeline/frame_sink.hpp"

namespace camanim {
namespace fs = std::filesystem;

std::string_view to_string(OutcomeStatus status) {
  switch (status) {
    case OutcomeStatus::pass: return "pass";
    case OutcomeStatus::warn: return "warn";
    case OutcomeStatus::fail: return "FAIL";
    case OutcomeStatus::missing: return "MISSING";
    case OutcomeStatus::created: return "created";
    case OutcomeStatus::updated: return "updated";
  }
  return "?";
}

double Outcome::badness() const {
  double rank = 0.0;
  switch (status) {
    case OutcomeStatus::fail: rank = 4.0; break;
    case OutcomeStatus::missing: rank = 3.0; break;
    case OutcomeStatus::updated: case OutcomeStatus::created: rank = 2.0; break;
    case OutcomeStatus::warn: rank = 1.0; break;
    case OutcomeStatus::pass: rank = 0.0; break;
  }
  double within = 0.0;  // in [0, 1)
  if (statistical) within = 1.0 - 1.0 / (1.0 + statistical->max_abs_z / std::max(statistical->z_threshold, 1e-9));
  else if (compare) within = 0.5 * (compare->percent_over_fail() / 100.0) + 0.5 * std::min(compare->max_error, 0.999);
  else if (poses) within = poses->frames_failed > 0 ? 0.5 : 0.0;
  return rank + std::min(within, 0.999);
}

int RegressRun::failures() const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [](const Outcome& o) { return o.failed(); }));
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Where the new frames, reference copies and diffs of a run go.
struct WorkFolder {
  fs::path root;
  bool temporary = false;

  ~WorkFolder() {
    std::error_code error;
    if (temporary && !root.empty()) fs::remove_all(root, error);
  }
};

void require_file(const fs::path& file, const std::string& manifest, const std::string& item) {
  if (!fs::is_regular_file(file)) throw InputError(located_message(manifest, item, "no such file: " + file.string()));
}

struct CaseContext {
  const RegressCase& c;
  const RegressOptions& options;
  const fs::path& work;
  RegressRun& run;
};

void record_write(CaseContext& ctx, const fs::path& file, bool existed, const std::string& reason) {
  ctx.run.changed.push_back(std::string(existed ? "updated " : "created ") + file.string() + " (" + reason + ")");
}

// Compares each rendered frame with its reference and, under --update, rewrites it.
class ComparisonSink final : public FrameSink {
 public:
  explicit ComparisonSink(CaseContext& ctx) : ctx_(ctx) {}

  void consume(const ShotSession& session, const FramePtr& frame) override {
    ctx_.run.outcomes.push_back(check_frame(session, *frame));
  }

 private:
  Outcome check_frame(const ShotSession& session, const RenderedFrame& frame);
  CaseContext& ctx_;
};

Outcome ComparisonSink::check_frame(const ShotSession& session, const RenderedFrame& frame) {
  CaseContext& ctx = ctx_;
  const RegressCase& c = ctx.c;
  const auto start = Clock::now();
  Outcome outcome;
  outcome.case_name = c.name;
  outcome.frame = frame.frame;
  const FrameMetadata metadata = session.metadata(frame);
  std::optional<BlockStats> fresh_stats;
  if (c.statistical) fresh_stats = block_stats(frame.batches, c.statistical->block, frame.seed);

  const std::string stem = c.name + "/" + reference_frame_stem(frame.frame);
  const fs::path new_file = ctx.work / (stem + ".new.png");
  write_frame(new_file, frame.image, c.shot.output, metadata);
  outcome.new_image = stem + ".new.png";

  const fs::path reference = reference_frame_path(c, frame.frame);
  const fs::path blocks = reference_blocks_path(c, frame.frame);
  const bool have_reference = fs::exists(reference) && (!c.statistical || fs::exists(blocks));
  bool needs_update = false;
  std::string reason;
  if (!have_reference) {
    outcome.status = OutcomeStatus::missing;
    reason = "missing";
    outcome.message = "no reference " + (fs::exists(reference) ? blocks : reference).string() +
                      "; run with --update to create it";
    needs_update = true;
  } else {
    const fs::path reference_copy = ctx.work / (stem + ".ref.png");
    std::error_code error;
    fs::create_directories(reference_copy.parent_path(), error);
    fs::copy_file(reference, reference_copy, fs::copy_options::overwrite_existing, error);
    if (!error) outcome.reference_image = stem + ".ref.png";
    const LinearImage fresh = read_linear_image(new_file);
    const LinearImage expected = read_linear_image(reference);
    try {
      outcome.compare = compare_images(fresh, expected, c.thresholds);
      write_diff_image(ctx.work / (stem + ".diff.png"), fresh, expected, c.diff_scale);
      outcome.diff_image = stem + ".diff.png";
    } catch (const InputError& e) {
      outcome.status = OutcomeStatus::fail;
      outcome.message = reference.string() + ": " + e.what();
    }
    if (outcome.compare && c.statistical) {
      const BlockStats reference_stats = read_block_stats(blocks);
      try {
        outcome.statistical = block_test(reference_stats, *fresh_stats, c.statistical->alpha, c.statistical->sigma_floor);
        std::ostringstream text;
        text.precision(3);
        const BlockTestResult& t = *outcome.statistical;
        text << "max |z| " << t.max_abs_z << " (threshold " << t.z_threshold << ", block " << t.worst_block_x << ","
             << t.worst_block_y << " channel " << "RGB"[t.worst_channel] << "), " << t.tests_over << " of " << t.tests
             << " block tests over";
        outcome.status = t.failed ? OutcomeStatus::fail : OutcomeStatus::pass;
        outcome.message = text.str();
      } catch (const InputError& e) {
        outcome.status = OutcomeStatus::fail;
        outcome.message = blocks.string() + ": " + e.what();
      }
    } else if (outcome.compare) {
      const CompareResult& r = *outcome.compare;
      outcome.status = r.verdict == CompareVerdict::fail   ? OutcomeStatus::fail
                       : r.verdict == CompareVerdict::warn ? OutcomeStatus::warn
                                                           : OutcomeStatus::pass;
      outcome.message = r.reason;
    }
    needs_update = outcome.status == OutcomeStatus::fail;
    reason = "failed: " + outcome.message;
  }

  if (needs_update && ctx.options.update) {
    const RenderedFrame* written = &frame;
    RenderedFrame rerendered;
    if (c.statistical && c.statistical->reference_seed && *c.statistical->reference_seed != frame.seed) {
      rerendered = session.render(frame.frame, *c.statistical->reference_seed);
      written = &rerendered;
    }
    const bool existed = fs::exists(reference);
    write_frame(reference, written->image, c.shot.output, metadata);
    record_write(ctx, reference, existed, reason);
    if (c.statistical) {
      const bool blocks_existed = fs::exists(blocks);
      write_block_stats(blocks, block_stats(written->batches, c.statistical->block, written->seed));
      record_write(ctx, blocks, blocks_existed, reason);
    }
    outcome.status = existed ? OutcomeStatus::updated : OutcomeStatus::created;
    outcome.message = "wrote " + reference.string() + " (" + reason + ")";
  }
  outcome.seconds = seconds_since(start);
  return outcome;
}

Outcome check_case_poses(CaseContext& ctx, const Shot& shot) {
  const RegressCase& c = ctx.c;
  const auto start = Clock::now();
  Outcome outcome;
  outcome.case_name = c.name;
  outcome.frame = -1;
  const PoseGolden& golden = *c.poses;
  std::string reason;
  if (!fs::exists(golden.file)) {
    outcome.status = OutcomeStatus::missing;
    outcome.message = "no pose golden " + golden.file.string() + "; run with --update to create it";
    reason = "missing";
  } else {
    outcome.poses = check_poses(shot, golden);
    outcome.status = outcome.poses->failed ? OutcomeStatus::fail : OutcomeStatus::pass;
    outcome.message = outcome.poses->reason;
    reason = "failed: " + outcome.message;
  }
  if (outcome.failed() && ctx.options.update) {
    const bool existed = fs::exists(golden.file);
    write_file_atomically(golden.file, pose_golden_text(shot));
    record_write(ctx, golden.file, existed, reason);
    outcome.status = existed ? OutcomeStatus::updated : OutcomeStatus::created;
    outcome.message = "wrote " + golden.file.string() + " (" + reason + ")";
  }
  outcome.seconds = seconds_since(start);
  return outcome;
}

}  // namespace

RegressRun run_regress(const Manifest& manifest, const RegressOptions& options, std::ostream& log) {
  const auto start = Clock::now();
  const std::string manifest_name = manifest.file.string();

  // Validate every selected case before rendering anything.
  for (const std::string& name : options.cases)
    if (std::none_of(manifest.cases.begin(), manifest.cases.end(), [&](const RegressCase& c) { return c.name == name; }))
      throw InputError(located_message(manifest_name, "", "no case named '" + name + "'"));
  struct Prepared {
    const RegressCase* c;
    std::optional<ShotPlan> plan;
    std::unique_ptr<Shot> pose_shot;
  };
  std::vector<Prepared> cases;
  for (std::size_t i = 0; i < manifest.cases.size(); ++i) {
    const RegressCase& c = manifest.cases[i];
    if (!options.cases.empty() && std::find(options.cases.begin(), options.cases.end(), c.name) == options.cases.end()) continue;
    const std::string item = "cases[" + std::to_string(i) + "]";
    require_file(c.shot.path_file, manifest_name, item + ".path");
    if (c.renders()) require_file(c.shot.scene_file, manifest_name, item + ".scene");
    Prepared p{&c, ShotPlan(c.shot), nullptr};
    if (c.poses) p.pose_shot = std::make_unique<Shot>(p.plan->path(), c.poses->fps);
    cases.push_back(std::move(p));
  }

  WorkFolder work;
  if (options.report_dir.empty()) {
    work.root = fs::temp_directory_path() / ("camanim-regress-" + std::to_string(::getpid()));
    work.temporary = true;
  } else {
    work.root = options.report_dir;
  }
  std::error_code error;
  fs::create_directories(work.root, error);
  if (error) throw OutputError(located_message(work.root.string(), "", "cannot create folder: " + error.message()));

  RegressRun run;
  SceneLibrary library(options.log_is_terminal);
  int rendering_case = 0;
  const auto rendering_cases = std::count_if(cases.begin(), cases.end(), [](const Prepared& p) { return p.c->renders(); });
  for (Prepared& p : cases) {
    const RegressCase& c = *p.c;
    CaseContext ctx{c, options, work.root, run};
    const auto case_start = Clock::now();
    if (c.poses) run.outcomes.push_back(check_case_poses(ctx, *p.pose_shot));
    if (!c.renders()) continue;
    for (const std::string& warning : p.plan->path().warnings) log << "camanim: warning: " << warning << '\n';
    const ShotSession session(std::move(*p.plan), library, log);
    ComparisonSink comparison(ctx);
    FrameSink* const sinks[] = {&comparison};
    const std::vector<int>& frames = session.plan().frames();
    log << "regress: case " << ++rendering_case << "/" << rendering_cases << " " << c.name << ": " << frames.size()
        << (frames.size() == 1 ? " frame" : " frames") << '\n' << std::flush;
    if (options.verbose) log << "regress: " << c.name << ": settings " << session.settings_text() << '\n';
    ProgressReporter progress(static_cast<int>(frames.size()), log, options.log_is_terminal, {}, options.verbose);
    render_sequence(session, frames, sinks, options.log_is_terminal || options.verbose ? &progress : nullptr, log);
    progress.clear_line();
    log << "regress: " << c.name << ": " << count_of(frames.size(), "frame") << " in "
        << format_double(std::round(seconds_since(case_start) * 100) / 100) << " s\n";
  }
  run.scenes_loaded = library.scenes_loaded();
  run.bvh_builds = library.builds();
  run.seconds = seconds_since(start);
  return run;
}

}  // namespace camanim
