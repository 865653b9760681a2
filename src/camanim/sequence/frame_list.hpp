// Which frames of a shot to render (--frames, Blender style) and where each one
// goes (-o patterns with #### or %04d).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace camanim {

// Parses a frame list such as "1-100,120,200-300:5" for a shot of `frame_count`
// frames numbered 0 .. frame_count-1. Items are separated by commas; an item is a
// frame "N" or an inclusive range "A-B" (or Blender's "A..B"), optionally with a
// step "A-B:S" (A, A+S, ... up to B). "A-" and "A.." run to the last frame. Spaces around numbers and separators are ignored. Empty text
// (or only spaces) and "all" mean every frame. Returns the frames sorted
// ascending without duplicates.
// Throws InputError ("<source>: ...", source naming where the list came from)
// for malformed items, negative numbers, a range whose end is before its
// start, a step that is not a positive integer, and frames beyond frame_count-1.
std::vector<int> parse_frame_list(std::string_view text, int frame_count, std::string_view source = "--frames");

// The output file of `frame` for a pattern with exactly one placeholder: a run
// of '#' (frame_####.png -> frame_0007.png: zero-padded to the run's length) or
// printf's %d / %0Nd (%%, a literal '%', is allowed too). A frame wider than
// the padding is printed in full (frame_12345.png). `frame` must be >= 0.
// Throws InputError ("-o: pattern '...' ...") when the pattern has no
// placeholder, more than one, or an unsupported % conversion.
std::filesystem::path frame_output_path(std::string_view pattern, int frame);

// The frames whose file of `pattern` exists, found by listing the pattern's
// folder (a missing folder gives none), sorted ascending. The placeholder must
// be in the file name; only names spelled as frame_output_path() spells them count.
std::vector<int> existing_frames(std::string_view pattern);

// Checks a pattern once, up front, with the same errors as frame_output_path().
void validate_frame_pattern(std::string_view pattern);

}  // namespace camanim
