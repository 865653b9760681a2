// Frame claims on a shared folder: before rendering a frame a worker creates a
// claim file beside it (host, pid, time), keeps it fresh while it renders, and
// removes it once the frame is written, so any number of workers over one
// frame list render each frame once and none waits on another (docs/farm.md).
//
// Only what NFS makes atomic is used: a claim is written under a private name
// and hard-linked to its public name (link() fails when the name exists, also
// on NFS, where O_EXCL was long unreliable); no flock, no lock daemon. A claim
// whose heartbeat (its modification time) is older than the timeout, or whose
// process is gone (same host), is abandoned; taking it over creates the next
// generation (frame_0007.png.claim.1), which again only one worker can create.
// A worker stopped by SIGTERM, SIGINT or SIGHUP removes its claims as it ends;
// only SIGKILL or a lost machine leaves them for the timeout.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

namespace camanim {

// Default --claim-timeout: a claim's heartbeat is refreshed every few seconds,
// so the timeout only has to outlast NFS attribute caching and clock skew.
inline constexpr double kDefaultClaimTimeoutSeconds = 300.0;

struct ClaimOwner {
  std::string host;                   // short host name
  long pid = 0;
  std::uint64_t process_start = 0;    // /proc/PID/stat start time: tells a reused pid apart
  std::int64_t since_unix = 0;        // when the claim was made (seconds since 1970, UTC)
  std::string name() const { return host + ":" + std::to_string(pid); }
};

// This process as a claim owner.
ClaimOwner current_claim_owner();

// Seconds since 1970 as "2026-12-16T21:04:05Z".
std::string format_utc_time(std::int64_t unix_seconds);

struct ClaimInfo {
  std::filesystem::path file;  // the claim file
  int generation = 0;
  ClaimOwner owner;
  double heartbeat_age_seconds = 0.0;  // now minus the claim file's modification time
  bool abandoned = false;
  std::string why_abandoned;  // "no heartbeat for 412 s (timeout 300 s)", "process 123 is gone"
};

// The claim file of `frame_file`, generation 0 = frame_0007.png.claim, k = ...claim.k.
std::filesystem::path claim_file_of(const std::filesystem::path& frame_file, int generation = 0);

// Whether `name` (a file name, no folder) is a claim file or one of its temporaries.
bool is_claim_file_name(const std::string& name);

// The current claim on `frame_file` (its newest generation), if any, judged
// against `timeout_seconds`. A claim file that cannot be parsed counts as
// abandoned once its heartbeat is stale.
std::optional<ClaimInfo> read_claim(const std::filesystem::path& frame_file, double timeout_seconds);

class FrameClaims;

// A claim this process holds; its destructor removes the claim file (and the
// abandoned generations below it).
class HeldClaim {
 public:
  ~HeldClaim();
  HeldClaim(const HeldClaim&) = delete;
  HeldClaim& operator=(const HeldClaim&) = delete;
  const std::filesystem::path& file() const { return file_; }
  int generation() const { return generation_; }

 private:
  friend class FrameClaims;
  HeldClaim(FrameClaims& claims, std::filesystem::path frame_file, std::filesystem::path file, int generation);
  FrameClaims& claims_;
  std::filesystem::path frame_file_;
  std::filesystem::path file_;
  int generation_;
};

struct ClaimAttempt {
  std::unique_ptr<HeldClaim> held;     // set when this process now owns the frame
  std::optional<ClaimInfo> other;      // the live claim of another worker, when not
  std::optional<ClaimInfo> taken_over; // the abandoned claim replaced, when one was
};

// The claims one worker makes, with the heartbeat thread that keeps them fresh.
class FrameClaims {
 public:
  explicit FrameClaims(double timeout_seconds);
  ~FrameClaims();
  FrameClaims(const FrameClaims&) = delete;
  FrameClaims& operator=(const FrameClaims&) = delete;

  // Claims `frame_file` unless another worker holds a live claim on it. Throws
  // OutputError naming the claim file when the folder refuses the files.
  ClaimAttempt try_claim(const std::filesystem::path& frame_file);

  double timeout_seconds() const { return timeout_seconds_; }
  // Every how many seconds held claims are touched (a sixth of the timeout, 0.2 to 30 s).
  double heartbeat_seconds() const;

 private:
  friend class HeldClaim;
  void release(const std::filesystem::path& frame_file, const std::filesystem::path& file, int generation);
  void heartbeat_loop();

  double timeout_seconds_;
  ClaimOwner owner_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::set<std::filesystem::path> held_;
  bool stopping_ = false;
  std::thread heartbeat_;
};

}  // namespace camanim
