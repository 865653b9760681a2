// Regression manifests: a Manifest or an InputError (no file is opened).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camanim/base/errors.hpp"
#include "camanim/regress/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)camanim::parse_manifest_text(std::string_view(reinterpret_cast<const char*>(data), size),
                                       "/nonexistent/fuzz/manifest.json");
  } catch (const camanim::InputError&) {
  }
  return 0;
}
