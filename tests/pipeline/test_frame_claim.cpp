// Frame claims on a shared folder: exclusive creation among racing workers,
// live claims respected, abandoned ones (stale heartbeat, dead process) taken
// over by exactly one worker, release cleaning every generation, heartbeats.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "camanim/pipeline/farm_slurm.hpp"
#include "camanim/pipeline/frame_claim.hpp"
#include "camanim/pipeline/shot_status.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "support/lcg.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

// A claim as another worker would have left it, with its heartbeat `age` ago.
void plant_claim(const fs::path& claim_file, const std::string& host, long pid, std::chrono::seconds age) {
  std::ofstream(claim_file) << "camanim frame claim\nhost " << host << "\npid " << pid << "\nprocess_start 1\nsince 1700000000\n";
  fs::last_write_time(claim_file, fs::file_time_type::clock::now() - age);
}

// A pid that belonged to a process of this host that has exited.
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return static_cast<long>(child);
}

std::size_t claim_files_in(const fs::path& folder) {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) count += is_claim_file_name(entry.path().filename().string()) ? 1 : 0;
  return count;
}

}  // namespace

TEST_CASE("claims: a claim is exclusive while held and gone once released", "[unit][farm]") {
  const TempFolder folder("claim_basic");
  const fs::path frame = folder / "frame_0003.png";
  FrameClaims mine(60.0), theirs(60.0);
  {
    ClaimAttempt first = mine.try_claim(frame);
    REQUIRE(first.held);
    CHECK(first.held->file() == folder / "frame_0003.png.claim");
    CHECK_FALSE(first.taken_over);
    const ClaimAttempt second = theirs.try_claim(frame);  // a live process of this host holds it
    CHECK_FALSE(second.held);
    REQUIRE(second.other);
    CHECK(second.other->owner.pid == static_cast<long>(::getpid()));
    CHECK_FALSE(second.other->abandoned);
    const std::optional<ClaimInfo> seen = read_claim(frame, 60.0);
    REQUIRE(seen);
    CHECK(seen->owner.host == current_claim_owner().host);
    CHECK(seen->heartbeat_age_seconds < 30.0);
  }
  CHECK(claim_files_in(folder.path) == 0);  // released, no temporaries either
  CHECK_FALSE(read_claim(frame, 60.0));
  CHECK(theirs.try_claim(frame).held);
}

TEST_CASE("claims: racing workers create each claim exactly once", "[unit][farm]") {
  const TempFolder folder("claim_race");
  constexpr int kFrames = 40, kWorkers = 4;
  std::vector<std::unique_ptr<FrameClaims>> workers;
  for (int w = 0; w < kWorkers; ++w) workers.push_back(std::make_unique<FrameClaims>(60.0));
  std::vector<std::vector<std::unique_ptr<HeldClaim>>> held(kWorkers);
  std::atomic<int> go{0};
  std::vector<std::thread> threads;
  for (int w = 0; w < kWorkers; ++w)
    threads.emplace_back([&, w] {
      go.fetch_add(1);
      while (go.load() < kWorkers) std::this_thread::yield();
      for (int f = 0; f < kFrames; ++f) {
        ClaimAttempt attempt = workers[w]->try_claim(folder / ("frame_" + std::to_string(f) + ".png"));
        if (attempt.held) held[w].push_back(std::move(attempt.held));
      }
    });
  for (std::thread& thread : threads) thread.join();
  std::size_t total = 0;
  for (const auto& claims : held) total += claims.size();
  CHECK(total == kFrames);  // every frame claimed, none twice
  CHECK(claim_files_in(folder.path) == kFrames);
  held.clear();
  CHECK(claim_files_in(folder.path) == 0);
}

TEST_CASE("claims: a stale heartbeat from another host is taken over, a fresh one respected", "[unit][farm]") {
  const TempFolder folder("claim_takeover");
  const fs::path stale = folder / "frame_0001.png", fresh = folder / "frame_0002.png";
  plant_claim(claim_file_of(stale), "elsewhere", 4242, std::chrono::seconds(3600));
  plant_claim(claim_file_of(fresh), "elsewhere", 4243, std::chrono::seconds(5));
  FrameClaims claims(120.0);

  const std::optional<ClaimInfo> judged = read_claim(stale, 120.0);
  REQUIRE(judged);
  CHECK(judged->abandoned);
  CHECK(judged->why_abandoned.find("no heartbeat for 3600 s (timeout 120 s)") == 0);
  {
    ClaimAttempt attempt = claims.try_claim(stale);
    REQUIRE(attempt.held);
    REQUIRE(attempt.taken_over);
    CHECK(attempt.taken_over->owner.name() == "elsewhere:4242");
    CHECK(attempt.held->generation() == 1);
    CHECK(fs::exists(folder / "frame_0001.png.claim.1"));
    // A second worker judging the same stale claim now finds the new generation, live.
    FrameClaims late(120.0);
    const ClaimAttempt again = late.try_claim(stale);
    CHECK_FALSE(again.held);
    REQUIRE(again.other);
    CHECK(again.other->generation == 1);
  }
  CHECK_FALSE(fs::exists(claim_file_of(stale)));  // the abandoned generation goes with ours
  CHECK_FALSE(fs::exists(claim_file_of(stale, 1)));

  const ClaimAttempt respected = claims.try_claim(fresh);
  CHECK_FALSE(respected.held);
  REQUIRE(respected.other);
  CHECK(respected.other->owner.name() == "elsewhere:4243");
  CHECK(fs::exists(claim_file_of(fresh)));
}

