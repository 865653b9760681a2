// `camanim preview` as a library call: overview images of a shot with its path
// drawn over the scene, review frames with the path overlay and a contact
// sheet, all rendered through one shot session with the preview integrator.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/overlay/display_units.hpp"
#include "camanim/overlay/label_layout.hpp"
#include "camanim/overlay/overview.hpp"
#include "camanim/overlay/path_plot.hpp"
#include "camanim/pipeline/shot_spec.hpp"

namespace camanim {

struct PreviewJob {
  // Scene, path, scene index, leniency and threads; the integrator is always
  // preview (settings.spp 0 = its default); shot.frames is ignored (see frames).
  ShotSpec shot;
  std::filesystem::path output_dir;  // OUT: every file goes inside (names in docs/preview.md)
  std::vector<OverviewView> views{OverviewView::top, OverviewView::side, OverviewView::three_quarter};
  std::optional<int> scene_camera;  // --camera N: one view from the scene's glTF camera N instead
  std::optional<std::pair<glm::dvec3, glm::dvec3>> from_look_at;  // --from/--look-at: one view instead
  double vfov_degrees = 50.0;  // of the --from view
  int width = 1280, height = 720;  // overview images
  ColourBy colour_by = ColourBy::speed;
  int frustum_every = 24;  // frames; 0 = frusta at keys only
  std::string frames;      // review frames with the path overlay, at the path's resolution; empty = none
  bool contact_sheet = true;
  int sheet_every = 0;     // 0 = about 24 thumbnails
  int sheet_columns = 6;
  int thumbnail_width = 320;
  bool overwrite = false;
  bool verbose = false;  // log the settings and each review frame's time
  std::optional<LengthUnit> units;  // --units: the scene's length unit; unset = metres, glTF's (with a hint on large scenes)
};

struct PreviewReport {
  std::vector<std::filesystem::path> files;  // written, in order
  std::vector<std::string> warnings;         // also printed to the log
  // Per overview, in order: its camera and where its labels went (for checks).
  std::vector<FrameCamera> cameras;
  std::vector<OverlayLayout> layouts;
  Bounds subject;  // the part of the scene the automatic views frame (subject_bounds)
  double seconds = 0.0;
};

// The files a job writes, in order: overview_<view>.png (or overview_camera.png
// for --camera / --from), frame_####.png for each requested frame, contact_sheet.png.
std::vector<std::filesystem::path> preview_outputs(const PreviewJob& job, const std::vector<int>& frames);

// Runs the job. Bad inputs (files, options, existing outputs without
// overwrite) throw InputError before anything is rendered; an output that
// cannot be written throws OutputError. Warnings, progress and a summary go
// to `log`; on a terminal (`log_is_terminal`) progress rewrites one line.
PreviewReport run_preview_job(const PreviewJob& job, std::ostream& log, bool log_is_terminal = false);

}  // namespace camanim
