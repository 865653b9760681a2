// Frame fingerprints of meaning, not bytes: the scene and environment-map
// contents, the settings the integrator reads and each frame's own camera.
// Computed from a ShotPlan alone (no scene load, no BVH), so --skip-existing,
// claims and `camanim status` can judge frames before, or without, rendering.
#pragma once

#include <string>
#include <string_view>

#include "camanim/pipeline/shot_plan.hpp"

namespace camanim {

// The hash of what the spec renders from: the scene file's bytes and scene
// index, and the environment map's bytes when there is one. SceneLibrary
// stores the same value for a loaded scene. Throws InputError naming a file
// that cannot be read.
std::string shot_content_hash(const ShotSpec& spec);

// The spec's settings as rendered: transparent_background follows the output's alpha.
RenderSettings effective_render_settings(const ShotSpec& spec);

// The settings as one line of text (the camanim:settings header entry);
// `extra` adds what a sink changes about the written file ("overlay=path").
std::string shot_settings_text(const ShotPlan& plan, std::string_view extra = {});

// The fingerprint of `frame` of `plan` rendered from content `content_hash`.
std::string frame_fingerprint(const ShotPlan& plan, std::string_view content_hash, int frame, std::string_view extra = {});

// Fingerprints of one plan's frames, hashing the input files once.
class ShotFingerprints {
 public:
  ShotFingerprints(const ShotPlan& plan, std::string extra);
  // With the content hash known already (a loaded scene's).
  ShotFingerprints(const ShotPlan& plan, std::string extra, std::string content_hash);
  std::string of(int frame) const { return frame_fingerprint(plan_, content_hash_, frame, extra_); }
  const std::string& content_hash() const { return content_hash_; }

 private:
  const ShotPlan& plan_;
  std::string extra_;
  std::string content_hash_;
};

}  // namespace camanim
