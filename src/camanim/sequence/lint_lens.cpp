#include "camanim/sequence/lint_lens.hpp"

#include <cstdio>
#include <functional>

#include "camanim/base/text.hpp"

namespace camanim {

namespace {

std::string seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", t);
  return buffer;
}

// One finding per run of frames where `bad` holds.
void report_runs(const Shot& shot, const std::string& item, const std::function<bool(const PathSample&)>& bad,
                 const std::string& problem, std::vector<LintFinding>& findings) {
  int first = -1;
  for (int frame = 0; frame <= shot.frame_count(); ++frame) {
    const bool here = frame < shot.frame_count() && bad(shot.sample(frame));
    if (here && first < 0) first = frame;
    if (here || first < 0) continue;
    findings.push_back({item, problem + " in frames " + std::to_string(first) + "-" + std::to_string(frame - 1) + " (t = " +
                                  seconds(shot.frame_time(first)) + " to " + seconds(shot.frame_time(frame - 1)) + " s)"});
    first = -1;
  }
}

}  // namespace

void check_lens(const CameraPath& path, const Shot& shot, std::vector<LintFinding>& findings) {
  if (path.focus == FocusMode::look_at) {
    const LensTrack lens(path);
    report_runs(
        shot, "focus",
        [&](const PathSample& sample) { return lens.target_depth(shot.clock().track_time(sample.time - shot.track().begin_time()), sample.pose) <= 0.0; },
        "the focus plane (the look_at target's depth) lies behind the camera", findings);
  }
  report_runs(
      shot, "aperture", [](const PathSample& sample) { return sample.lens.aperture_radius < 0.0; },
      "the aperture radius is negative", findings);
}

}  // namespace camanim
