#include "camanim/pipeline/frame_claim.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/process.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kClaimHeader = "camanim frame claim";
constexpr std::string_view kClaimSuffix = ".claim";

double seconds_since(const struct timespec& then) {
  struct timespec now {};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<double>(now.tv_sec - then.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec - then.tv_nsec);
}

std::string claim_text(const ClaimOwner& owner) {
  std::ostringstream text;
  text << kClaimHeader << "\nhost " << owner.host << "\npid " << owner.pid << "\nprocess_start " << owner.process_start
       << "\nsince " << owner.since_unix << '\n';
  return text.str();
}

std::optional<ClaimOwner> parse_claim(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line != kClaimHeader) return std::nullopt;
  ClaimOwner owner;
  int fields = 0;
  for (std::string key; in >> key;) {
    if (key == "host" && (in >> owner.host)) ++fields;
    else if (key == "pid" && (in >> owner.pid)) ++fields;
    else if (key == "process_start" && (in >> owner.process_start)) ++fields;
    else if (key == "since" && (in >> owner.since_unix)) ++fields;
  }
  if (fields != 4) return std::nullopt;
  return owner;
}

// Why a claim is abandoned, or "" when it is live.
std::string abandonment(const ClaimInfo& claim, bool parsed, double timeout_seconds, const std::string& this_host) {
  const auto age = static_cast<long long>(claim.heartbeat_age_seconds);
  if (claim.heartbeat_age_seconds > timeout_seconds)
    return "no heartbeat for " + std::to_string(age) + " s (timeout " + std::to_string(static_cast<long long>(timeout_seconds)) + " s)";
  if (!parsed || claim.owner.host != this_host) return "";
  // On the owner's own host a dead process is known at once, without waiting for the timeout.
  if (process_is_gone(claim.owner.pid))
    return "process " + std::to_string(claim.owner.pid) + " is gone";
  const std::uint64_t start = process_start_of(claim.owner.pid);
  if (start != 0 && claim.owner.process_start != 0 && start != claim.owner.process_start)
    return "process " + std::to_string(claim.owner.pid) + " is gone (its pid is reused)";
  return "";
}

// Creates `file` with `contents` so that exactly one of any number of racing
// creators succeeds: the contents go to a private name first and link() gives
// them the public name only if it is free. On NFS a lost reply can make a
// successful link() report an error; the private file's link count tells.
bool create_exclusively(const fs::path& file, const std::string& contents) {
  const fs::path temporary = file.parent_path() / temporary_file_name(file.filename().string(), "");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw OutputError(located_message(file.string(), "", "cannot create the claim file"));
    }
  }
  const int linked = ::link(temporary.c_str(), file.c_str());
  const int link_error = errno;
  bool created = linked == 0;
  if (!created && link_error != EEXIST) {
    struct stat info {};
    created = ::stat(temporary.c_str(), &info) == 0 && info.st_nlink == 2;
  }
  std::error_code ignored;
  fs::remove(temporary, ignored);
  if (!created && link_error != EEXIST)
    throw OutputError(located_message(file.string(), "", std::string("cannot create the claim file: ") + std::strerror(link_error)));
  return created;
}

// Claims removed when the process is told to stop (SIGTERM from scancel or a
// shutdown, SIGINT, SIGHUP), so other workers need not wait for the timeout.
// A signal handler can only reach static storage, hence this one process-wide
// table; it holds fixed-size copies of the paths and is used with atomics only.
class ClaimsOnSignal {
 public:
  static ClaimsOnSignal& instance() {
    static ClaimsOnSignal table;
    return table;
  }
  // Installs the handlers once, for signals nobody else handles.
  void install() {
    if (installed_.exchange(true)) return;
    for (const int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
      struct sigaction current {};
      if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
      struct sigaction action {};
      action.sa_handler = &ClaimsOnSignal::on_signal;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal_number, &action, nullptr);
    }
  }
  void add(const fs::path& file) {
    const std::string& text = file.native();
    if (text.size() >= kPathBytes) return;  // such a claim waits for its timeout
    for (Slot& slot : slots_) {
      bool expected = false;
      if (!slot.busy.compare_exchange_strong(expected, true)) continue;
      std::memcpy(slot.path, text.c_str(), text.size() + 1);
      slot.armed.store(true);
      return;
    }
  }
  void remove(const fs::path& file) {
    for (Slot& slot : slots_)
      if (slot.armed.load() && file.native() == slot.path) {
        slot.armed.store(false);
        slot.busy.store(false);
      }
  }

 private:
  static constexpr std::size_t kPathBytes = 4096;
  struct Slot {
    std::atomic<bool> busy{false}, armed{false};
    char path[kPathBytes] = {};
  };
  static void on_signal(int signal_number) {
    for (Slot& slot : instance().slots_)
      if (slot.armed.load()) ::unlink(slot.path);
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
  }
  std::atomic<bool> installed_{false};
  Slot slots_[16];  // a worker holds one or two claims at a time
};

}  // namespace

