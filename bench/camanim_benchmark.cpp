// camanim_benchmark: how fast camanim loads, builds and renders fixed scenes, and
// how much memory it needs. Prints one "key value" figure per line (bench/README.md).
//
//   camanim_benchmark scenes     load, BVH, eyelight Mrays/s, preview and path s/frame, peak RSS
//   camanim_benchmark eyelight   eyelight Mrays/s of one scene and camera (compare_embree_viewer.sh)
//   camanim_benchmark big        a generated 10M-triangle scene: build, one preview frame, peak RSS
//   camanim_benchmark sequence   share of a sequence run spent outside render_frame()
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/camera/look_at.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "camanim/pipeline/render_job.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/sequence/shot.hpp"
#include "generated_scene.hpp"

namespace camanim::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Peak resident set of this process so far (getrusage: KiB on Linux), in MiB.
double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// Current resident set, in MiB (/proc/self/statm, second field in pages).
double current_rss_mib() {
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void print(const std::string& key, const std::string& value) {
  std::cout << "  " << std::left << std::setw(26) << key << value << '\n' << std::flush;
}

std::string fixed(double value, int digits = 3) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

struct Resolution {
  int width = 1280;
  int height = 720;
};

Resolution parse_resolution(const std::string& text) {
  Resolution r;
  char x = 0;
  std::istringstream stream(text);
  if (!(stream >> r.width >> x >> r.height) || x != 'x' || r.width < 1 || r.height < 1)
    throw InputError(located_message("", "--resolution", "expected WxH, got '" + text + "'"));
  return r;
}

// Best, median and mean of a set of timings.
struct Summary {
  double best = 0.0, median = 0.0, mean = 0.0;
};

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.best = values.front();
  s.median = values[values.size() / 2];
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  return s;
}

// How a camera is chosen: a frame of a path file, or a look-at pose.
struct CameraChoice {
  std::string path_file;  // when set, frame `frame` of this path
  int frame = 0;
  std::vector<double> position, look_at;  // 3 each, otherwise
  double vfov = 30.0;
};

FrameCamera make_camera(const CameraChoice& choice, const Resolution& resolution, std::string* description) {
  CameraPose pose;
  if (!choice.path_file.empty()) {
    const CameraPath path = load_path_file(choice.path_file);
    const Shot shot(path);
    pose = shot.sample(std::clamp(choice.frame, 0, shot.frame_count() - 1)).pose;
    if (description) *description = choice.path_file + " frame " + std::to_string(choice.frame);
  } else {
    const glm::dvec3 position(choice.position.at(0), choice.position.at(1), choice.position.at(2));
    const glm::dvec3 target(choice.look_at.at(0), choice.look_at.at(1), choice.look_at.at(2));
    pose.position = position;
    pose.rotation = look_at_rotation(position, target, {0.0, 1.0, 0.0}, 0.0);
    pose.vfov_degrees = choice.vfov;
    if (description) {
      std::ostringstream text;
      text << "position (" << position.x << "," << position.y << "," << position.z << ") look-at (" << target.x << ","
           << target.y << "," << target.z << ") vfov " << choice.vfov;
      *description = text.str();
    }
  }
  return make_frame_camera(pose, resolution.width, resolution.height);
}

RenderSettings settings_for(Integrator integrator, int spp, int max_bounces) {
  RenderSettings settings;
  settings.integrator = integrator;
  settings.spp = spp;
  settings.max_bounces = max_bounces;
  return settings;
}

struct FrameTimes {
  std::vector<double> seconds;  // render_frame() per timed frame
  std::uint64_t rays_per_frame = 0;
};

// `warmup` untimed frames, then `timed` frames; distinct frame numbers so the
// random streams differ as they would in a sequence.
FrameTimes time_frames(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int warmup,
                       int timed) {
  FrameTimes times;
  for (int i = 0; i < warmup + timed; ++i) {
    FrameStats stats;
    render_frame(scene, camera, settings, i, &stats);
    if (i < warmup) continue;
    times.seconds.push_back(stats.seconds);
    times.rays_per_frame = stats.rays;
  }
  return times;
}

struct Loaded {
  Scene scene;
  double load_seconds = 0.0;
};

Loaded load_scene(const std::string& file) {
  const auto start = Clock::now();
  Loaded loaded{load_gltf(file), 0.0};
  loaded.load_seconds = seconds_since(start);
  return loaded;
}

