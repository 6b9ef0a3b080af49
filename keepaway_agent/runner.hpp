// Runs a keepaway player over UDP (PlayerClient::run) with the join chain around it: wait for the previous player,
// then release the next.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>

#include <spdlog/logger.h>

#include "keepaway_agent/agent.hpp"

namespace keepaway {

/// Loop limits.
struct RunOptions {
  long max_cycles = -1;                     ///< stop after this many cycles acted (-1: no limit)
  const std::atomic<bool>* stop = nullptr;  ///< set from a signal handler to stop cleanly
  /// Join chain (who joins when sets how the players' see timers fall against each other): wait for this file
  /// before sending the init, then join_delay more, so that the init lands in the server's pause before a think.
  std::filesystem::path join_after;
  std::chrono::milliseconds join_delay{20};
  std::chrono::milliseconds join_wait_limit{120000};
  /// After this many (think)s since joining, create signal_file: the next player's join_after.
  std::filesystem::path signal_file;
  int signal_after_thinks = 1;
};

/// Why the loop ended.
enum class RunEnd { kServerGone, kCycleLimit, kStopped };

/// Sends the init (after join_after, when set), then runs the player's cycle until the end. Throws
/// std::runtime_error when the server never answered, the init was refused or join_after never appeared.
RunEnd run_player(KeepawayPlayer& player, const RunOptions& options, spdlog::logger& log);

}  // namespace keepaway
