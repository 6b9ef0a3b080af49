// The receive loop of keepaway_player: init, then datagram in, datagrams out, with a silence timeout.
#include "keepaway_agent/runner.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace keepaway {

RunEnd run_agent(KeepawayAgent& agent, rcss::client::DatagramChannel& channel, const RunOptions& options,
                 spdlog::logger& log) {
  if (!options.join_after.empty()) {
    const auto limit = std::chrono::steady_clock::now() + options.join_wait_limit;
    while (!std::filesystem::exists(options.join_after)) {
      if (options.stop && options.stop->load()) return RunEnd::kStopped;
      if (std::chrono::steady_clock::now() > limit) {
        throw std::runtime_error("--join-after: " + options.join_after.string() + " did not appear within " +
                                 std::to_string(options.join_wait_limit.count()) +
                                 " ms (did the previous player join?)");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(options.join_delay);
  }
  channel.send(agent.init_command());
  int thinks = 0;
  bool signalled = options.signal_file.empty();
  std::string in;
  std::vector<std::string> out;
  auto last_heard = std::chrono::steady_clock::now();
  constexpr auto kPoll = std::chrono::milliseconds(200);
  while (true) {
    if (options.stop && options.stop->load()) return RunEnd::kStopped;
    if (options.max_cycles >= 0 && agent.stats().cycles_acted >= options.max_cycles) return RunEnd::kCycleLimit;
    if (!channel.is_open()) {
      log.info("the server closed the connection");
      return RunEnd::kServerGone;
    }
    if (!channel.receive(in, kPoll)) {
      if (std::chrono::steady_clock::now() - last_heard > options.server_silence) {
        if (!agent.initialised()) {
          throw std::runtime_error("no reply from the server to " + agent.init_command() + " within " +
                                   std::to_string(options.server_silence.count()) + " ms");
        }
        log.info("no message from the server for {} ms: it went away", options.server_silence.count());
        return RunEnd::kServerGone;
      }
      continue;
    }
    last_heard = std::chrono::steady_clock::now();
    if (!agent.initialised() && in.starts_with("(error")) {
      throw std::runtime_error("the server refused the connection: " + in);
    }
    out.clear();
    agent.on_datagram(in, out);
    for (const auto& d : out) channel.send(d);
    if (!signalled && agent.initialised() && in.starts_with("(think)") && ++thinks >= options.signal_after_thinks) {
      signalled = true;
      if (agent.world().time() > 0) {
        log.warn(
            "the next player joins after kick-off (game time {}): its see timer is not where the join chain "
            "puts it",
            agent.world().time());
      }
      std::ofstream(options.signal_file) << thinks << "\n";
      if (!std::filesystem::exists(options.signal_file)) {
        throw std::runtime_error("--signal-join: cannot create " + options.signal_file.string());
      }
    }
  }
}

}  // namespace keepaway
