#include "camanim/pipeline/frame_sink.hpp"

namespace camanim {

SequenceReport render_sequence(const ShotSession& session, std::span<const int> frames,
                               std::span<FrameSink* const> sinks, ProgressReporter* progress, std::ostream& log,
                               const FrameGate& gate) {
  SequenceReport report;
  for (const int frame_number : frames) {
    if (gate && !gate(frame_number)) continue;
    const auto frame = std::make_shared<const RenderedFrame>(session.render(frame_number));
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
  return report;
}

}  // namespace camanim
