// The background writer: writes run in order on one thread, the queue never
// holds more than its capacity, and the first failed write stops the run with
// its error and leaves no partial file; the render job's recycled frames and
// reused writers give the bytes of fresh ones.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/pipeline/frame_sink.hpp"
#include "camanim/pipeline/render_job.hpp"
#include "camanim/pipeline/scene_library.hpp"
#include "camanim/pipeline/write_queue.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

RenderJob eyelight_job(const fs::path& out, const std::string& frames, const std::string& extension = "png") {
  RenderJob job;
  job.shot.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  job.shot.path_file = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  job.output.pattern = (out / ("frame_####." + extension)).string();
  job.shot.frames = frames;
  job.shot.width = 48;
  job.shot.height = 27;
  job.shot.settings.integrator = Integrator::eyelight;
  return job;
}

// The file's bytes; in an EXR header the value of capDate (the time of writing,
// "YYYY:MM:DD hh:mm:ss" after the attribute's name, type and size) is blanked.
std::string bytes_of(const fs::path& file) {
  std::string bytes = read_input_file(file, "frame");
  const std::string attribute("capDate\0string\0", 15);
  const std::size_t at = bytes.find(attribute);
  if (at != std::string::npos && at + 15 + 4 + 19 <= bytes.size()) bytes.replace(at + 15 + 4, 19, 19, 'x');
  return bytes;
}

// Names of the files in `folder`, temporaries (".frame_0001.tmp-...") included.
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("write queue: one writer thread runs the writes in the order they were pushed", "[unit][write-queue]") {
  std::vector<int> order;
  std::mutex mutex;
  {
    WriteQueue queue(1, 3);
    for (int i = 0; i < 20; ++i)
      queue.push([&, i](FrameWriter&) {
        const std::lock_guard lock(mutex);
        order.push_back(i);
      });
    queue.finish();
  }
  REQUIRE(order.size() == 20);
  for (int i = 0; i < 20; ++i) CHECK(order[static_cast<std::size_t>(i)] == i);
}

TEST_CASE("write queue: no more than its capacity of writes are queued or running", "[unit][write-queue]") {
  const int threads = GENERATE(1, 2);
  const int capacity = 3;
  WriteQueue queue(threads, capacity);
  std::atomic<int> outstanding{0}, most{0}, running{0}, most_running{0};
  for (int i = 0; i < 24; ++i) {
    // Counted before push(): a write that waits for room is not yet in the queue.
    queue.push([&](FrameWriter&) {
      const int now = ++running;
      for (int seen = most_running; now > seen && !most_running.compare_exchange_weak(seen, now);) {}
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      --running;
      --outstanding;
    });
    const int now = ++outstanding;
    for (int seen = most; now > seen && !most.compare_exchange_weak(seen, now);) {}
  }
  queue.finish();
  CHECK(outstanding == 0);
  CHECK(most <= capacity);
  CHECK(most_running <= threads);
}

TEST_CASE("write queue: the first failed write stops the queue and is rethrown once asked", "[unit][write-queue]") {
  WriteQueue queue(1, 2);
  std::atomic<int> written{0};
  std::atomic<bool> release{false};
  // Write 0 holds the thread until write 1 (which fails) and write 2 are queued behind it.
  queue.push([&](FrameWriter&) {
    while (!release) std::this_thread::yield();
    ++written;
  });
  queue.push([&](FrameWriter&) { throw OutputError("out/frame_0001.png: No space left on device"); });
  std::thread pusher([&] {
    // Waits for room (the queue is full), then either queues write 2 or sees the error.
    try {
      queue.push([&](FrameWriter&) { ++written; });
    } catch (const OutputError&) {
    }
  });
  release = true;
  pusher.join();
  REQUIRE_THROWS_WITH(queue.finish(), "out/frame_0001.png: No space left on device");
  // Write 2 was dropped (or refused): nothing runs after the failure.
  CHECK(written == 1);
  REQUIRE_THROWS_AS(queue.push([&](FrameWriter&) { ++written; }), OutputError);
  queue.wait();
  CHECK(written == 1);
}

