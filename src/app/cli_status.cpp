// `camanim status SCENE PATH -o PATTERN [render options]`: is the shot complete?
// Each frame done, stale, missing, claimed or abandoned; what is left as a --frames list.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli_common.hpp"
#include "app/cli_shot_options.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/pipeline/shot_status.hpp"

namespace camanim::app {

namespace {

struct StatusOptions {
  ShotOptions shot;
  double claim_timeout = kDefaultClaimTimeoutSeconds;
  bool json = false;
  bool list = false;
};

std::string claim_text(const ClaimInfo& claim) {
  std::string text = "by " + claim.owner.name() + " since " + format_utc_time(claim.owner.since_unix) + ", heartbeat " +
                     std::to_string(static_cast<long long>(claim.heartbeat_age_seconds)) + " s ago";
  if (claim.abandoned) text += ": " + claim.why_abandoned;
  return text;
}

void print_text(const ShotStatus& status, const std::string& pattern, bool list, std::ostream& out) {
  for (const FrameStatus& frame : status.frames) {
    if (frame.state == FrameState::done && !list) continue;
    if (frame.state == FrameState::missing && !list) continue;
    out << frame_label(frame.frame) << ": " << to_string(frame.state);
    if (frame.claim) out << " " << claim_text(*frame.claim);
    if (frame.state == FrameState::stale) out << " (" << frame.file.string() << " was rendered with other inputs)";
    out << '\n';
  }
  out << pattern << ": " << count_of(status.frames.size(), "frame") << ": ";
  for (std::size_t state = 0; state < kFrameStateNames.size(); ++state)
    out << (state ? ", " : "") << status.counts[state] << ' ' << kFrameStateNames[state];
  out << '\n';
  const std::vector<int> left = status.not_done();
  if (left.empty()) out << "complete\n";
  else out << "not done: --frames " << format_frame_list(left) << '\n';
}

nlohmann::json status_json(const ShotStatus& status, const std::string& pattern) {
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t state = 0; state < kFrameStateNames.size(); ++state) counts[std::string(kFrameStateNames[state])] = status.counts[state];
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameStatus& frame : status.frames) {
    nlohmann::json entry = {{"frame", frame.frame}, {"state", to_string(frame.state)}, {"file", frame.file.string()}};
    if (frame.claim) {
      const ClaimInfo& claim = *frame.claim;
      entry["claim"] = {{"file", claim.file.string()},
                        {"host", claim.owner.host},
                        {"pid", claim.owner.pid},
                        {"since", format_utc_time(claim.owner.since_unix)},
                        {"heartbeat_age_seconds", claim.heartbeat_age_seconds}};
      if (claim.abandoned) entry["claim"]["abandoned"] = claim.why_abandoned;
    }
    frames.push_back(std::move(entry));
  }
  const std::vector<int> left = status.not_done();
  return {{"pattern", pattern},      {"frames_total", status.frames.size()}, {"complete", status.complete()},
          {"counts", counts},        {"not_done", format_frame_list(left)},  {"frames", frames}};
}

}  // namespace

void add_status_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* command = app.add_subcommand(
      "status", "Is a shot complete? Each frame done, stale, missing, claimed or abandoned, and what is left as --frames");
  add_shot_options(command, o->shot);
  add_claim_timeout_option(command, o->claim_timeout);
  command->add_flag("--json", o->json, "Print one JSON object: counts, complete, not_done and every frame's state and claim");
  command->add_flag("--list", o->list, "List every frame, done and missing ones too");
  command->footer(
      "Give the same options as to `render`: a frame is done when its file carries the fingerprint render would give "
      "it now (scene and environment contents, the settings that change pixels, the frame's camera). Stale: the file "
      "was rendered from other inputs. Claimed: a worker holds its claim; abandoned: the claim's heartbeat is older "
      "than --claim-timeout or its process is gone. Only image headers are read.\n"
      "Exit codes: 0 complete, 1 not complete, 2 bad input.");
  command->callback([o, &action] {
    action = [o] {
      apply_shot_options(o->shot);
      const ShotPlan plan(o->shot.job.shot);
      print_warnings(plan.path().warnings);
      const ShotStatus status = shot_status(plan, o->shot.job.output, o->claim_timeout);
      const std::string& pattern = o->shot.job.output.pattern;
      if (o->json) std::cout << status_json(status, pattern).dump(2) << '\n';
      else print_text(status, pattern, o->list, std::cout);
      std::cout.flush();
      if (!std::cout) throw OutputError("standard output: write failed");
      return static_cast<int>(status.complete() ? ExitCode::ok : ExitCode::check_failed);
    };
  });
}

}  // namespace camanim::app
