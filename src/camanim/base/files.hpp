// Input files read whole with limits, and output files written atomically: a
// hidden temporary beside the target, renamed over it only once complete.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace camanim {

// Path files, manifests and sidecars are small; anything larger is a mistake.
inline constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;

// The whole contents of a regular file of at most `max_bytes`. FIFOs, devices
// and directories are refused without blocking (the file is opened with
// O_NONBLOCK and checked with fstat, so a symlink to /dev/zero or a FIFO with
// no writer is an error, not a hang). `what` names the file's role in
// messages ("path file", "manifest"). Throws InputError "file: problem".
std::string read_input_file(const std::filesystem::path& file, std::string_view what,
                            std::uint64_t max_bytes = kMaxTextFileBytes);

// Fails with InputError unless `file` is a regular file (following symlinks).
void require_regular_file(const std::filesystem::path& file, std::string_view what);

// Whether `file` lies in `folder` or below it, compared element by element
// (both already canonical: ".." and symlinks resolved).
bool path_is_inside(const std::filesystem::path& folder, const std::filesystem::path& file);

// Files written under temporary names and renamed over their targets by
// commit(), in the order they were added; the destructor deletes every
// temporary not yet renamed, so an exception never leaves a partial file.
class AtomicFiles {
 public:
  AtomicFiles() = default;
  AtomicFiles(const AtomicFiles&) = delete;
  AtomicFiles& operator=(const AtomicFiles&) = delete;
  ~AtomicFiles();

  // A fresh temporary in `target`'s folder with the target's extension last,
  // because image writers pick the format by extension:
  // frame_0001.png -> .frame_0001.tmp-<host>-<pid>-<n>.png
  std::filesystem::path add(const std::filesystem::path& target);

  // Renames every temporary over its target. Throws OutputError naming the target.
  void commit();

 private:
  struct Entry {
    std::filesystem::path target;
    std::filesystem::path temporary;
    bool renamed = false;
  };
  std::vector<Entry> entries_;
};

// A name no other file or process uses, for a file being written that will be
// renamed to `stem` + `extension`: ".<stem>.tmp-<host>-<pid>-<n><extension>".
// The writer's host and pid in the name let a later run recognise the
// temporaries of a killed writer (remove_stale_temporaries).
std::string temporary_file_name(std::string_view stem, std::string_view extension);

// A temporary whose writer may still be running on another host (or in another
// pid namespace) is left alone until it is this old: a live writer keeps it fresher.
inline constexpr double kStaleTemporarySeconds = 3600.0;

// Deletes the temporaries named by temporary_file_name in `folder` (not below
// it) whose writer is gone: on this host, a pid that no longer runs; anywhere,
// a file untouched for `stale_after_seconds`. A process killed with SIGKILL
// while writing leaves its temporary; this is how the next run cleans it.
// Returns the files deleted; a missing folder or a file that cannot be
// deleted is skipped, never an error.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& folder,
                                                            double stale_after_seconds = kStaleTemporarySeconds);

// Fails with OutputError "folder: problem" unless files can be created in
// `folder` or, when it does not exist yet, in its nearest existing ancestor
// (where create_parent_folders would start). Creates nothing: run it before
// any work, so an unwritable output is reported before the first frame.
void require_writable_folder(const std::filesystem::path& folder);

// Creates `file`'s parent folders when missing. Throws OutputError naming the folder.
void create_parent_folders(const std::filesystem::path& file);

// Writes `bytes` to `file` (created or truncated), checking every write and
// the close, where network file systems report a full disk or quota. Throws
// OutputError naming `target` (the file the temporary `file` becomes):
// "frame_0003.png: cannot write the file: No space left on device".
void write_whole_file(const std::filesystem::path& file, std::string_view bytes, const std::filesystem::path& target);

// Writes `contents` to `file` atomically, creating parent folders. Throws
// OutputError "file: problem" and leaves no partial file behind.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace camanim
