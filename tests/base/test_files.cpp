// Input files with limits (FIFOs, devices and directories refused without
// blocking, sizes capped) and atomic output files (no temporary left behind).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/process.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
using camanim::testing::entries_in;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("files: a regular file is read whole", "[unit]") {
  const TempFolder folder("files_read");
  std::ofstream(folder / "a.json") << "{\"x\": 1}";
  CHECK(read_input_file(folder / "a.json", "path file") == "{\"x\": 1}");
  CHECK_THROWS_WITH(read_input_file(folder / "missing.json", "path file"),
                    Contains("missing.json: cannot open path file: No such file or directory"));
}

TEST_CASE("files: FIFOs, devices and directories are refused at once", "[unit]") {
  const TempFolder folder("files_special");
  REQUIRE(::mkfifo((folder / "fifo").c_str(), 0600) == 0);  // no writer: a blocking open would hang
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(read_input_file(folder / "fifo", "path file"), Contains("fifo: cannot read path file: a FIFO"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(2));
  fs::create_symlink("/dev/zero", folder / "zero.json");
  CHECK_THROWS_WITH(read_input_file(folder / "zero.json", "path file"), Contains("zero.json: cannot read path file: a device"));
  CHECK_THROWS_WITH(read_input_file(folder.path, "manifest"), Contains("cannot read manifest: a directory"));
  CHECK_THROWS_AS(require_regular_file(folder / "fifo", "scene"), InputError);
}

TEST_CASE("files: a file over the size limit is refused before it is read", "[unit]") {
  const TempFolder folder("files_large");
  std::ofstream(folder / "big.json") << std::string(2048, ' ');
  CHECK_THROWS_WITH(read_input_file(folder / "big.json", "path file", 1024),
                    Contains("big.json: path file is 2048 bytes, more than the 1024 accepted"));
}

TEST_CASE("files: atomic writes replace the target and leave no temporary", "[unit]") {
  const TempFolder folder("files_atomic");
  write_file_atomically(folder / "sub" / "out.txt", "first");
  write_file_atomically(folder / "sub" / "out.txt", "second");
  std::ifstream in(folder / "sub" / "out.txt");
  std::string text;
  std::getline(in, text);
  CHECK(text == "second");
  CHECK(entries_in(folder / "sub") == 1);
}

TEST_CASE("files: temporaries that are never committed are removed", "[unit]") {
  const TempFolder folder("files_abandoned");
  {
    AtomicFiles pending;
    const fs::path temporary = pending.add(folder / "frame_0001.png");
    CHECK(temporary.extension() == ".png");  // image writers pick the format by extension
    CHECK(temporary.filename().string().rfind(".frame_0001.tmp-", 0) == 0);
    std::ofstream(temporary) << "partial";
    CHECK(entries_in(folder.path) == 1);
  }  // an exception would unwind the same way
  CHECK(entries_in(folder.path) == 0);
}

TEST_CASE("files: temporaries name their writer, and a later run removes those of writers that are gone", "[unit][hostile]") {
  const TempFolder folder("files_stale");
  const std::string host = short_host_name();
  const std::string mine = temporary_file_name("frame_0001", ".png");
  CHECK(mine.rfind(".frame_0001.tmp-" + host + "-" + std::to_string(::getpid()) + "-", 0) == 0);
  CHECK(fs::path(mine).extension() == ".png");
  // Beyond the largest pid_max Linux allows (2^22), so never a running process.
  const std::string gone = std::to_string((1L << 22) + 1);
  REQUIRE(process_is_gone((1L << 22) + 1));
  REQUIRE_FALSE(process_is_gone(::getpid()));
  const auto touch = [&](const std::string& name) { std::ofstream(folder / name) << "partial"; };
  touch(mine);                                                    // this live process: kept
  touch(".frame_0002.tmp-" + host + "-" + gone + "-7.png");       // killed on this host: removed
  touch(".frame_0002.png.claim.tmp-" + host + "-" + gone + "-0"); // a claim's temporary: removed
  touch(".frame_0003.tmp-other-node-" + gone + "-1.exr");         // another host, fresh: kept
  touch(".frame_0004.tmp-other-node-" + gone + "-2.exr");         // another host, old: removed
  fs::last_write_time(folder / (".frame_0004.tmp-other-node-" + gone + "-2.exr"),
                      fs::file_time_type::clock::now() - std::chrono::seconds(static_cast<long>(kStaleTemporarySeconds) + 60));
  touch("frame_0005.tmp-" + host + "-" + gone + "-1.png");        // not hidden: not ours
  touch(".notes.tmp-" + host + "-x-1.txt");                       // no pid: not ours
  fs::create_directory(folder / (".dir.tmp-" + host + "-" + gone + "-1"));  // not a file
  const std::vector<fs::path> removed = remove_stale_temporaries(folder.path);
  REQUIRE(removed.size() == 3);
  CHECK(removed[0].filename() == ".frame_0002.png.claim.tmp-" + host + "-" + gone + "-0");
  CHECK(removed[1].filename() == ".frame_0002.tmp-" + host + "-" + gone + "-7.png");
  CHECK(removed[2].filename() == ".frame_0004.tmp-other-node-" + gone + "-2.exr");
  CHECK(entries_in(folder.path) == 5);
  CHECK(fs::exists(folder / mine));
  CHECK(remove_stale_temporaries(folder / "missing").empty());
}

TEST_CASE("files: an unwritable folder is an output error naming the file", "[unit]") {
  const TempFolder folder("files_blocked");
  std::ofstream(folder / "file") << "x";
  CHECK_THROWS_AS(write_file_atomically(folder / "file" / "out.txt", "x"), OutputError);
}

TEST_CASE("files: an output folder that cannot be written is reported before any work", "[unit][hostile]") {
  const TempFolder folder("files_writable");
  CHECK_NOTHROW(require_writable_folder(folder / "new" / "deeper"));  // created later, below a writable folder
  std::ofstream(folder / "file") << "x";
  CHECK_THROWS_WITH(require_writable_folder(folder / "file" / "sub"), Contains("file: cannot create files here: not a directory"));
  fs::create_directories(folder / "locked");
  fs::permissions(folder / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0)  // root writes anywhere
    CHECK_THROWS_AS(require_writable_folder(folder / "locked"), OutputError);
  CHECK(entries_in(folder / "locked") == 0);
}
