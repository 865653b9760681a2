// The fingerprint hash: FNV-1a 64 with length-suffixed fields, pinned to values
// computed independently (Python, see the comment below).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/base/hash.hpp"

using namespace camanim;
namespace fs = std::filesystem;

// Expected values from this Python, written from the FNV-1a definition:
//   def h(fields):
//       s = 0xcbf29ce484222325
//       for f in fields:
//           for c in f + len(f).to_bytes(8, 'little'):
//               s = ((s ^ c) * 0x100000001b3) % 2**64
//       return '%016x' % s
TEST_CASE("hash: FNV-1a 64 of known inputs", "[unit][hash]") {
  CHECK(Hasher{}.hex() == "cbf29ce484222325");  // the offset basis
  Hasher empty_field;
  empty_field.add("");
  CHECK(empty_field.hex() == "a8c7f832281a39c5");
  Hasher word;
  word.add("camanim");
  CHECK(word.hex() == "5fddf9daa4281ca6");
  CHECK(word.value() == 0x5fddf9daa4281ca6ULL);
}

TEST_CASE("hash: field boundaries matter", "[unit][hash]") {
  Hasher ab_c, a_bc;
  ab_c.add("ab");
  ab_c.add("c");
  a_bc.add("a");
  a_bc.add("bc");
  CHECK(ab_c.hex() == "5091916f8ceeb7b0");
  CHECK(a_bc.hex() == "d3effa61b782f8b8");
}

TEST_CASE("hash: add_file equals add of the contents", "[unit][hash]") {
  const fs::path file = fs::temp_directory_path() / ("camanim-test-hash-" + std::to_string(::getpid()));
  std::string contents;
  for (int i = 0; i < 200000; ++i) contents += static_cast<char>((i * 7919) & 0xff);  // > one read chunk
  {
    std::ofstream(file, std::ios::binary) << contents;
  }
  Hasher from_file, from_text;
  from_file.add("scene");
  from_file.add_file(file);
  from_text.add("scene");
  from_text.add(contents);
  CHECK(from_file.hex() == from_text.hex());
  fs::remove(file);

  Hasher missing;
  CHECK_THROWS_AS(missing.add_file(file), InputError);
  CHECK_THROWS_WITH(missing.add_file(file), Catch::StartsWith(file.string() + ": cannot open"));
}
