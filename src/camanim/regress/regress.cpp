// The regression run: load -> build each scene's BVH once -> for each case and
// frame: pose -> camera -> render -> write the new frame -> compare -> (update).
#include "camanim/regress/regress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/hash.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/float_image.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/regress/text_file.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "camanim/sequence/render_job.hpp"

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

std::string frame_stem(int frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
  return "frame_" + digits;
}

// The settings that shape a RenderScene (lights, environment), besides the scene itself.
std::string render_scene_key(const RegressCase& c) {
  const RenderSettings& s = c.settings;
  std::ostringstream key;
  key << c.scene.string() << '|' << c.scene_index << '|' << static_cast<int>(s.environment.kind) << '|'
      << s.environment.map.string() << '|' << format_double(s.environment.color.x) << ',' << format_double(s.environment.color.y)
      << ',' << format_double(s.environment.color.z) << '|' << format_double(s.environment.intensity) << '|'
      << format_double(s.environment.rotation_degrees) << '|' << s.default_sun << '|' << format_double(s.sun_direction.x)
      << ',' << format_double(s.sun_direction.y) << ',' << format_double(s.sun_direction.z) << '|'
      << format_double(s.sun_illuminance) << '|' << s.transparent_background;
  return key.str();
}

// Scenes and their BVHs, loaded once and shared by every case that can use them.
class SceneCache {
 public:
  explicit SceneCache(std::ostream& log) : log_(log) {}

  const RenderScene& get(const RegressCase& c, const RenderSettings& settings, RegressRun& run) {
    const std::string key = render_scene_key(c);
    if (auto found = render_scenes_.find(key); found != render_scenes_.end()) return *found->second;
    const std::string scene_key = c.scene.string() + "|" + std::to_string(c.scene_index);
    auto scene = scenes_.find(scene_key);
    if (scene == scenes_.end()) {
      GltfLoadOptions options;
      options.scene_index = c.scene_index;
      auto loaded = std::make_unique<Scene>(load_gltf(c.scene, options));
      for (const std::string& warning : loaded->warnings) log_ << "camanim: warning: " << warning << '\n';
      scene = scenes_.emplace(scene_key, std::move(loaded)).first;
      ++run.scenes_loaded;
    }
    FloatImage environment_map;
    if (settings.environment.kind == EnvironmentKind::map) environment_map = read_float_image(settings.environment.map);
    auto built = std::make_unique<RenderScene>(*scene->second, settings, std::move(environment_map));
    ++run.bvh_builds;
    return *render_scenes_.emplace(key, std::move(built)).first->second;
  }

 private:
  std::ostream& log_;
  std::map<std::string, std::unique_ptr<Scene>> scenes_;
  std::map<std::string, std::unique_ptr<RenderScene>> render_scenes_;
};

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

RenderJob job_for(const RegressCase& c) {
  RenderJob job;
  job.scene_file = c.scene;
  job.path_file = c.path;
  job.settings = c.settings;
  job.output = c.output;
  job.scene_index = c.scene_index;
  job.threads = c.threads;
  return job;
}

