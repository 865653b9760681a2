// Frame sinks receive what a ShotSession renders: image files, comparisons
// against references, later video and farm status. render_sequence() is the
// one loop that renders frames and hands each to every sink.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <span>
#include <vector>

#include "camanim/pipeline/shot_session.hpp"
#include "camanim/sequence/progress.hpp"

namespace camanim {

// Shared so that a sink may keep a frame past consume() (a background write) without a copy.
using FramePtr = std::shared_ptr<const RenderedFrame>;

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Receives each rendered frame, in the order rendered.
  virtual void consume(const ShotSession& session, const FramePtr& frame) = 0;
  // After the last frame: completes pending work (and reports its errors).
  virtual void finish() {}
  // Rethrows the failure of work this sink does in the background (a frame
  // write), so that the frame being rendered stops at its next tile rather
  // than the error surfacing a frame late. Called from render threads.
  virtual void check() {}
};

struct SequenceReport {
  int frames_rendered = 0;
  double render_seconds = 0.0;  // inside render_frame()
  std::uint64_t rays = 0;
};

// Decides, just before a frame would render, whether it still should (frame claims).
using FrameGate = std::function<bool(int frame)>;

// Renders `frames` in order (those `gate` lets through, when given), hands
// each frame to every sink, reports progress (when given) and warns on `log`
// about non-finite samples; then finishes every sink. A sink's failure
// (check()) stops the frame in progress; an open progress line is cleared
// before any error leaves, so the error starts its own line.
SequenceReport render_sequence(const ShotSession& session, std::span<const int> frames,
                               std::span<FrameSink* const> sinks, ProgressReporter* progress, std::ostream& log,
                               const FrameGate& gate = {});

}  // namespace camanim
