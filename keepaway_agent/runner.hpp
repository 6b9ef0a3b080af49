// Runs a KeepawayAgent over a datagram channel until the server goes away, a cycle limit, or a stop request.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>

#include <spdlog/logger.h>

#include "keepaway_agent/agent.hpp"
#include "rcss_client/net/datagram_channel.hpp"

namespace keepaway {

/// Loop limits.
struct RunOptions {
  std::chrono::milliseconds server_silence{5000};  ///< no datagram this long after play started: the server went away
  long max_cycles = -1;                            ///< stop after this many cycles acted (-1: no limit)
  const std::atomic<bool>* stop = nullptr;         ///< set from a signal handler to stop cleanly
};

/// Why the loop ended.
enum class RunEnd { kServerGone, kCycleLimit, kStopped };

/// Sends the init, then receives, updates and answers until the end. Throws rcss::client::NoReplyError when the
/// server never answered and std::runtime_error when the init was refused.
RunEnd run_agent(KeepawayAgent& agent, rcss::client::DatagramChannel& channel, const RunOptions& options,
                 spdlog::logger& log);

}  // namespace keepaway
