// Texture decoding for the glTF loader: any format OpenImageIO reads (PNG, JPEG,
// WebP, ...), from memory or a file, into the 8-bit RGBA TextureImage of texture_image.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "camanim/image/texture_image.hpp"

namespace camanim {

// Largest texture accepted, in texels (16384 x 16384); a hostile header that
// declares more is rejected before any pixel memory is allocated.
inline constexpr std::uint64_t kMaxTextureTexels = std::uint64_t{1} << 28;

// The image format its first bytes announce: the MIME type ("image/png",
// "image/jpeg", "image/webp", ...), or an empty view when none is recognised.
std::string_view image_mime_type_of(std::span<const std::uint8_t> bytes);

// Decodes one encoded image (the bytes of a PNG, JPEG, ... file) to RGBA8,
// row 0 at the top. Grey becomes (g, g, g, 255), grey+alpha (g, g, g, a), RGB
// gets alpha 255, extra channels are dropped; 16-bit and float images are
// converted to 8 bits (floats clamped to [0, 1]). Alpha stays unassociated,
// as glTF expects. Texel values are raw: no colour-space conversion.
// `name_for_messages` (uri or image name) is stored in TextureImage::name and
// starts every error message.
// Throws InputError when the bytes are not a readable image or are too large.
TextureImage decode_texture(std::span<const std::uint8_t> encoded,
                            const std::string& name_for_messages);

// Reads and decodes an image file, with the same conversions as decode_texture().
// Throws InputError when the file cannot be read or decoded.
TextureImage read_texture_file(const std::filesystem::path& file);

}  // namespace camanim
