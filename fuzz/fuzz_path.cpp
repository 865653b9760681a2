// Path files: parse, build the shot and sample its ends; only InputError may escape the parser.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camanim/base/errors.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/lint.hpp"
#include "camanim/sequence/shot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const camanim::CameraPath path =
        camanim::parse_path_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const camanim::Shot shot(path);
    (void)shot.sample(0);
    (void)shot.sample(shot.frame_count() - 1);
    camanim::LintLimits limits;
    limits.dense_sample_budget = 1024;  // keep each input cheap
    (void)camanim::lint_path(path, limits);
  } catch (const camanim::InputError&) {
  }
  return 0;
}