// The prepared scene and its build timings.
struct Prepared {
  std::unique_ptr<RenderScene> scene;
  double wall_seconds = 0.0;  // RenderScene: geometry layout, BVH, lights, environment
};

Prepared prepare(const Scene& scene, const RenderSettings& settings) {
  const auto start = Clock::now();
  Prepared prepared;
  prepared.scene = std::make_unique<RenderScene>(scene, settings.lighting);
  prepared.wall_seconds = seconds_since(start);
  return prepared;
}

void print_build(const Prepared& prepared) {
  const render::BuildStats& stats = prepared.scene->tracer().stats();
  print("triangles", std::to_string(stats.instanced_triangles) + " drawn, " + std::to_string(stats.triangles) +
                         " in BVHs, " + std::to_string(stats.instanced_meshes) + " instanced meshes");
  print("bvh_build_s", fixed(stats.seconds) + " (RayTracer::stats)");
  print("render_scene_wall_s", fixed(prepared.wall_seconds) + " (RenderScene: BVH + lights + environment)");
}

// ---------------------------------------------------------------- scenes

struct ScenesOptions {
  std::string resolution = "1280x720";
  int threads = 0;
  int warmup = 2;
  int frames = 5;
  int preview_frames = 2;
  int path_frames = 1;
  int path_spp = 16;
  int path_bounces = 4;
  std::string only = "all";  // default | engine | all
  std::string default_scene = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  std::string default_path = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  int default_frame = 0;
  std::string engine_scene = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
};

void bench_scene(const std::string& scene_file, const CameraChoice& choice, const ScenesOptions& o) {
  const Resolution resolution = parse_resolution(o.resolution);
  const ThreadLimit limit(o.threads);
  std::string camera_text;
  const FrameCamera camera = make_camera(choice, resolution, &camera_text);
  std::cout << "scene " << scene_file << "\n";
  print("camera", camera_text);
  print("resolution", std::to_string(resolution.width) + "x" + std::to_string(resolution.height));

  const Loaded loaded = load_scene(scene_file);
  print("load_s", fixed(loaded.load_seconds));
  const RenderSettings eyelight = settings_for(Integrator::eyelight, 1, 4);
  const Prepared prepared = prepare(loaded.scene, eyelight);
  print_build(prepared);

  const FrameTimes eye = time_frames(*prepared.scene, camera, eyelight, o.warmup, o.frames);
  const Summary eye_s = summarize(eye.seconds);
  const double mrays = static_cast<double>(eye.rays_per_frame) / 1e6;
  print("eyelight_mrays_per_s", "best " + fixed(mrays / eye_s.best, 2) + " median " + fixed(mrays / eye_s.median, 2) +
                                    " (" + std::to_string(o.warmup) + " warm-up, " + std::to_string(o.frames) +
                                    " timed frames, " + std::to_string(eye.rays_per_frame) + " rays/frame)");

  const RenderSettings preview = settings_for(Integrator::preview, 0, 4);
  const FrameTimes pre = time_frames(*prepared.scene, camera, preview, 1, o.preview_frames);
  const Summary pre_s = summarize(pre.seconds);
  print("preview_s_per_frame", "best " + fixed(pre_s.best) + " median " + fixed(pre_s.median) + " (spp " +
                                   std::to_string(preview.samples_per_pixel()) + ", " +
                                   fixed(static_cast<double>(pre.rays_per_frame) / 1e6 / pre_s.best, 2) + " Mrays/s)");

  const RenderSettings path = settings_for(Integrator::path, o.path_spp, o.path_bounces);
  const FrameTimes pt = time_frames(*prepared.scene, camera, path, 0, o.path_frames);
  const Summary pt_s = summarize(pt.seconds);
  print("path_s_per_frame", "best " + fixed(pt_s.best) + " (spp " + std::to_string(o.path_spp) + ", max bounces " +
                                std::to_string(o.path_bounces) + ", " + std::to_string(o.path_frames) + " frames, " +
                                fixed(static_cast<double>(pt.rays_per_frame) / 1e6 / pt_s.best, 2) + " Mrays/s)");
  print("peak_rss_mib", fixed(peak_rss_mib(), 1));
}

