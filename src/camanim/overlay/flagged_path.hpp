// Stretches of a shot's path drawn in red over a view: the frames that
// scene-aware lint flags (collisions, the camera inside geometry), so preview's
// overviews show where a path meets the scene.
#pragma once

#include <span>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/canvas.hpp"
#include "camanim/sequence/lint.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

inline const Colour kFlaggedPathColour(1.0f, 0.08f, 0.08f, 1.0f);

// Draws each span (frames of `shot`, widened by half a frame on each side so a
// single frame shows) as a red stroke of `width` pixels with a dark outline,
// over whatever the canvas holds, hidden or not: a collision matters wherever it is.
void draw_flagged_frames(Canvas& canvas, const FrameCamera& view, const Shot& shot, std::span<const FrameSpan> spans,
                         double width);

}  // namespace camanim