ClaimOwner current_claim_owner() {
  ClaimOwner owner;
  owner.host = short_host_name();
  owner.pid = static_cast<long>(::getpid());
  owner.process_start = process_start_of(owner.pid);
  owner.since_unix = static_cast<std::int64_t>(std::time(nullptr));
  return owner;
}

std::string format_utc_time(std::int64_t unix_seconds) {
  const auto time = static_cast<std::time_t>(unix_seconds);
  struct tm utc {};
  ::gmtime_r(&time, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

fs::path claim_file_of(const fs::path& frame_file, int generation) {
  fs::path file = frame_file;
  file += std::string(kClaimSuffix);
  if (generation > 0) file += std::string(".").append(std::to_string(generation));
  return file;
}

bool is_claim_file_name(const std::string& name) {
  if (name.find(".claim.tmp-") != std::string::npos) return true;
  const auto at = name.rfind(kClaimSuffix);
  if (at == std::string::npos) return false;
  const std::string rest = name.substr(at + kClaimSuffix.size());
  return rest.empty() || (rest.size() > 1 && rest[0] == '.' && std::all_of(rest.begin() + 1, rest.end(), ::isdigit));
}

std::optional<ClaimInfo> read_claim(const fs::path& frame_file, double timeout_seconds) {
  // Generations only grow while a frame is being rendered; its owner removes them lowest first.
  int newest = -1;
  struct stat info {};
  for (int generation = 0; ::stat(claim_file_of(frame_file, generation).c_str(), &info) == 0; ++generation) newest = generation;
  if (newest < 0) return std::nullopt;
  ClaimInfo claim;
  claim.file = claim_file_of(frame_file, newest);
  claim.generation = newest;
  if (::stat(claim.file.c_str(), &info) != 0) return std::nullopt;  // released meanwhile
  claim.heartbeat_age_seconds = std::max(0.0, seconds_since(info.st_mtim));
  const std::optional<ClaimOwner> owner = parse_claim(claim.file);
  if (owner) claim.owner = *owner;
  claim.why_abandoned = abandonment(claim, owner.has_value(), timeout_seconds, short_host_name());
  claim.abandoned = !claim.why_abandoned.empty();
  return claim;
}

HeldClaim::HeldClaim(FrameClaims& claims, fs::path frame_file, fs::path file, int generation)
    : claims_(claims), frame_file_(std::move(frame_file)), file_(std::move(file)), generation_(generation) {}

HeldClaim::~HeldClaim() { claims_.release(frame_file_, file_, generation_); }

FrameClaims::FrameClaims(double timeout_seconds)
    : timeout_seconds_(timeout_seconds), owner_(current_claim_owner()), heartbeat_([this] { heartbeat_loop(); }) {
  ClaimsOnSignal::instance().install();
}

FrameClaims::~FrameClaims() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  heartbeat_.join();
}

double FrameClaims::heartbeat_seconds() const { return std::clamp(timeout_seconds_ / 6.0, 0.2, 30.0); }

ClaimAttempt FrameClaims::try_claim(const fs::path& frame_file) {
  ClaimAttempt attempt;
  ClaimOwner owner = owner_;
  owner.since_unix = static_cast<std::int64_t>(std::time(nullptr));
  // Each failed create means another worker just claimed (or took over) the frame: look again.
  for (int tries = 0; tries < 4; ++tries) {
    const std::optional<ClaimInfo> current = read_claim(frame_file, timeout_seconds_);
    if (current && !current->abandoned) {
      attempt.other = current;
      return attempt;
    }
    const int generation = current ? current->generation + 1 : 0;
    const fs::path file = claim_file_of(frame_file, generation);
    if (create_exclusively(file, claim_text(owner))) {
      {
        const std::lock_guard lock(mutex_);
        held_.insert(file);
        ClaimsOnSignal::instance().add(file);
      }
      attempt.held.reset(new HeldClaim(*this, frame_file, file, generation));
      attempt.taken_over = current;
      return attempt;
    }
  }
  attempt.other = read_claim(frame_file, timeout_seconds_);
  return attempt;
}

void FrameClaims::release(const fs::path& frame_file, const fs::path& file, int generation) {
  {
    const std::lock_guard lock(mutex_);
    held_.erase(file);
    ClaimsOnSignal::instance().remove(file);
  }
  // Abandoned generations first, our own last: a reader never sees the frame unclaimed while an older claim stands.
  std::error_code ignored;
  for (int older = 0; older < generation; ++older) fs::remove(claim_file_of(frame_file, older), ignored);
  fs::remove(file, ignored);
}

void FrameClaims::heartbeat_loop() {
  const auto interval = std::chrono::duration<double>(heartbeat_seconds());
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, interval, [this] { return stopping_; });
    if (stopping_) break;
    for (const fs::path& file : held_) ::utimensat(AT_FDCWD, file.c_str(), nullptr, 0);  // now; a vanished file is ignored
  }
}

}  // namespace camanim