// Runs `work` in a child process so that each case's peak RSS is its own.
int run_isolated(const std::function<void()>& work) {
  std::cout.flush();
  const pid_t child = fork();
  if (child < 0) throw InternalError("fork failed");
  if (child == 0) {
    int code = 0;
    try {
      work();
    } catch (const std::exception& error) {
      std::cerr << "camanim_benchmark: " << error.what() << '\n';
      code = 2;
    }
    std::cout.flush();
    std::cerr.flush();
    _exit(code);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 3;
}

int run_scenes(const ScenesOptions& o) {
  int worst = 0;
  if (o.only == "all" || o.only == "default") {
    CameraChoice choice;
    choice.path_file = o.default_path;
    choice.frame = o.default_frame;
    worst = std::max(worst, run_isolated([&] { bench_scene(o.default_scene, choice, o); }));
  }
  if (o.only == "all" || o.only == "engine") {
    CameraChoice choice;
    choice.position = {700.0, 500.0, 700.0};
    choice.look_at = {0.0, -40.0, 0.0};
    choice.vfov = 30.0;
    worst = std::max(worst, run_isolated([&] { bench_scene(o.engine_scene, choice, o); }));
  }
  return worst;
}

// ---------------------------------------------------------------- eyelight

struct EyelightOptions {
  std::string scene;
  CameraChoice camera;
  std::string resolution = "1280x720";
  int threads = 0;
  int warmup = 4;
  int frames = 16;
};

int run_eyelight(EyelightOptions o) {
  const Resolution resolution = parse_resolution(o.resolution);
  const ThreadLimit limit(o.threads);
  if (o.camera.path_file.empty() && (o.camera.position.size() != 3 || o.camera.look_at.size() != 3))
    throw InputError("eyelight: give --path or both --position and --look-at");
  std::string camera_text;
  const FrameCamera camera = make_camera(o.camera, resolution, &camera_text);
  const Loaded loaded = load_scene(o.scene);
  const RenderSettings settings = settings_for(Integrator::eyelight, 1, 4);
  const Prepared prepared = prepare(loaded.scene, settings);
  const FrameTimes times = time_frames(*prepared.scene, camera, settings, o.warmup, o.frames);
  const Summary s = summarize(times.seconds);
  const double mrays = static_cast<double>(times.rays_per_frame) / 1e6;
  std::cout << "scene " << o.scene << "\n";
  print("camera", camera_text);
  print("bvh_build_s", fixed(prepared.scene->tracer().stats().seconds));
  print("eyelight_fps", "best " + fixed(1.0 / s.best, 2) + " mean " + fixed(1.0 / s.mean, 2));
  // One parseable line for scripts.
  std::cout << "EYELIGHT_MRAYS_PER_S best " << fixed(mrays / s.best, 3) << " mean " << fixed(mrays / s.mean, 3)
            << " rays_per_frame " << times.rays_per_frame << '\n';
  return 0;
}

// ---------------------------------------------------------------- big

struct BigOptions {
  std::size_t triangles = 10'000'000;
  std::string resolution = "1280x720";
  int threads = 0;
  int spp = 0;        // 0 = the preview integrator's default
  std::string image;  // when set, the frame is written here
};

int run_big(const BigOptions& o) {
  const Resolution resolution = parse_resolution(o.resolution);
  const ThreadLimit limit(o.threads);
  std::cout << "generated scene\n";
  const auto start = Clock::now();
  GeneratedSceneInfo info;
  const Scene scene = make_sphere_grid(o.triangles, &info);
  print("spheres", std::to_string(info.spheres) + " x " + std::to_string(info.triangles_per_sphere) + " triangles = " +
                       std::to_string(scene.unique_triangle_count()) + " unique triangles");
  print("generate_s", fixed(seconds_since(start)));
  print("rss_after_generate_mib", fixed(current_rss_mib(), 1));

  const RenderSettings settings = settings_for(Integrator::preview, o.spp, 4);
  const Prepared prepared = prepare(scene, settings);
  print_build(prepared);
  print("rss_after_build_mib", fixed(current_rss_mib(), 1));
  print("peak_rss_after_build_mib", fixed(peak_rss_mib(), 1));

  // Seen from above one corner of the grid, looking at its middle.
  const double mid = info.extent / 2.0;
  CameraChoice choice;
  choice.position = {-0.15 * info.extent, 0.35 * info.extent, -0.15 * info.extent};
  choice.look_at = {mid, 0.0, mid};
  choice.vfov = 45.0;
  const FrameCamera camera = make_camera(choice, resolution, nullptr);
  FrameStats stats;
  const FrameBuffer buffer = render_frame(*prepared.scene, camera, settings, 0, &stats);
  print("preview_s_per_frame", fixed(stats.seconds) + " (spp " + std::to_string(settings.samples_per_pixel()) + ", " +
                                   fixed(static_cast<double>(stats.rays) / 1e6 / stats.seconds, 2) + " Mrays/s)");
  const double peak = peak_rss_mib();
  print("peak_rss_mib", fixed(peak, 1) + " (target <= 8192: " + (peak <= 8192.0 ? "met" : "MISSED") + ")");
  if (!o.image.empty()) write_frame(o.image, buffer, OutputSettings{}, FrameMetadata{});
  return 0;
}

// ---------------------------------------------------------------- sequence

struct SequenceOptions {
  std::string scene = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  std::string path = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  std::string resolution = "320x180";
  std::string integrator = "preview";
  std::string format = "png";
  int spp = 0;
  int frames = 300;
  int threads = 0;
  int rounds = 1;
  bool fast_encode = false;
  std::string output_dir = "/tmp/camanim-bench-sequence";
};

// A copy of `path` with its fps raised so that the shot has at least `frames` frames.
std::filesystem::path stretched_path(const std::string& path, int frames, const std::filesystem::path& directory) {
  const CameraPath parsed = load_path_file(path);
  const Shot shot(parsed);
  std::ifstream in(path);
  nlohmann::json json = nlohmann::json::parse(in);
  if (shot.frame_count() < frames) {
    const double duration = std::max(static_cast<double>(shot.frame_count() - 1) / shot.fps(), 1e-9);
    json["fps"] = std::ceil(static_cast<double>(frames) / duration);
  }
  const std::filesystem::path out = directory / "sequence_path.json";
  std::ofstream(out) << json.dump(2) << '\n';
  return out;
}

// CPU time (user + system) of this process so far, seconds.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

struct KernelPass {
  double wall = 0.0, cpu = 0.0, render = 0.0;  // render: summed FrameStats::seconds
};

// The frames through ShotSession::render into one reused frame and nothing
// else: what render_frame alone costs, the reference of the share below.
KernelPass time_kernel(const ShotSession& session) {
  KernelPass pass;
  RenderedFrame frame;
  const double cpu = cpu_seconds();
  const auto start = Clock::now();
  for (const int number : session.plan().frames()) {
    session.render(number, frame);
    pass.render += frame.stats.seconds;
  }
  pass.wall = seconds_since(start);
  pass.cpu = cpu_seconds() - cpu;
  return pass;
}

int run_sequence(const SequenceOptions& o) {
  const Resolution resolution = parse_resolution(o.resolution);
  std::filesystem::create_directories(o.output_dir);
  RenderJob job;
  job.shot.scene_file = o.scene;
  job.shot.path_file = stretched_path(o.path, o.frames, o.output_dir);
  job.output.pattern = (std::filesystem::path(o.output_dir) / ("frame_####." + o.format)).string();
  job.shot.frames = "0-" + std::to_string(o.frames - 1);
  job.shot.width = resolution.width;
  job.shot.height = resolution.height;
  const std::optional<Integrator> integrator = parse_integrator(o.integrator);
  if (!integrator) throw InputError(located_message("", "--integrator", "unknown integrator '" + o.integrator + "'"));
  job.shot.settings.integrator = *integrator;
  job.shot.settings.spp = o.spp;
  job.shot.threads = o.threads;
  job.output.overwrite = true;
  job.shot.output.fast_encode = o.fast_encode;

  std::cout << "sequence " << o.scene << " (" << o.integrator << ", " << o.resolution << ", " << o.frames << " frames, "
            << o.format << ", " << o.rounds << " rounds)\n";
  std::ostringstream quiet;  // progress lines are not wanted here
  SceneLibrary library;
  const ShotSession session(ShotPlan(job.shot), library, quiet);
  time_kernel(session);  // warm-up: BSDF tables, caches, page faults of the first buffers
  std::vector<double> shares_in_run, shares_vs_kernel, job_mrays, kernel_mrays;
  RenderReport last;
  for (int round = 1; round <= o.rounds; ++round) {
    // Interleaved: the kernel alone, then the whole render job over the same frames.
    const KernelPass kernel = time_kernel(session);
    const double cpu = cpu_seconds();
    const RenderReport report = run_render_job(job, quiet, false, std::cout);
    const double job_cpu = cpu_seconds() - cpu;
    const double job_wall = report.total_seconds - report.load_seconds - report.build_seconds;
    const double n = std::max(1, report.frames_rendered);
    shares_in_run.push_back(100.0 * (job_wall / report.render_seconds - 1.0));
    shares_vs_kernel.push_back(100.0 * (job_wall / kernel.wall - 1.0));
    job_mrays.push_back(static_cast<double>(report.rays) / job_wall / 1e6);
    kernel_mrays.push_back(static_cast<double>(report.rays) / kernel.wall / 1e6);
    std::cout << "  round " << round << ": kernel alone " << fixed(1000.0 * kernel.wall / n, 2) << " ms/frame wall, "
              << fixed(1000.0 * kernel.cpu / n, 2) << " ms CPU;  render job " << fixed(1000.0 * job_wall / n, 2)
              << " ms/frame wall (render_frame " << fixed(1000.0 * report.render_seconds / n, 2) << "), "
              << fixed(1000.0 * job_cpu / n, 2) << " ms CPU;  outside render_frame "
              << fixed(shares_in_run.back(), 1) << "% in the run, " << fixed(shares_vs_kernel.back(), 1)
              << "% against the kernel alone\n";
    last = report;
  }
  const double n = std::max(1, last.frames_rendered);
  const Summary in_run = summarize(shares_in_run), vs_kernel = summarize(shares_vs_kernel);
  print("frames_rendered", std::to_string(last.frames_rendered));
  print("load_s", fixed(last.load_seconds) + " (one-off, excluded)");
  print("build_s", fixed(last.build_seconds) + " (one-off, excluded)");
  print("write_s", fixed(last.write_seconds) + " (" + fixed(1000.0 * last.write_seconds / n, 2) +
                       " ms per frame on the writer thread, overlapping rendering)");
  print("rays_per_frame", fixed(static_cast<double>(last.rays) / n, 0));
  print("outside_render_percent", fixed(in_run.median, 2) + " median over rounds (best " + fixed(in_run.best, 2) +
                                      "): job wall without load and build / summed render_frame - 1; target < 5: " +
                                      (in_run.median < 5.0 ? "met" : "MISSED"));
  print("outside_kernel_percent", fixed(vs_kernel.median, 2) + " median over rounds (best " + fixed(vs_kernel.best, 2) +
                                      "): job wall without load and build / wall of render_frame alone - 1");
  print("peak_rss_mib", fixed(peak_rss_mib(), 1));
  // For scripts: median shares (percent), then the best Mrays/s of the job and of the kernel alone.
  std::cout << "SEQUENCE_SHARE " << fixed(in_run.median, 2) << " " << fixed(vs_kernel.median, 2) << " "
            << fixed(*std::max_element(job_mrays.begin(), job_mrays.end()), 2) << " "
            << fixed(*std::max_element(kernel_mrays.begin(), kernel_mrays.end()), 2) << '\n';
  return 0;
}

}  // namespace

}  // namespace camanim::bench

