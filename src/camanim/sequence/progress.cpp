#include "camanim/sequence/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace camanim {
namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string mrays_per_second(double rays, double seconds) {
  const double rate = seconds > 0.0 ? rays / seconds / 1e6 : 0.0;
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", rate);
  return text;
}

}  // namespace

ProgressReporter::ProgressReporter(int total_frames, std::ostream& out, bool is_terminal, Clock clock, bool verbose)
    : total_frames_(total_frames),
      out_(out),
      is_terminal_(is_terminal),
      verbose_(verbose),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      start_(clock_()),
      frame_start_(start_) {}

void ProgressReporter::print(std::string line, bool keep) {
  if (is_terminal_ && !keep) {
    const std::size_t length = line.size();
    if (length < last_line_length_) line.append(last_line_length_ - length, ' ');
    last_line_length_ = length;
    out_ << '\r' << line << std::flush;
    line_open_ = true;
    return;
  }
  if (line_open_) {
    // Blank the rewritten line before a kept one replaces it.
    out_ << '\r' << std::string(last_line_length_, ' ') << '\r';
    line_open_ = false;
    last_line_length_ = 0;
  }
  out_ << line << '\n' << std::flush;
}

void ProgressReporter::clear_line() {
  const std::lock_guard lock(mutex_);
  if (!line_open_) return;
  out_ << '\r' << std::string(last_line_length_, ' ') << '\r' << std::flush;
  line_open_ = false;
  last_line_length_ = 0;
}

void ProgressReporter::frame_progress(int index_in_sequence, int frame_number, int done, int total) {
  if (!is_terminal_ || total <= 0) return;
  const std::lock_guard lock(mutex_);
  const double now = clock_();
  if (now - last_partial_ < 0.25 && done < total) return;
  last_partial_ = now;
  const double fraction = static_cast<double>(done) / total;
  const double in_frame = now - frame_start_;
  const double frame_left = fraction > 0.0 ? in_frame / fraction * (1.0 - fraction) : 0.0;
  // Frames after this one take the mean so far, or this frame's estimate before any has finished.
  const double per_frame = frames_done_ > 0 ? (frame_start_ - start_) / frames_done_ : (fraction > 0.0 ? in_frame / fraction : 0.0);
  const int after = std::max(0, total_frames_ - index_in_sequence - 1);
  char frame_text[32];
  std::snprintf(frame_text, sizeof frame_text, "%04d", frame_number);
  print("frame " + std::to_string(index_in_sequence + 1) + "/" + std::to_string(total_frames_) + " (frame " + frame_text +
            ")  " + std::to_string(static_cast<int>(std::floor(100.0 * fraction))) + "% of the frame (" + std::to_string(done) +
            "/" + std::to_string(total) + " tiles)  frame left " + format_duration(frame_left) + "  left " +
            format_duration(frame_left + after * per_frame),
        false);
}

std::string ProgressReporter::format_duration(double seconds) {
  if (!(seconds > 0.0)) seconds = 0.0;  // also NaN
  const auto total = static_cast<long long>(std::floor(seconds));
  const long long hours = total / 3600;
  const long long minutes = (total / 60) % 60;
  const long long secs = total % 60;
  char text[48];
  if (hours > 0) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", hours, minutes, secs);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", minutes, secs);
  }
  return text;
}

void ProgressReporter::frame_done(int index_in_sequence, int frame_number, double seconds, double rays) {
  const std::lock_guard lock(mutex_);
  ++frames_done_;
  render_seconds_ += seconds;
  rays_ += rays;
  const double elapsed = clock_() - start_;
  const int done = index_in_sequence + 1;
  const int remaining = total_frames_ > done ? total_frames_ - done : 0;
  const double left = done > 0 ? elapsed / done * remaining : 0.0;

  char frame_text[32];
  std::snprintf(frame_text, sizeof frame_text, "%04d", frame_number);
  std::string line = "frame " + std::to_string(done) + "/" + std::to_string(total_frames_) + " (frame " +
                     frame_text + ")  " + mrays_per_second(rays, seconds) + " Mrays/s  elapsed " +
                     format_duration(elapsed) + "  left " + format_duration(left);
  if (verbose_) {
    char took[48];
    std::snprintf(took, sizeof took, "  took %.2f s", seconds);
    line += took;
  }
  print(std::move(line), verbose_);
  frame_start_ = clock_();
  last_partial_ = -1e300;
}

void ProgressReporter::finish(std::string_view destination) {
  const std::lock_guard lock(mutex_);
  if (line_open_) out_ << '\n';
  line_open_ = false;
  const double elapsed = clock_() - start_;
  const double per_frame = frames_done_ > 0 ? render_seconds_ / frames_done_ : 0.0;
  char per_frame_text[32];
  // Three decimals below a second, so that short frames (benchmarks) keep three digits.
  std::snprintf(per_frame_text, sizeof per_frame_text, per_frame > 0.0 && per_frame < 1.0 ? "%.3f" : "%.2f", per_frame);
  out_ << frames_done_ << (frames_done_ == 1 ? " frame" : " frames") << " in " << format_duration(elapsed)
       << " (" << per_frame_text << " s/frame, " << mrays_per_second(rays_, render_seconds_) << " Mrays/s)";
  if (!destination.empty()) out_ << ", written to " << destination;
  out_ << '\n' << std::flush;
}

}  // namespace camanim
