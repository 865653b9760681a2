#include "camanim/base/files.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/process.hpp"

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

constexpr std::string_view kTemporaryMark = ".tmp-";

struct TemporaryWriter {
  std::string host;
  long pid = 0;
};

bool all_digits(std::string_view text) {
  return !text.empty() && text.size() <= 18 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The writer named in a temporary_file_name ".<stem>.tmp-<host>-<pid>-<n><ext>",
// or nothing when `name` is not one. The short host name holds no dot.
std::optional<TemporaryWriter> writer_of_temporary(std::string_view name) {
  const auto mark = name.rfind(kTemporaryMark);
  if (name.size() < 2 || name[0] != '.' || mark == std::string_view::npos || mark < 2) return std::nullopt;
  std::string_view writer = name.substr(mark + kTemporaryMark.size());
  writer = writer.substr(0, writer.find('.'));  // then the extension, if any
  const auto last = writer.rfind('-');
  if (last == std::string_view::npos || last == 0 || !all_digits(writer.substr(last + 1))) return std::nullopt;
  const auto before = writer.rfind('-', last - 1);
  if (before == std::string_view::npos || before == 0 || !all_digits(writer.substr(before + 1, last - before - 1)))
    return std::nullopt;
  return TemporaryWriter{std::string(writer.substr(0, before)), std::stol(std::string(writer.substr(before + 1, last - before - 1)))};
}

// Closes a file descriptor on every path out of read_input_file().
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool path_is_inside(const std::filesystem::path& folder, const std::filesystem::path& file) {
  const auto [end, ignored] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  (void)ignored;
  return end == folder.end();
}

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
  entries_.push_back({target, target.parent_path() / temporary_file_name(target.stem().string(), target.extension().string()), false});
  return entries_.back().temporary;
}

std::string temporary_file_name(std::string_view stem, std::string_view extension) {
  static std::atomic<unsigned> counter{0};
  static const std::string writer = short_host_name() + "-" + std::to_string(::getpid()) + "-";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "." + string.
  std::string name = ".";
  name.append(stem).append(kTemporaryMark).append(writer).append(std::to_string(counter++)).append(extension);
  return name;
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& folder, double stale_after_seconds) {
  std::vector<fs::path> removed;
  std::error_code error;
  fs::directory_iterator entries(folder.empty() ? fs::path(".") : folder, error);
  if (error) return removed;
  const std::string this_host = short_host_name();
  const auto now = fs::file_time_type::clock::now();
  for (const fs::directory_entry& entry : entries) {
    const std::optional<TemporaryWriter> writer = writer_of_temporary(entry.path().filename().string());
    if (!writer || !entry.is_regular_file(error)) continue;
    const auto modified = entry.last_write_time(error);
    if (error) continue;
    const bool writer_gone = writer->host == this_host && process_is_gone(writer->pid);
    const bool untouched = std::chrono::duration<double>(now - modified).count() > stale_after_seconds;
    if ((writer_gone || untouched) && fs::remove(entry.path(), error)) removed.push_back(entry.path());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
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
  write_whole_file(pending.add(file), contents, file);
  pending.commit();
}

void write_whole_file(const fs::path& file, std::string_view bytes, const fs::path& target) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) output_failed(target, std::string("cannot create the file: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      const int error = wrote < 0 ? errno : ENOSPC;  // a write of 0 bytes makes no progress
      ::close(fd);
      output_failed(target, std::string("cannot write the file: ") + std::strerror(error));
    }
    done += static_cast<std::size_t>(wrote);
  }
  // No retry on EINTR: the descriptor is released either way (POSIX leaves it unspecified, Linux frees it).
  if (::close(fd) != 0 && errno != EINTR) output_failed(target, std::string("cannot write the file: ") + std::strerror(errno));
}

}  // namespace camanim
