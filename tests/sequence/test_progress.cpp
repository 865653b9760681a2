// Progress lines on a terminal and in logs, with a fake clock.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "camanim/sequence/progress.hpp"

using namespace camanim;

namespace {

struct FakeClock {
  double now = 100.0;
  ProgressReporter::Clock clock() {
    return [this] { return now; };
  }
};

}  // namespace

TEST_CASE("progress: durations print as m:ss or h:mm:ss", "[unit][progress]") {
  CHECK(ProgressReporter::format_duration(0) == "0:00");
  CHECK(ProgressReporter::format_duration(42.9) == "0:42");
  CHECK(ProgressReporter::format_duration(800) == "13:20");
  CHECK(ProgressReporter::format_duration(3600) == "1:00:00");
  CHECK(ProgressReporter::format_duration(3 * 3600 + 5 * 60 + 7) == "3:05:07");
  CHECK(ProgressReporter::format_duration(-5) == "0:00");
}

TEST_CASE("progress: one plain line per frame when not a terminal", "[unit][progress]") {
  FakeClock time;
  std::ostringstream out;
  ProgressReporter progress(240, out, false, time.clock());
  // 12 frames in 42 s: 3.5 s per frame, 228 frames left -> 798 s = 13:18.
  time.now += 42.0;
  progress.frame_done(11, 11, 3.5, 3.4e6 * 3.5);
  CHECK(out.str() == "frame 12/240 (frame 0011)  3.4 Mrays/s  elapsed 0:42  left 13:18\n");
  time.now += 4.0;
  progress.frame_done(12, 250, 2.0, 1.0e6);
  CHECK(out.str().find("\r") == std::string::npos);
  CHECK_THAT(out.str(), Catch::EndsWith("frame 13/240 (frame 0250)  0.5 Mrays/s  elapsed 0:46  left 13:23\n"));
}

TEST_CASE("progress: a terminal gets one line rewritten with \\r", "[unit][progress]") {
  FakeClock time;
  std::ostringstream out;
  ProgressReporter progress(3, out, true, time.clock());
  time.now += 10.0;
  progress.frame_done(0, 100, 10.0, 25e6);
  CHECK(out.str() == "\rframe 1/3 (frame 0100)  2.5 Mrays/s  elapsed 0:10  left 0:20");
  out.str("");
  time.now += 10.0;
  progress.frame_done(1, 101, 10.0, 0.0);
  CHECK(out.str() == "\rframe 2/3 (frame 0101)  0.0 Mrays/s  elapsed 0:20  left 0:10");
  out.str("");
  time.now += 1.0;
  progress.frame_done(2, 102, 1.0, 1e6);
  CHECK(out.str() == "\rframe 3/3 (frame 0102)  1.0 Mrays/s  elapsed 0:21  left 0:00");
  out.str("");
  progress.finish();
  // The open line is ended first; the means are over render times: 21 s / 3, 26 Mrays / 21 s.
  CHECK(out.str() == "\n3 frames in 0:21 (7.00 s/frame, 1.2 Mrays/s)\n");
}

TEST_CASE("progress: a shorter line blanks the rest of the previous one", "[unit][progress]") {
  FakeClock time;
  std::ostringstream out;
  ProgressReporter progress(2, out, true, time.clock());
  time.now += 3600.0;
  progress.frame_done(0, 12345, 1.0, 123e6);  // "123.0 Mrays/s", "1:00:00"
  const std::size_t first = out.str().size() - 1;
  out.str("");
  time.now += 1.0;
  progress.frame_done(1, 1, 1.0, 1e6);
  const std::string second = out.str();
  CHECK(second.size() - 1 == first);
  CHECK_THAT(second, Catch::EndsWith("left 0:00" + std::string(6, ' ')));
}