std::vector<FrameBuffer> render_batches(const RenderScene& scene, const FrameCamera& camera, RenderSettings settings,
                                        int frame, const StatisticalSettings& statistical, std::uint64_t seed) {
  settings.spp = std::max(1, settings.samples_per_pixel() / statistical.batches);
  std::vector<FrameBuffer> batches;
  for (int k = 0; k < statistical.batches; ++k) {
    settings.seed = batch_seed(seed, k);
    batches.push_back(render_frame(scene, camera, settings, frame));
  }
  return batches;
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

// Compares one rendered frame with its reference and, under --update, rewrites it.
Outcome check_frame(CaseContext& ctx, const RenderScene& scene, const CameraPath& path, const PathSample& sample,
                    const RenderSettings& settings, const std::string& settings_text, const Hasher& inputs) {
  const RegressCase& c = ctx.c;
  const auto start = Clock::now();
  Outcome outcome;
  outcome.case_name = c.name;
  outcome.frame = sample.frame;
  const FrameCamera camera = shot_frame_camera(path, sample, settings.width, settings.height);
  Hasher fingerprint = inputs;
  fingerprint.add(std::to_string(sample.frame));
  const FrameMetadata metadata = shot_frame_metadata(sample, fingerprint.hex(), settings_text);

  FrameBuffer buffer;
  std::optional<BlockStats> fresh_stats;
  if (c.statistical) {
    const auto batches = render_batches(scene, camera, settings, sample.frame, *c.statistical, settings.seed);
    fresh_stats = block_stats(batches, c.statistical->block, settings.seed);
    buffer = mean_of_batches(batches);
  } else {
    buffer = render_frame(scene, camera, settings, sample.frame);
  }

  const std::string stem = c.name + "/" + frame_stem(sample.frame);
  const fs::path new_file = ctx.work / (stem + ".new.png");
  write_frame(new_file, buffer, c.output, metadata);
  outcome.new_image = stem + ".new.png";

  const fs::path reference = reference_frame_path(c, sample.frame);
  const fs::path blocks = reference_blocks_path(c, sample.frame);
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
    FrameBuffer reference_buffer = buffer;
    std::optional<BlockStats> reference_stats = fresh_stats;
    if (c.statistical && c.statistical->reference_seed && *c.statistical->reference_seed != settings.seed) {
      const auto batches = render_batches(scene, camera, settings, sample.frame, *c.statistical, *c.statistical->reference_seed);
      reference_stats = block_stats(batches, c.statistical->block, *c.statistical->reference_seed);
      reference_buffer = mean_of_batches(batches);
    }
    const bool existed = fs::exists(reference);
    write_frame(reference, reference_buffer, c.output, metadata);
    record_write(ctx, reference, existed, reason);
    if (reference_stats) {
      const bool blocks_existed = fs::exists(blocks);
      write_block_stats(blocks, *reference_stats);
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
    write_text_file(golden.file, pose_golden_text(shot));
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
  std::vector<const RegressCase*> cases;
  for (const std::string& name : options.cases)
    if (std::none_of(manifest.cases.begin(), manifest.cases.end(), [&](const RegressCase& c) { return c.name == name; }))
      throw InputError(located_message(manifest_name, "", "no case named '" + name + "'"));
  struct Prepared {
    std::unique_ptr<CameraPath> path;
    std::unique_ptr<Shot> shot;
    std::unique_ptr<Shot> pose_shot;
    std::vector<int> frames;
  };
  std::vector<Prepared> prepared;
  for (std::size_t i = 0; i < manifest.cases.size(); ++i) {
    const RegressCase& c = manifest.cases[i];
    if (!options.cases.empty() && std::find(options.cases.begin(), options.cases.end(), c.name) == options.cases.end()) continue;
    const std::string item = "cases[" + std::to_string(i) + "]";
    require_file(c.path, manifest_name, item + ".path");
    if (c.renders()) require_file(c.scene, manifest_name, item + ".scene");
    Prepared p;
    p.path = std::make_unique<CameraPath>(load_path_file(c.path));
    p.shot = std::make_unique<Shot>(*p.path);
    if (c.poses) p.pose_shot = std::make_unique<Shot>(*p.path, c.poses->fps);
    if (c.renders()) {
      try {
        p.frames = parse_frame_list(c.frames, p.shot->frame_count());
      } catch (const InputError& e) {
        throw InputError(located_message(manifest_name, item + ".frames", e.what()));
      }
    }
    cases.push_back(&c);
    prepared.push_back(std::move(p));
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
  SceneCache cache(log);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const RegressCase& c = *cases[i];
    const Prepared& p = prepared[i];
    CaseContext ctx{c, options, work.root, run};
    const auto case_start = Clock::now();
    if (c.poses) run.outcomes.push_back(check_case_poses(ctx, *p.pose_shot));
    if (!c.renders()) continue;
    for (const std::string& warning : p.path->warnings) log << "camanim: warning: " << warning << '\n';
    RenderSettings settings = c.settings;
    settings.width = c.width.value_or(p.path->width);
    settings.height = c.height.value_or(p.path->height);
    settings.transparent_background = false;
    const ThreadLimit thread_limit(c.threads);
    const RenderScene& scene = cache.get(c, settings, run);
    const std::string settings_text = describe_settings(job_for(c), settings.width, settings.height) +
                                      (c.statistical ? " statistical_batches=" + std::to_string(c.statistical->batches) : "");
    Hasher inputs;
    inputs.add_file(c.scene);
    inputs.add_file(c.path);
    inputs.add(settings_text);
    for (int frame : p.frames)
      run.outcomes.push_back(check_frame(ctx, scene, *p.path, p.shot->sample(frame), settings, settings_text, inputs));
    log << "regress: " << c.name << ": " << p.frames.size() << " frames in " << format_double(std::round(seconds_since(case_start) * 100) / 100)
        << " s\n";
  }
  run.seconds = seconds_since(start);
  return run;
}

}  // namespace camanim
