#include "camanim/pipeline/frame_sink.hpp"

namespace camanim {

SequenceReport render_sequence(const ShotSession& session, std::span<const int> frames,
                               std::span<FrameSink* const> sinks, ProgressReporter* progress, std::ostream& log) {
  SequenceReport report;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto frame = std::make_shared<const RenderedFrame>(session.render(frames[i]));
    if (frame->stats.nonfinite_samples > 0)
      log << "camanim: warning: frame " << frame->frame << ": " << frame->stats.nonfinite_samples
          << " non-finite samples were zeroed\n";
    for (FrameSink* sink : sinks) sink->consume(session, frame);
    report.render_seconds += frame->stats.seconds;
    report.rays += frame->stats.rays;
    ++report.frames_rendered;
    if (progress)
      progress->frame_done(static_cast<int>(i), frame->frame, frame->stats.seconds, static_cast<double>(frame->stats.rays));
  }
  for (FrameSink* sink : sinks) sink->finish();
  return report;
}

}  // namespace camanim
