// The thin lens of a path file: path-level focus and aperture with per-key
// focus_distance, aperture_radius or f_stop (docs/path-format.md, "Lens").
// Internal to the path module: path_file.cpp reads and checks them here.
#pragma once

#include <array>
#include <optional>

#include "camanim/base/json_fields.hpp"

namespace camanim {

struct CameraPath;
struct PathKeyframe;


// Reads the path-level lens fields (aperture_radius, focus_distance, f_stop, focus).
void parse_path_lens(const JsonObject& reader, CameraPath& path);
// Reads a keyframe's lens fields.
void parse_key_lens(const JsonObject& reader, PathKeyframe& keyframe);
// Checks the lens as a whole once every key is read: f_stop and aperture_radius
// not mixed, a focus for every aperture, look_at focus on look_at keys only.
void check_lens(const JsonObject& reader, const CameraPath& path);

}  // namespace camanim