TEST_CASE("progress: summary without a terminal and with no frames", "[unit][progress]") {
  FakeClock time;
  std::ostringstream out;
  {
    ProgressReporter progress(1, out, false, time.clock());
    time.now += 2.5;
    progress.frame_done(0, 0, 2.0, 4e6);
    progress.finish();
  }
  CHECK(out.str() == "frame 1/1 (frame 0000)  2.0 Mrays/s  elapsed 0:02  left 0:00\n"
                     "1 frame in 0:02 (2.00 s/frame, 2.0 Mrays/s)\n");
  std::ostringstream empty;
  ProgressReporter none(0, empty, true, time.clock());
  none.finish();
  CHECK(empty.str() == "0 frames in 0:00 (0.00 s/frame, 0.0 Mrays/s)\n");
  std::ostringstream short_frame;
  {
    ProgressReporter progress(1, short_frame, false, time.clock());
    progress.frame_done(0, 0, 0.1234, 4e6);
    progress.finish();
  }
  CHECK_THAT(short_frame.str(), Catch::EndsWith("(0.123 s/frame, 32.4 Mrays/s)\n"));
}

TEST_CASE("progress: the default clock is a real one", "[unit][progress]") {
  std::ostringstream out;
  ProgressReporter progress(1, out, false);
  progress.frame_done(0, 0, 0.0, 0.0);
  CHECK_THAT(out.str(), Catch::StartsWith("frame 1/1 (frame 0000)  0.0 Mrays/s  elapsed 0:00"));
}

TEST_CASE("progress: within a frame a terminal shows the tiles done and the time left", "[unit][progress]") {
  FakeClock time;
  std::ostringstream out;
  ProgressReporter progress(3, out, true, time.clock());
  time.now += 10.0;
  progress.frame_progress(0, 7, 50, 200);  // a quarter in 10 s: 30 s left in this frame, 2 x 40 s after it
  CHECK(out.str() == "\rframe 1/3 (frame 0007)  25% of the frame (50/200 tiles)  frame left 0:30  left 1:50");
  out.str("");
  time.now += 0.1;
  progress.frame_progress(0, 7, 60, 200);  // within 0.25 s of the last line: not printed
  CHECK(out.str().empty());
  time.now += 30.0;
  progress.frame_done(0, 7, 40.0, 4e7);
  out.str("");
  time.now += 20.0;
  progress.frame_progress(1, 8, 100, 200);  // half of frame 2 in 20 s; frame 3 takes the mean so far (40 s)
  CHECK_THAT(out.str(), Catch::StartsWith("\rframe 2/3 (frame 0008)  50% of the frame (100/200 tiles)  frame left 0:20  left 1:00"));
}

TEST_CASE("progress: a log (not a terminal) gets no partial lines; verbose keeps every frame with its time", "[unit][progress]") {
  FakeClock time;
  std::ostringstream log;
  ProgressReporter plain(2, log, false, time.clock());
  plain.frame_progress(0, 0, 10, 20);
  CHECK(log.str().empty());

  std::ostringstream terminal;
  ProgressReporter verbose(2, terminal, true, time.clock(), true);
  time.now += 2.0;
  verbose.frame_progress(0, 0, 10, 20);
  time.now += 2.0;
  verbose.frame_done(0, 0, 4.0, 4e6);
  time.now += 3.0;
  verbose.frame_done(1, 1, 3.0, 3e6);
  verbose.finish("out/frame_####.png");
  const std::string text = terminal.str();
  // The partial line is blanked and replaced by kept lines with each frame's time, then the summary with the destination.
  CHECK_THAT(text, Catch::Contains("frame 1/2 (frame 0000)  1.0 Mrays/s  elapsed 0:04  left 0:04  took 4.00 s\n"));
  CHECK_THAT(text, Catch::Contains("frame 2/2 (frame 0001)  1.0 Mrays/s  elapsed 0:07  left 0:00  took 3.00 s\n"));
  CHECK_THAT(text, Catch::EndsWith("\n2 frames in 0:07 (3.50 s/frame, 1.0 Mrays/s), written to out/frame_####.png\n"));
}
