#include "camanim/denoise/denoise_job.hpp"

#include <chrono>
#include <climits>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include <tbb/global_control.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/hash.hpp"
#include "camanim/base/text.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {

namespace fs = std::filesystem;
using denoise::FeatureFrame;

namespace {

struct LoadedFrame {
  denoise::StoredFrame stored;
  FeatureFrame features;
  std::optional<denoise::SplitFrame> split;  // with the diffuse / specular AOVs

  denoise::DenoiseInput input() const { return {&features, split ? &*split : nullptr}; }
};

std::shared_ptr<const LoadedFrame> load_frame(const fs::path& file, float firefly_sigma) {
  auto loaded = std::make_shared<LoadedFrame>();
  loaded->stored = denoise::read_stored_frame(file);
  const FrameBuffer& buffer = loaded->stored.buffer;
  loaded->features = denoise::make_feature_frame(
      buffer, denoise::camera_from_metadata(loaded->stored.metadata, buffer.width, buffer.height),
      loaded->stored.transparent, file.string());
  if (denoise::has_split_aovs(buffer)) loaded->split = denoise::make_split_frame(loaded->features, buffer, firefly_sigma);
  denoise::clamp_fireflies(loaded->features, firefly_sigma);
  return loaded;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

}  // namespace

std::vector<int> find_sequence_frames(const std::string& pattern) {
  validate_frame_pattern(pattern);
  const fs::path probe = frame_output_path(pattern, 0);
  const fs::path folder = probe.parent_path().empty() ? fs::path(".") : probe.parent_path();
  std::set<int> frames;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    // Every run of digits in the name is a candidate frame number.
    for (std::size_t i = 0; i < name.size();) {
      if (name[i] < '0' || name[i] > '9') {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
      if (end - i <= 9) {
        const int frame = std::stoi(name.substr(i, end - i));
        if (frame_output_path(pattern, frame).filename() == entry.path().filename()) frames.insert(frame);
      }
      i = end;
    }
  }
  return {frames.begin(), frames.end()};
}

DenoiseReport run_denoise_job(const DenoiseJob& job, std::ostream& log, bool log_is_terminal) {
  validate_frame_pattern(job.input_pattern);
  validate_frame_pattern(job.output_pattern);
  const int radius = job.settings.temporal.radius;
  if (radius < 0 || radius > 16) throw InputError(located_message("", "--temporal", "must be 0 to 16 frames"));
  std::vector<int> frames = job.frames.empty() ? find_sequence_frames(job.input_pattern)
                                               : parse_frame_list(job.frames, INT_MAX, "--frames");
  if (frames.empty())
    throw InputError(located_message(job.input_pattern, "", "no frames match the pattern"));
  const auto input_of = [&](int frame) { return frame_output_path(job.input_pattern, frame); };
  const auto output_of = [&](int frame) { return frame_output_path(job.output_pattern, frame); };
  validate_output_settings(output_of(frames.front()), job.output);
  for (const int frame : frames) {
    const fs::path input = input_of(frame), output = output_of(frame);
    if (!fs::is_regular_file(input)) throw InputError(located_message(input.string(), "", "no such frame file"));
    if (frame_format(input) != FrameFormat::exr)
      throw InputError(located_message(input.string(), "", "denoise reads EXR frames with AOVs (render --aov denoise -o ....exr)"));
    for (const int other : frames)
      if (same_file(output, input_of(other)))
        throw InputError(located_message(output.string(), "-o", "would overwrite an input frame"));
    if (!job.overwrite && fs::exists(output))
      throw InputError(located_message(output.string(), "", "exists; pass --overwrite to replace it"));
  }

  std::unique_ptr<tbb::global_control> threads;
  if (job.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(job.threads));
  // Frames without the split AOVs are filtered with à-trous whatever --filter says; their header says so.
  denoise::DenoiseSettings atrous_settings = job.settings;
  atrous_settings.filter = denoise::SpatialFilter::atrous;
  const std::string split_text = denoise::describe_denoise_settings(job.settings);
  const std::string atrous_text = denoise::describe_denoise_settings(atrous_settings);
  std::map<int, std::shared_ptr<const LoadedFrame>> window;  // frame -> loaded, at most 2 radius + 1
  DenoiseReport report;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t index = 0; index < frames.size(); ++index) {
    const int frame = frames[index];
    std::erase_if(window, [&](const auto& entry) { return entry.first < frame - radius || entry.first > frame + radius; });
    std::vector<denoise::DenoiseInput> neighbours;
    for (int other = frame - radius; other <= frame + radius; ++other) {
      if (other < 0 || (other != frame && !fs::is_regular_file(input_of(other)))) continue;
      auto& slot = window[other];
      if (!slot) slot = load_frame(input_of(other), job.settings.firefly_sigma);
    }
    const LoadedFrame& centre = *window.at(frame);
    for (const auto& [other, loaded] : window) {
      if (other == frame) continue;
      if (loaded->stored.buffer.width != centre.stored.buffer.width || loaded->stored.buffer.height != centre.stored.buffer.height)
        throw InputError(located_message(input_of(other).string(), "", "differs in size from " + input_of(frame).string()));
      neighbours.push_back(loaded->input());
    }
    const denoise::DenoisedFrame denoised = denoise::denoise_input(centre.input(), centre.stored.buffer, neighbours, job.settings);
    const std::string& settings_text = denoised.split ? split_text : atrous_text;
    FrameMetadata metadata = centre.stored.metadata;
    Hasher hasher;
    hasher.add(metadata.fingerprint);
    hasher.add(settings_text);
    metadata.fingerprint = hasher.hex();
    metadata.settings = KeyValueText().append(metadata.settings).append(settings_text).str();
    OutputSettings output = job.output;
    output.write_alpha = output.write_alpha && centre.stored.transparent;
    const WriteReport written = write_frame(output_of(frame), denoised.buffer, output, metadata);
    report.written.insert(report.written.end(), written.files.begin(), written.files.end());
    report.mean_frames_reused += denoised.mean_frames_reused / static_cast<double>(frames.size());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "denoised " << index + 1 << "/" << frames.size() << " (frame "
         << frame << ", " << neighbours.size() << " neighbours, " << denoised.mean_frames_reused << " reused per pixel; "
         << (denoised.split ? std::string(to_string(job.settings.filter)) + " on diffuse + specular"
                            : std::string("atrous on the colour"))
         << ")  elapsed " << elapsed << " s";
    log << (log_is_terminal ? "\r" : "") << line.str() << (log_is_terminal && index + 1 < frames.size() ? "" : "\n")
        << std::flush;
  }
  return report;
}

}  // namespace camanim
