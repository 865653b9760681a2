// The glTF loader from memory (.gltf JSON or .glb): a Scene or an InputError.
#include <cstddef>
#include <cstdint>
#include <span>

#include "camanim/base/errors.hpp"
#include "camanim/scene/gltf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    camanim::GltfLoadOptions options;
    options.lenient = true;  // also exercise the texture paths past a bad image
    (void)camanim::load_gltf_from_memory(std::span(data, size), "fuzz.gltf", options);
  } catch (const camanim::InputError&) {
  }
  return 0;
}
