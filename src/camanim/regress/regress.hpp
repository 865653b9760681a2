// `camanim regress` as a library call: renders every case of a manifest, compares
// each frame with its reference (and each path with its pose golden), and, only
// under --update, rewrites the references that are missing or fail.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "camanim/image/compare.hpp"
#include "camanim/regress/block_test.hpp"
#include "camanim/regress/manifest.hpp"
#include "camanim/regress/pose_check.hpp"

namespace camanim {

struct RegressOptions {
  bool update = false;                 // write missing and failing references (and goldens)
  std::filesystem::path report_dir;    // empty: no HTML report, new frames go to a temporary folder
  std::filesystem::path junit_file;    // empty: no JUnit XML
  std::vector<std::string> cases;      // run only these case names (empty: all)
  bool log_is_terminal = false;        // progress within each case rewrites one line
  bool verbose = false;                // each frame's time and each case's settings
};

enum class OutcomeStatus { pass, warn, fail, missing, created, updated };

std::string_view to_string(OutcomeStatus status);

// The result of one frame of one case, or of a case's pose golden (frame = -1).
struct Outcome {
  std::string case_name;
  int frame = -1;  // -1: the pose golden
  OutcomeStatus status = OutcomeStatus::pass;
  std::string message;  // why it failed, warned or was written; one line
  std::optional<CompareResult> compare;        // pixel statistics (all rendered frames with a reference)
  std::optional<BlockTestResult> statistical;  // statistical cases
  std::optional<PoseCheckResult> poses;        // pose goldens
  // Files for the report, relative to the report folder (empty when there is none).
  std::string new_image, reference_image, diff_image;
  double seconds = 0.0;  // rendering and comparing

  bool failed() const { return status == OutcomeStatus::fail || status == OutcomeStatus::missing; }
  double badness() const;  // orders the report: larger is worse
};

struct RegressRun {
  std::vector<Outcome> outcomes;      // in manifest order
  std::vector<std::string> changed;   // "created FILE (reason)" / "updated FILE (reason)", one per file written
  int scenes_loaded = 0;
  int bvh_builds = 0;
  double seconds = 0.0;

  int failures() const;
};

// Runs the manifest. Missing scene or path files, bad frame lists and unreadable
// goldens throw InputError before anything is rendered or written; references
// are written (atomically) only when options.update is set; the report folder
// and JUnit file are written by write_regress_outputs().
RegressRun run_regress(const Manifest& manifest, const RegressOptions& options, std::ostream& log);

// The terminal table: one row per outcome, worst first, then a summary line.
void print_regress_table(const RegressRun& run, std::ostream& out);

// Writes <report_dir>/index.html (new | reference | diff, worst frames first) and
// the JUnit XML file, as set in `options`. Throws OutputError.
void write_regress_outputs(const RegressRun& run, const Manifest& manifest, const RegressOptions& options);

// The JUnit XML text: one <testsuite> per case, one <testcase> per frame/pose golden.
std::string regress_junit_xml(const RegressRun& run, const Manifest& manifest);

}  // namespace camanim