TEST_CASE("write queue: settle(1) waits for the writes before the newest; check() reports a failure without waiting",
          "[unit][write-queue]") {
  WriteQueue queue(1, 2);
  std::atomic<bool> release{false};
  std::atomic<int> written{0};
  queue.push([&](FrameWriter&) {
    while (!release) std::this_thread::yield();
    ++written;
  });
  queue.push([&](FrameWriter&) { ++written; });
  std::atomic<bool> settled{false};
  std::thread settler([&] {
    queue.settle(1);
    settled = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK_FALSE(settled);  // the first write still holds the thread
  queue.check();         // nothing failed: no throw, no wait
  release = true;
  settler.join();
  CHECK(written >= 1);
  queue.push([&](FrameWriter&) { throw OutputError("out/frame_0002.png: No space left on device"); });
  queue.wait();
  REQUIRE_THROWS_WITH(queue.check(), "out/frame_0002.png: No space left on device");
  REQUIRE_THROWS_AS(queue.settle(1), OutputError);
}

TEST_CASE("render job: a write error stops the run after its own frame's progress line, names the file, leaves no partial file",
          "[render][render-job][write-queue]") {
  const TempFolder folder("job_write_error");
  RenderJob job = eyelight_job(folder.path, "0-7");
  job.output.overwrite = true;
  // A folder where frame 3's file goes: its rename fails as a disk error would.
  fs::create_directories(folder / "frame_0003.png" / "taken");
  std::ostringstream log, out;
  try {
    run_render_job(job, log, false, out);
    FAIL("the run did not fail");
  } catch (const OutputError& error) {
    CHECK_THAT(error.what(), Catch::Contains("frame_0003.png"));
    CHECK(std::string(error.what()).find('\n') == std::string::npos);
  }
  const std::vector<std::string> names = names_in(folder.path);
  for (const std::string& name : names) CHECK(name.rfind(".frame", 0) != 0);  // no temporary left behind
  CHECK(fs::exists(folder / "frame_0000.png"));
  // One writer thread writes in order: nothing after the failed frame reaches the disk.
  for (const char* later : {"frame_0004.png", "frame_0005.png", "frame_0006.png", "frame_0007.png"})
    CHECK_FALSE(fs::exists(folder / later));
  // Each progress line comes once the frames before it are on disk, so the
  // last one is frame 2's or the failed frame 3's (when its write failed
  // before the line), never a later frame's.
  const std::string text = log.str();
  INFO(text);
  CHECK(text.find("(frame 0002)") != std::string::npos);
  CHECK(text.find("(frame 0004)") == std::string::npos);
}

namespace {

// Fails once it has consumed a frame; its check() lets the next frame start
// (the first call) and then throws, as a failed background write does.
class FailingSink final : public FrameSink {
 public:
  void consume(const ShotSession&, const FramePtr& frame) override {
    consumed.push_back(frame->frame);
    failed = true;
  }
  void check() override {
    if (!failed) return;
    if (checks_after_failure++ > 0) throw OutputError("out/frame_0000.png: No space left on device");
  }
  std::vector<int> consumed;
  std::atomic<bool> failed{false};
  std::atomic<int> checks_after_failure{0};
};

}  // namespace

TEST_CASE("render sequence: a sink's failure stops the frame in progress at its next tile", "[render][write-queue]") {
  ShotSpec spec;
  spec.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  spec.path_file = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  spec.width = 96;  // 6 x 4 tiles of 16 pixels
  spec.height = 64;
  spec.settings.integrator = Integrator::eyelight;
  spec.threads = 1;  // the tiles run in order, so the count of checks below is exact
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession session(ShotPlan(spec), library, log);
  FailingSink sink;
  FrameSink* const sinks[] = {&sink};
  ProgressReporter progress(3, log, true);  // a terminal: the open line is cleared before the error leaves
  const int frames[] = {0, 1, 2};
  REQUIRE_THROWS_WITH(render_sequence(session, frames, sinks, &progress, log), Catch::Contains("No space left"));
  CHECK(sink.consumed == std::vector<int>{0});
  // Frame 1 started (one check) and stopped at its first tile (the second), of 24.
  CHECK(sink.checks_after_failure == 2);
  CHECK(log.str().back() == '\r');  // the rewritten line was blanked, so the error starts a clean line
}

TEST_CASE("render job: recycled frames, reused writers and writer threads give the bytes of single frames",
          "[render][render-job][write-queue]") {
  const std::string extension = GENERATE(std::string("png"), std::string("exr"));
  const TempFolder folder("job_recycled");
  // A sequence (frames rendered into recycled buffers, written by one reused
  // writer) against frames rendered one run each.
  RenderJob sequence = eyelight_job(folder / "sequence", "0-40:8", extension);
  sequence.shot.settings.aov_depth = true;
  RenderJob pooled = sequence;
  pooled.output.pattern = (folder / "pooled" / ("frame_####." + extension)).string();
  pooled.output.writer_threads = 2;
  pooled.output.frames_in_flight = 3;
  std::ostringstream log, out;
  REQUIRE(run_render_job(sequence, log, false, out).frames_rendered == 6);
  REQUIRE(run_render_job(pooled, log, false, out).frames_rendered == 6);
  for (int frame = 0; frame <= 40; frame += 8) {
    RenderJob single = sequence;
    single.shot.frames = std::to_string(frame);
    single.output.pattern = (folder / ("single_" + std::to_string(frame)) / ("frame_####." + extension)).string();
    run_render_job(single, log, false, out);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.%s", frame, extension.c_str());
    const std::string expected = bytes_of(folder / ("single_" + std::to_string(frame)) / name);
    CHECK(bytes_of(folder / "sequence" / name) == expected);
    CHECK(bytes_of(folder / "pooled" / name) == expected);
  }
}
