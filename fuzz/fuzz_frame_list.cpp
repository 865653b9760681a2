// Frame lists ("1-100,120,200-300:5") and output patterns.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camanim/base/errors.hpp"
#include "camanim/sequence/frame_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)camanim::parse_frame_list(text, 1000);
  } catch (const camanim::InputError&) {
  }
  try {
    (void)camanim::parse_frame_list(text, 1);
  } catch (const camanim::InputError&) {
  }
  return 0;
}
