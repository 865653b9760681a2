// Texture decoding with OpenImageIO, entirely in memory (Filesystem::IOMemReader).
#include "camanim/image/image_decode.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <exception>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {
namespace {

// Encoded files larger than this are refused before reading them (1 GiB).
constexpr std::uintmax_t kMaxEncodedBytes = std::uintmax_t{1} << 30;

bool starts_with(std::span<const std::uint8_t> bytes, std::string_view magic,
                 std::size_t at = 0) {
  if (bytes.size() < at + magic.size()) return false;
  return std::memcmp(bytes.data() + at, magic.data(), magic.size()) == 0;
}

struct Signature {
  std::string_view magic;
  std::size_t at;
  std::string_view mime_type;
  std::string_view extension;
};

constexpr Signature kSignatures[] = {
    {"\x89PNG", 0, "image/png", "png"},        {"\xFF\xD8\xFF", 0, "image/jpeg", "jpg"},
    {"WEBP", 8, "image/webp", "webp"},         {"GIF8", 0, "image/gif", "gif"},
    {"BM", 0, "image/bmp", "bmp"},             {"II*", 0, "image/tiff", "tif"},
    {{"MM\0*", 4}, 0, "image/tiff", "tif"},    {"\x76\x2F\x31\x01", 0, "image/x-exr", "exr"},
    {"#?", 0, "image/vnd.radiance", "hdr"},    {"DDS ", 0, "image/vnd-ms.dds", "dds"},
    {"8BPS", 0, "image/vnd.adobe.photoshop", "psd"},
};

const Signature* signature_of(std::span<const std::uint8_t> bytes) {
  for (const Signature& signature : kSignatures) {
    if (signature.magic == "WEBP" && !starts_with(bytes, "RIFF")) continue;
    if (starts_with(bytes, signature.magic, signature.at)) return &signature;
  }
  return nullptr;
}

// OIIO picks its reader from the file name's extension and only then tries
// the others, so name the in-memory file after its signature.
std::string_view extension_for(std::span<const std::uint8_t> bytes) {
  const Signature* signature = signature_of(bytes);
  return signature ? signature->extension : "png";
}

// libpng's default error handler writes "libpng error: ..." to stderr before
// OIIO reports the same error, which would make every bad PNG two lines. While
// a texture decodes (on the loading thread, before any progress is printed),
// stderr points at /dev/null; camanim's own message follows as the one line.
class QuietStderr {
 public:
  QuietStderr() : lock_(mutex()) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex instance;
    return instance;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw InputError(located_message(name, "", problem));
}

std::string oiio_reason(const std::string& text, const char* fallback) {
  std::string line = first_line(text);
  return line.empty() ? std::string(fallback) : line;
}

TextureImage decode_with_oiio(std::span<const std::uint8_t> encoded, const std::string& name) {
  if (encoded.empty()) fail(name, "image data is empty");

  OIIO::Filesystem::IOMemReader reader(encoded.data(), encoded.size());
  OIIO::ImageSpec config;
  // glTF colour textures are unassociated (straight) alpha; OIIO would otherwise
  // premultiply PNG and TGA colour by alpha on read.
  config.attribute("oiio:UnassociatedAlpha", 1);
  // OIIO 2.4's readers take the proxy from this hint (the open() argument alone
  // is not passed on to every reader).
  OIIO::Filesystem::IOProxy* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  // A name that cannot exist on disk, so a reader without in-memory support
  // fails instead of opening some unrelated file.
  const std::string memory_name =
      std::string("/nonexistent/camanim-in-memory-image.") + std::string(extension_for(encoded));
  auto input = OIIO::ImageInput::open(memory_name, &config, &reader);
  if (!input) {
    fail(name, "cannot decode image: " + oiio_reason(OIIO::geterror(), "unknown or unsupported format"));
  }

  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    fail(name, "image has no pixels");
  }
  if (spec.depth > 1) fail(name, "volume images are not supported as textures");
  const std::uint64_t texels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
  if (texels > kMaxTextureTexels) {
    fail(name, "image is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                   " texels, more than the limit of " + std::to_string(kMaxTextureTexels));
  }

  const int channels = std::min(spec.nchannels, 4);
  std::vector<std::uint8_t> pixels(texels * std::size_t(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
    fail(name, "cannot decode image: " + oiio_reason(input->geterror(), "read failed"));
  }
  input->close();

  TextureImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.name = name;
  image.rgba.resize(texels * 4);
  for (std::size_t i = 0; i < texels; ++i) {
    const std::uint8_t* in = &pixels[i * std::size_t(channels)];
    std::uint8_t* out = &image.rgba[i * 4];
    switch (channels) {
      case 1: out[0] = out[1] = out[2] = in[0]; out[3] = 255; break;
      case 2: out[0] = out[1] = out[2] = in[0]; out[3] = in[1]; break;
      case 3: out[0] = in[0]; out[1] = in[1]; out[2] = in[2]; out[3] = 255; break;
      default: std::memcpy(out, in, 4); break;
    }
  }
  return image;
}

}  // namespace

std::string_view image_mime_type_of(std::span<const std::uint8_t> bytes) {
  const Signature* signature = signature_of(bytes);
  return signature ? signature->mime_type : std::string_view();
}

TextureImage decode_texture(std::span<const std::uint8_t> encoded,
                            const std::string& name_for_messages) {
  try {
    const QuietStderr quiet;
    return decode_with_oiio(encoded, name_for_messages);
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // OIIO's readers may throw on malformed data (e.g. from fmt or a codec).
    fail(name_for_messages, "cannot decode image: " + oiio_reason(e.what(), "decoder failed"));
  }
}

TextureImage read_texture_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(name, "not a readable file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail(name, "cannot read file: " + ec.message());
  if (size > kMaxEncodedBytes) fail(name, "file is larger than 1 GiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(name, "cannot open file");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in && !bytes.empty()) fail(name, "cannot read file");
  return decode_texture(bytes, name);
}

}  // namespace camanim
