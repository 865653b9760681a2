// Lint's lens checks: a focus plane behind the camera (focus "look_at" with the
// target behind it) and a negative aperture, each reported once per stretch of frames.
#pragma once

#include <vector>

#include "camanim/sequence/lint.hpp"

namespace camanim {

void check_lens(const CameraPath& path, const Shot& shot, std::vector<LintFinding>& findings);

}  // namespace camanim
