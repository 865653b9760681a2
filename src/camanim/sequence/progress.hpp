// Progress of a frame sequence on stderr: one line rewritten with '\r' on a
// terminal, one plain line per frame otherwise (logs, CI), and a summary.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

namespace camanim {

class ProgressReporter {
 public:
  // Seconds since an arbitrary origin; only differences are used.
  using Clock = std::function<double()>;

  // `total_frames` frames will be reported to `out`; `is_terminal` (the
  // caller's isatty(2)) selects the rewritten line. `clock` defaults to
  // std::chrono::steady_clock; tests pass a fake one. Elapsed time counts
  // from construction.
  ProgressReporter(int total_frames, std::ostream& out, bool is_terminal, Clock clock = {});

  // Reports the `index_in_sequence`-th frame (0-based) done: shot frame
  // `frame_number`, rendered in `seconds` with `rays` rays traced. Prints e.g.
  //   frame 12/240 (frame 0011)  3.4 Mrays/s  elapsed 0:42  left 13:20
  // where "left" extrapolates the mean wall time per frame so far.
  void frame_done(int index_in_sequence, int frame_number, double seconds, double rays);

  // Ends the rewritten line and prints the summary, e.g.
  //   240 frames in 13:20 (3.33 s/frame, 3.4 Mrays/s)
  // Mean s/frame and Mrays/s are over the reported frames' render times.
  void finish();

  // Minutes and seconds "m:ss", or "h:mm:ss" from one hour on; rounds down.
  static std::string format_duration(double seconds);

 private:
  int total_frames_;
  std::ostream& out_;
  bool is_terminal_;
  Clock clock_;
  double start_;
  int frames_done_ = 0;
  double render_seconds_ = 0.0;
  double rays_ = 0.0;
  std::size_t last_line_length_ = 0;  // for blanking a longer previous line
  bool line_open_ = false;            // a '\r' line waits for its newline
};

}  // namespace camanim
