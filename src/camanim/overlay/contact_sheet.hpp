// Contact sheets: thumbnails of every Nth frame of a shot in a grid, each
// labelled with its frame number and time, under a caption.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "camanim/image/canvas.hpp"
#include "camanim/image/frame_output.hpp"

namespace camanim {

// Frames 0, every, 2 every, ... below frame_count. every = 0 picks the step
// that shows about `target_tiles` frames. The last frame is appended when the
// step skips it, so the sheet always ends where the shot ends.
std::vector<int> contact_sheet_frames(int frame_count, int every, int target_tiles = 24);

struct ContactSheetLayout {
  int columns = 6;
  int tile_width = 320;   // thumbnail size, pixels
  int tile_height = 180;
  int gap = 8;            // pixels between tiles and round the edge
  int header_height = 0;  // pixels above the grid for the caption; 0 = from the font size
  int font_size = 14;
};

struct ContactSheet {
  FrameBuffer image;  // linear, the thumbnails on a dark background
  Canvas labels;      // display-referred: caption and frame labels
};

// Lays out the thumbnails `render_thumbnail(frame)` returns (each exactly
// tile_width x tile_height) with a label "frame N  T s" (T = frame_time(N)).
ContactSheet build_contact_sheet(const std::vector<int>& frames, const std::function<FrameBuffer(int)>& render_thumbnail,
                                 const std::function<double(int)>& frame_time, const ContactSheetLayout& layout,
                                 const std::vector<std::string>& caption);

}  // namespace camanim
