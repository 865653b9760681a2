// Progress of a frame sequence on stderr: one line rewritten with '\r' on a
// terminal (updated within a frame as its tiles finish, with an estimate of
// the time left), one plain line per frame otherwise (logs, CI), and a summary
// that says where the frames went.
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>

namespace camanim {

class ProgressReporter {
 public:
  // Seconds since an arbitrary origin; only differences are used.
  using Clock = std::function<double()>;

  // `total_frames` frames will be reported to `out`; `is_terminal` (the
  // caller's isatty(2)) selects the rewritten line. `clock` defaults to
  // std::chrono::steady_clock; tests pass a fake one. Elapsed time counts
  // from construction. `verbose` keeps every frame's line (no '\r') and adds
  // its render time.
  ProgressReporter(int total_frames, std::ostream& out, bool is_terminal, Clock clock = {}, bool verbose = false);

  // Reports `done` of `total` work items (tiles) of the `index_in_sequence`-th
  // frame finished. Thread-safe (render workers call it); prints only on a
  // terminal and at most every 0.25 s, e.g.
  //   frame 12/240 (frame 0011)  45% of the frame (86/190 tiles)  frame left 0:03  left 13:18
  void frame_progress(int index_in_sequence, int frame_number, int done, int total);

  // Reports the `index_in_sequence`-th frame (0-based) done: shot frame
  // `frame_number`, rendered in `seconds` with `rays` rays traced. Prints e.g.
  //   frame 12/240 (frame 0011)  3.4 Mrays/s  elapsed 0:42  left 13:20
  // where "left" extrapolates the mean wall time per frame so far.
  void frame_done(int index_in_sequence, int frame_number, double seconds, double rays);

  // Ends the rewritten line and prints the summary, e.g.
  //   240 frames in 13:20 (3.33 s/frame, 3.4 Mrays/s), written to out/frame_####.png
  // Mean s/frame and Mrays/s are over the reported frames' render times;
  // `destination` (the output pattern or folder) is left out when empty.
  void finish(std::string_view destination = {});

  // Blanks a rewritten line still open, so the next line of the log starts clean.
  void clear_line();

  // Minutes and seconds "m:ss", or "h:mm:ss" from one hour on; rounds down.
  static std::string format_duration(double seconds);

 private:
  void print(std::string line, bool keep);

  int total_frames_;
  std::ostream& out_;
  bool is_terminal_;
  bool verbose_;
  Clock clock_;
  double start_;
  double frame_start_;                // when the frame in progress started
  double last_partial_ = -1e300;      // when frame_progress last printed
  std::mutex mutex_;
  int frames_done_ = 0;
  double render_seconds_ = 0.0;
  double rays_ = 0.0;
  std::size_t last_line_length_ = 0;  // for blanking a longer previous line
  bool line_open_ = false;            // a '\r' line waits for its newline
};

}  // namespace camanim
