// A small stable 64-bit content hash (FNV-1a 64) for --skip-existing fingerprints:
// the same bytes give the same hex string on every machine, run and build.
//
// Not cryptographic: it detects accidental change (an edited scene, path or
// setting), not deliberate collisions. Each add() feeds the bytes and then their
// length as 8 little-endian bytes, so add("ab"), add("c") and add("a"), add("bc")
// give different hashes; add_file(f) equals add(contents of f).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace camanim {

class Hasher {
 public:
  // Appends one field: its bytes, then its length (u64, little-endian).
  void add(std::string_view bytes);

  // Appends a file's bytes as one field, exactly like add(contents).
  // Throws InputError naming the file when it cannot be read.
  void add_file(const std::filesystem::path& file);

  // The hash so far; hex() is 16 lowercase hex digits, zero-padded.
  std::uint64_t value() const { return state_; }
  std::string hex() const;

 private:
  void feed(std::string_view bytes);

  // FNV-1a 64-bit offset basis (Fowler, Noll, Vo).
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace camanim
