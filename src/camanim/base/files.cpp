#include "camanim/base/files.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "camanim/base/errors.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void input_failed(const fs::path& file, const std::string& problem) {
  throw InputError(located_message(file.string(), "", problem));
}

[[noreturn]] void output_failed(const fs::path& file, const std::string& problem) {
  throw OutputError(located_message(file.string(), "", problem));
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes a file descriptor on every path out of read_input_file().
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void require_regular_file(const fs::path& file, std::string_view what) {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0)
    input_failed(file, "cannot open " + std::string(what) + ": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) input_failed(file, "cannot read " + std::string(what) + ": " + kind_of(info.st_mode));
}

std::string read_input_file(const fs::path& file, std::string_view what, std::uint64_t max_bytes) {
  Descriptor descriptor{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (descriptor.fd < 0) input_failed(file, "cannot open " + std::string(what) + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(descriptor.fd, &info) != 0) input_failed(file, "cannot read " + std::string(what) + ": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) input_failed(file, "cannot read " + std::string(what) + ": " + kind_of(info.st_mode));
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (size > max_bytes)
    input_failed(file, std::string(what) + " is " + std::to_string(size) + " bytes, more than the " +
                           std::to_string(max_bytes) + " accepted");
  std::string contents(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t got = ::read(descriptor.fd, contents.data() + done, contents.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) input_failed(file, "cannot read " + std::string(what) + ": " + std::strerror(errno));
    if (got == 0) break;  // the file shrank while being read
    done += static_cast<std::size_t>(got);
  }
  contents.resize(done);
  return contents;
}

AtomicFiles::~AtomicFiles() {
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    if (!entry.renamed) fs::remove(entry.temporary, ignored);
  }
}

fs::path AtomicFiles::add(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "." + string.
  std::string name = ".";
  name += target.stem().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  name += target.extension().string();
  entries_.push_back({target, target.parent_path() / name, false});
  return entries_.back().temporary;
}

void AtomicFiles::commit() {
  for (Entry& entry : entries_) {
    if (entry.renamed) continue;
    std::error_code error;
    fs::rename(entry.temporary, entry.target, error);
    if (error) output_failed(entry.target, "cannot replace the file: " + error.message());
    entry.renamed = true;
  }
}

void require_writable_folder(const fs::path& folder) {
  fs::path existing = folder.empty() ? fs::path(".") : folder;
  std::error_code error;
  while (!fs::exists(existing, error) && existing.has_parent_path() && existing.parent_path() != existing)
    existing = existing.parent_path();
  if (!fs::exists(existing, error)) existing = ".";
  if (!fs::is_directory(existing, error)) output_failed(existing, "cannot create files here: not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    output_failed(existing, std::string("cannot create files in the folder: ") + std::strerror(errno));
}

void create_parent_folders(const fs::path& file) {
  const fs::path folder = file.parent_path();
  if (folder.empty()) return;
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder))
    output_failed(folder, "cannot create the folder: " + (error ? error.message() : std::string("not a directory")));
}

void write_file_atomically(const fs::path& file, std::string_view contents) {
  create_parent_folders(file);
  AtomicFiles pending;
  const fs::path temporary = pending.add(file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) output_failed(file, "cannot write the file");
  }
  pending.commit();
}

}  // namespace camanim
