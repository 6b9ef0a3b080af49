// The join chain around a player's client cycle: wait for join_after, run, create signal_file after N thinks.
#include "keepaway_agent/runner.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace keepaway {
namespace {

void wait_for_turn(const RunOptions& options) {
  const auto limit = std::chrono::steady_clock::now() + options.join_wait_limit;
  while (!std::filesystem::exists(options.join_after)) {
    if (options.stop && options.stop->load()) return;
    if (std::chrono::steady_clock::now() > limit) {
      throw std::runtime_error("--join-after: " + options.join_after.string() + " did not appear within " +
                               std::to_string(options.join_wait_limit.count()) + " ms (did the previous player join?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(options.join_delay);
}

}  // namespace

RunEnd run_player(KeepawayPlayer& player, const RunOptions& options, spdlog::logger& log) {
  if (!options.join_after.empty()) {
    wait_for_turn(options);
    if (options.stop && options.stop->load()) return RunEnd::kStopped;
  }
  auto& client = player.client;
  int thinks = 0;  // read by the observer below until run() returns
  bool signalled = false;
  if (!options.signal_file.empty()) {
    client.set_observer([&](const rcss::protocol::Message& m, const rcss::client::WorldModel& wm) {
      if (signalled || !client.connected() || !std::holds_alternative<rcss::protocol::Think>(m) ||
          ++thinks < options.signal_after_thinks)
        return;
      signalled = true;
      if (wm.time() > 0) {
        log.warn(
            "the next player joins after kick-off (game time {}): its see timer is not where the join chain puts it",
            wm.time());
      }
      std::ofstream(options.signal_file) << thinks << "\n";
      if (!std::filesystem::exists(options.signal_file)) {
        throw std::runtime_error("--signal-join: cannot create " + options.signal_file.string());
      }
    });
  }
  rcss::client::RunControl control;
  control.stop = options.stop;
  control.max_decisions = options.max_cycles;
  rcss::client::RunResult result;
  try {
    result = client.run(control);
  } catch (...) {
    client.set_observer(nullptr);  // it refers to this frame
    throw;
  }
  client.set_observer(nullptr);
  using Reason = rcss::client::RunResult::Reason;
  switch (result.reason) {
    case Reason::kNoReply:
    case Reason::kRefused: throw std::runtime_error(result.message);
    case Reason::kStopped: return RunEnd::kStopped;
    case Reason::kCycleLimit: return RunEnd::kCycleLimit;
    case Reason::kServerGone:
    case Reason::kChannelClosed: break;
  }
  return RunEnd::kServerGone;
}

}  // namespace keepaway