int main(int argc, char** argv) {
  using namespace camanim::bench;
  CLI::App app{"camanim_benchmark: rendering speed and memory of camanim on fixed scenes (bench/README.md)"};
  app.require_subcommand(1);

  ScenesOptions scenes;
  CLI::App* scenes_cmd = app.add_subcommand("scenes", "default scene and 2CylinderEngine: load, BVH, eyelight, preview, path, peak RSS");
  scenes_cmd->add_option("--resolution", scenes.resolution, "WxH")->capture_default_str();
  scenes_cmd->add_option("--threads", scenes.threads, "worker threads (0 = all cores)")->capture_default_str();
  scenes_cmd->add_option("--warmup", scenes.warmup, "untimed eyelight frames")->capture_default_str();
  scenes_cmd->add_option("--frames", scenes.frames, "timed eyelight frames")->capture_default_str();
  scenes_cmd->add_option("--preview-frames", scenes.preview_frames, "timed preview frames")->capture_default_str();
  scenes_cmd->add_option("--path-frames", scenes.path_frames, "timed path-traced frames")->capture_default_str();
  scenes_cmd->add_option("--path-spp", scenes.path_spp, "path tracer samples per pixel")->capture_default_str();
  scenes_cmd->add_option("--path-bounces", scenes.path_bounces, "path tracer max bounces")->capture_default_str();
  scenes_cmd->add_option("--only", scenes.only, "default|engine|all")->capture_default_str();
  scenes_cmd->add_option("--default-scene", scenes.default_scene)->capture_default_str();
  scenes_cmd->add_option("--default-path", scenes.default_path)->capture_default_str();
  scenes_cmd->add_option("--default-frame", scenes.default_frame, "frame of --default-path")->capture_default_str();
  scenes_cmd->add_option("--engine-scene", scenes.engine_scene)->capture_default_str();

  EyelightOptions eyelight;
  CLI::App* eyelight_cmd = app.add_subcommand("eyelight", "eyelight Mrays/s of one scene and camera");
  eyelight_cmd->add_option("scene", eyelight.scene, "glTF file")->required();
  eyelight_cmd->add_option("--path", eyelight.camera.path_file, "camera from this path file ...");
  eyelight_cmd->add_option("--frame", eyelight.camera.frame, "... at this frame")->capture_default_str();
  eyelight_cmd->add_option("--position", eyelight.camera.position, "camera position x y z")->expected(3);
  eyelight_cmd->add_option("--look-at", eyelight.camera.look_at, "look-at target x y z (+Y up)")->expected(3);
  eyelight_cmd->add_option("--vfov", eyelight.camera.vfov, "vertical field of view, degrees")->capture_default_str();
  eyelight_cmd->add_option("--resolution", eyelight.resolution, "WxH")->capture_default_str();
  eyelight_cmd->add_option("--threads", eyelight.threads, "worker threads (0 = all cores)")->capture_default_str();
  eyelight_cmd->add_option("--warmup", eyelight.warmup, "untimed frames")->capture_default_str();
  eyelight_cmd->add_option("--frames", eyelight.frames, "timed frames")->capture_default_str();

  BigOptions big;
  CLI::App* big_cmd = app.add_subcommand("big", "generated scene of unique triangles: BVH, one preview frame, peak RSS");
  big_cmd->add_option("--triangles", big.triangles, "at least this many triangles")->capture_default_str();
  big_cmd->add_option("--resolution", big.resolution, "WxH")->capture_default_str();
  big_cmd->add_option("--threads", big.threads, "worker threads (0 = all cores)")->capture_default_str();
  big_cmd->add_option("--spp", big.spp, "preview samples per pixel (0 = its default)")->capture_default_str();
  big_cmd->add_option("--image", big.image, "also write the frame to this file (png, exr, ...)");

  SequenceOptions sequence;
  CLI::App* sequence_cmd = app.add_subcommand("sequence", "share of a sequence run spent outside render_frame()");
  sequence_cmd->add_option("--scene", sequence.scene)->capture_default_str();
  sequence_cmd->add_option("--path", sequence.path, "its fps is raised until the shot has --frames frames")
      ->capture_default_str();
  sequence_cmd->add_option("--frames", sequence.frames)->capture_default_str();
  sequence_cmd->add_option("--resolution", sequence.resolution, "WxH")->capture_default_str();
  sequence_cmd->add_option("--integrator", sequence.integrator)->capture_default_str();
  sequence_cmd->add_option("--spp", sequence.spp, "0 = the integrator's default")->capture_default_str();
  sequence_cmd->add_option("--threads", sequence.threads, "worker threads (0 = all cores)")->capture_default_str();
  sequence_cmd->add_option("--format", sequence.format, "png, exr, jpg or tif")->capture_default_str();
  sequence_cmd->add_option("--rounds", sequence.rounds, "kernel-alone and render-job passes, interleaved")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sequence_cmd->add_flag("--fast-encode", sequence.fast_encode, "PNG without row filters (render --fast-encode)");
  sequence_cmd->add_option("--output-dir", sequence.output_dir, "frames are written (and overwritten) here")
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    if (scenes_cmd->parsed()) return run_scenes(scenes);
    if (eyelight_cmd->parsed()) return run_eyelight(eyelight);
    if (big_cmd->parsed()) return run_big(big);
    if (sequence_cmd->parsed()) return run_sequence(sequence);
  } catch (const camanim::InputError& error) {
    std::cerr << "camanim_benchmark: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "camanim_benchmark: " << error.what() << '\n';
    return 3;
  }
  return 0;
}
