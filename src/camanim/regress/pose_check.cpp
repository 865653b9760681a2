#include "camanim/regress/pose_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/sequence/sample_export.hpp"

namespace camanim {
using Json = nlohmann::json;

namespace {

std::string format_short(double value) {
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

}  // namespace

std::string pose_golden_text(const Shot& shot) {
  std::ostringstream text;
  write_samples(shot, SampleFormat::jsonl, text);
  return text.str();
}

PoseCheckResult check_poses(const Shot& shot, const PoseGolden& golden) {
  const std::string file = golden.file.string();
  std::istringstream lines(read_input_file(golden.file, "pose golden"));
  PoseCheckResult r;
  r.frames = shot.frame_count();
  double worst = -1.0;
  int line_number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string item = "line " + std::to_string(line_number);
    Json j;
    glm::dvec3 position;
    Quat rotation;
    double vfov = 0.0;
    int frame = 0;
    try {
      j = Json::parse(line);
      frame = j.at("frame").get<int>();
      const auto p = j.at("position").get<std::vector<double>>();
      const auto q = j.at("rotation").get<std::vector<double>>();
      if (p.size() != 3 || q.size() != 4) throw InputError("position needs 3 numbers and rotation 4");
      position = {p[0], p[1], p[2]};
      rotation = Quat(q[3], q[0], q[1], q[2]);
      vfov = j.at("vfov").get<double>();
    } catch (const std::exception& e) {
      throw InputError(located_message(file, item, std::string("not a `camanim sample` JSON line: ") + e.what()));
    }
    ++r.golden_frames;
    if (frame != r.golden_frames - 1) throw InputError(located_message(file, item, "frames must count from 0 in order"));
    if (frame >= r.frames) continue;
    const PathSample sample = shot.sample(frame);
    const double position_error = glm::length(sample.pose.position - position);
    const double dot = std::min(1.0, std::abs(glm::dot(glm::normalize(sample.pose.rotation), glm::normalize(rotation))));
    const double orientation_error = 2.0 * std::acos(dot) * 180.0 / 3.14159265358979323846;
    const double vfov_error = std::abs(sample.pose.vfov_degrees - vfov);
    r.max_position_error = std::max(r.max_position_error, position_error);
    r.max_orientation_error = std::max(r.max_orientation_error, orientation_error);
    r.max_vfov_error = std::max(r.max_vfov_error, vfov_error);
    const double normalised = std::max({position_error / std::max(golden.position_tolerance, 1e-300),
                                        orientation_error / std::max(golden.orientation_tolerance, 1e-300),
                                        vfov_error / std::max(golden.orientation_tolerance, 1e-300)});
    if (position_error > golden.position_tolerance || orientation_error > golden.orientation_tolerance ||
        vfov_error > golden.orientation_tolerance)
      ++r.frames_failed;
    if (normalised > worst) {
      worst = normalised;
      r.worst_frame = frame;
    }
  }
  std::vector<std::string> problems;
  if (r.golden_frames != r.frames)
    problems.push_back("the shot has " + count_of(r.frames, "frame") + ", the golden " + std::to_string(r.golden_frames));
  if (r.frames_failed > 0)
    problems.push_back(count_of(r.frames_failed, "frame") + " moved (max " + format_short(r.max_position_error) +
                       " units, " + format_short(r.max_orientation_error) + " deg, vfov " + format_short(r.max_vfov_error) +
                       " deg; worst frame " + std::to_string(r.worst_frame) + ")");
  for (const std::string& problem : problems) r.reason += (r.reason.empty() ? "" : "; ") + problem;
  r.failed = !problems.empty();
  return r;
}

}  // namespace camanim
