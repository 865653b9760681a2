// Regression manifests (docs/regress.md): the JSON list of cases that
// `camanim regress` renders and compares with reference frames and pose goldens.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/image/compare.hpp"
#include "camanim/pipeline/shot_spec.hpp"

namespace camanim {

// Statistical comparison for noisy frames (docs/regress.md, "Statistical mode").
// The number of batches is the shot's (ShotSpec::batches, "statistical.batches" in the file).
struct StatisticalSettings {
  int block = 16;                        // block edge, pixels
  double alpha = 1e-3;                   // false-positive rate per frame (Bonferroni over blocks and channels)
  double sigma_floor = 1e-3;             // added to each block's standard error, linear units
  std::optional<std::uint64_t> reference_seed;  // seed of references written by --update (default: the case's)
};

// A golden `camanim sample` export (JSON Lines) of the case's path.
struct PoseGolden {
  std::filesystem::path file;
  std::optional<double> fps;           // as `camanim sample --fps`; default: the path's
  double position_tolerance = 1e-6;    // units (metres)
  double orientation_tolerance = 1e-4;  // degrees; also bounds the vfov change
};

struct RegressCase {
  std::string name;  // unique; [A-Za-z0-9_.-]
  // Scene (empty: a pose-only case), path, frames, resolution and settings, with
  // the same defaults as `camanim render`; frames are written as 8-bit PNG.
  ShotSpec shot;
  CompareThresholds thresholds;
  float diff_scale = 16.0f;             // amplification of diff images
  std::filesystem::path reference;      // folder of reference frames frame_####.png
  std::optional<StatisticalSettings> statistical;
  std::optional<PoseGolden> poses;

  bool renders() const { return !shot.scene_file.empty(); }
};

struct Manifest {
  std::filesystem::path file;
  std::string description;
  std::vector<RegressCase> cases;
};

// Reads and validates a manifest. Relative paths inside it are taken relative to
// the manifest's folder (absolute paths are kept). A case inherits every field of
// the top-level "defaults" object that it does not set itself (objects are
// merged field by field). Throws InputError "file: cases[i].field: problem" for
// malformed JSON, unknown fields (with a suggestion), bad values and duplicate names.
Manifest load_manifest(const std::filesystem::path& file);

// Same, from the manifest's text; `file` names it in messages and anchors relative paths.
Manifest parse_manifest_text(std::string_view text, const std::filesystem::path& file);

// "frame_0007": the name of a frame's reference and report files, without extension.
std::string reference_frame_stem(int frame);

// The reference file of a frame: <reference>/frame_0007.png.
std::filesystem::path reference_frame_path(const RegressCase& regress_case, int frame);

// Sidecar of a statistical reference: <reference>/frame_0007.blocks.json.
std::filesystem::path reference_blocks_path(const RegressCase& regress_case, int frame);

}  // namespace camanim
