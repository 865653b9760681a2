#include "camanim/pipeline/frame_sink.hpp"

#include <mutex>

namespace camanim {

namespace {

// Rendered frames recycled between render_sequence and the sinks: a frame comes
// back when its last owner (a background write) lets go of it, and the next
// frame renders into its buffers, so a sequence allocates no frame buffers
// (and faults no fresh pages in) after its first few frames.
class FramePool {
 public:
  std::unique_ptr<RenderedFrame> take() {
    const std::lock_guard lock(shelf_->mutex);
    if (shelf_->frames.empty()) return std::make_unique<RenderedFrame>();
    std::unique_ptr<RenderedFrame> frame = std::move(shelf_->frames.back());
    shelf_->frames.pop_back();
    return frame;
  }
  // Shares `frame` with the sinks; the deleter shelves it again (the shelf lives
  // as long as any frame it handed out).
  FramePtr share(std::unique_ptr<RenderedFrame> frame) const {
    return FramePtr(frame.release(), [shelf = shelf_](const RenderedFrame* done) {
      std::unique_ptr<RenderedFrame> owned(const_cast<RenderedFrame*>(done));
      const std::lock_guard lock(shelf->mutex);
      if (shelf->frames.size() < kKept) shelf->frames.push_back(std::move(owned));
    });
  }

 private:
  static constexpr std::size_t kKept = 4;  // more than the frames in flight of any sink
  struct Shelf {
    std::mutex mutex;
    std::vector<std::unique_ptr<RenderedFrame>> frames;
  };
  std::shared_ptr<Shelf> shelf_ = std::make_shared<Shelf>();
};

void render_each(const ShotSession& session, std::span<const int> frames, std::span<FrameSink* const> sinks,
                 ProgressReporter* progress, std::ostream& log, const FrameGate& gate, SequenceReport& report) {
  FramePool pool;
  const auto check_sinks = [sinks] {
    for (FrameSink* sink : sinks) sink->check();
  };
  for (const int frame_number : frames) {
    check_sinks();  // an earlier frame's failed write ends the run before another frame is claimed
    if (gate && !gate(frame_number)) continue;
    std::unique_ptr<RenderedFrame> rendered = pool.take();
    const TileProgress tiles = [progress, &check_sinks, index = report.frames_rendered, frame_number](int done, int total) {
      check_sinks();  // ... or stops this frame at its next tile
      if (progress) progress->frame_progress(index, frame_number, done, total);
    };
    session.render(frame_number, *rendered, tiles);
    const FramePtr frame = pool.share(std::move(rendered));
    if (frame->stats.nonfinite_samples > 0)
      log << "camanim: warning: frame " << frame->frame << ": " << frame->stats.nonfinite_samples
          << " non-finite samples were zeroed\n";
    for (FrameSink* sink : sinks) sink->consume(session, frame);
    report.render_seconds += frame->stats.seconds;
    report.rays += frame->stats.rays;
    if (progress) progress->frame_done(report.frames_rendered, frame->frame, frame->stats.seconds, static_cast<double>(frame->stats.rays));
    ++report.frames_rendered;
  }
  for (FrameSink* sink : sinks) sink->finish();
}

}  // namespace

SequenceReport render_sequence(const ShotSession& session, std::span<const int> frames,
                               std::span<FrameSink* const> sinks, ProgressReporter* progress, std::ostream& log,
                               const FrameGate& gate) {
  SequenceReport report;
  try {
    render_each(session, frames, sinks, progress, log, gate, report);
  } catch (...) {
    if (progress) progress->clear_line();  // the error starts its own line
    throw;
  }
  return report;
}

}  // namespace camanim
