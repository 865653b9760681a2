// FNV-1a 64 from the published algorithm: for each byte, state ^= byte, then
// state *= 0x100000001b3 (mod 2^64).
#include "camanim/base/hash.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "camanim/base/errors.hpp"

namespace camanim {
namespace {

constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::array<char, 8> little_endian(std::uint64_t value) {
  std::array<char, 8> bytes{};
  for (char& byte : bytes) {
    byte = static_cast<char>(value & 0xffU);
    value >>= 8;
  }
  return bytes;
}

}  // namespace

void Hasher::feed(std::string_view bytes) {
  for (const char c : bytes) {
    state_ ^= static_cast<unsigned char>(c);
    state_ *= kFnvPrime;
  }
}

void Hasher::add(std::string_view bytes) {
  feed(bytes);
  const std::uint64_t length = bytes.size();
  const std::array<char, 8> suffix = little_endian(length);
  feed(std::string_view(suffix.data(), suffix.size()));
}

void Hasher::add_file(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw InputError(located_message(file.string(), "", std::string("cannot open: ") +
                                                            std::strerror(errno)));
  }
  std::array<char, 1 << 16> chunk{};
  std::uint64_t length = 0;
  while (stream) {
    stream.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(stream.gcount());
    feed(std::string_view(chunk.data(), got));
    length += got;
  }
  if (stream.bad()) throw InputError(located_message(file.string(), "", "read error"));
  const std::array<char, 8> suffix = little_endian(length);
  feed(std::string_view(suffix.data(), suffix.size()));
}

std::string Hasher::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  std::uint64_t v = state_;
  for (int i = 15; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = kDigits[v & 0xfU];
    v >>= 4;
  }
  return text;
}

}  // namespace camanim