TEST_CASE("claims: a claim of a process gone from this host is abandoned at once", "[unit][farm]") {
  const TempFolder folder("claim_dead");
  const fs::path frame = folder / "frame_0000.png";
  const long pid = dead_pid();
  plant_claim(claim_file_of(frame), current_claim_owner().host, pid, std::chrono::seconds(0));
  const std::optional<ClaimInfo> judged = read_claim(frame, 1e6);
  REQUIRE(judged);
  CHECK(judged->abandoned);
  CHECK(judged->why_abandoned == "process " + std::to_string(pid) + " is gone");
  FrameClaims claims(1e6);
  CHECK(claims.try_claim(frame).held);
}

TEST_CASE("claims: an unreadable claim counts as live until its heartbeat is stale", "[unit][farm]") {
  const TempFolder folder("claim_garbage");
  const fs::path frame = folder / "frame_0000.png";
  std::ofstream(claim_file_of(frame)) << "not a claim";
  CHECK_FALSE(read_claim(frame, 60.0)->abandoned);
  fs::last_write_time(claim_file_of(frame), fs::file_time_type::clock::now() - std::chrono::seconds(120));
  CHECK(read_claim(frame, 60.0)->abandoned);
}

TEST_CASE("claims: held claims keep a fresh heartbeat", "[unit][farm]") {
  const TempFolder folder("claim_heartbeat");
  const fs::path frame = folder / "frame_0000.png";
  FrameClaims claims(1.2);  // heartbeat every 0.2 s
  CHECK(claims.heartbeat_seconds() == Approx(0.2));
  const ClaimAttempt attempt = claims.try_claim(frame);
  REQUIRE(attempt.held);
  fs::last_write_time(attempt.held->file(), fs::file_time_type::clock::now() - std::chrono::seconds(1000));
  // Wait for the heartbeat thread without timing it: it must come within a generous bound.
  for (int i = 0; i < 200 && read_claim(frame, 1e6)->heartbeat_age_seconds > 100.0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(read_claim(frame, 1e6)->heartbeat_age_seconds < 100.0);
  FrameClaims other(1.2);
  CHECK_FALSE(other.try_claim(frame).held);
}

TEST_CASE("claims: claim file names", "[unit][farm]") {
  CHECK(claim_file_of("out/frame_0007.png") == fs::path("out/frame_0007.png.claim"));
  CHECK(claim_file_of("out/frame_0007.png", 2) == fs::path("out/frame_0007.png.claim.2"));
  CHECK(is_claim_file_name("frame_0007.png.claim"));
  CHECK(is_claim_file_name("frame_0007.png.claim.12"));
  CHECK(is_claim_file_name(".frame_0007.png.claim.tmp-vm-12-0"));
  CHECK_FALSE(is_claim_file_name("frame_0007.png"));
  CHECK_FALSE(is_claim_file_name("frame_0007.png.claimx"));
  CHECK(format_utc_time(0) == "1970-01-01T00:00:00Z");
}

TEST_CASE("frame lists: format_frame_list reads back to the same frames", "[unit][farm]") {
  CHECK(format_frame_list(std::vector<int>{}).empty());
  CHECK(format_frame_list(std::vector<int>{5}) == "5");
  CHECK(format_frame_list(std::vector<int>{0, 1, 2, 3, 7, 9}) == "0-3,7,9");
  CHECK(format_frame_list(std::vector<int>{0, 10, 20, 30, 31}) == "0-30:10,31");
  CHECK(format_frame_list(std::vector<int>{4, 5}) == "4-5");
  camanim::testing::Lcg random{17};
  for (int round = 0; round < 200; ++round) {
    std::vector<int> frames;
    for (int frame = 0; frame < 300; ++frame)
      if (random.next() < 0.3 + 0.6 * static_cast<double>(round % 3) / 2.0) frames.push_back(frame);
    if (frames.empty()) continue;
    INFO(format_frame_list(frames));
    CHECK(parse_frame_list(format_frame_list(frames), 300) == frames);
  }
}

TEST_CASE("farm: chunks cover the frames in order, and shell words survive quoting", "[unit][farm]") {
  const std::vector<int> frames = {0, 1, 2, 3, 4, 5, 6, 8, 10, 12};
  CHECK(chunk_frame_lists(frames, 4) == std::vector<std::string>{"0-3", "4-6,8", "10,12"});
  CHECK(chunk_frame_lists(frames, 100) == std::vector<std::string>{"0-6,8-12:2"});
  CHECK(shell_quote("out/frame_####.png") == "'out/frame_####.png'");
  CHECK(shell_quote("--spp=4") == "--spp=4");
  CHECK(shell_quote("it's") == "'it'\\''s'");
  CHECK(shell_quote("") == "''");
}
