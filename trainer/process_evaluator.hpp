// ProcessEvaluator: one match per evaluation, a server (minisim or any rcssserver-compatible binary) in synchronous
// keepaway mode plus keeper and taker processes, the fitness read from the server's .kwy log.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "trainer/evaluator.hpp"

namespace trainer {

/// How the evaluator makes the players connect in order (keepers first, by number; the side decides the role).
enum class ConnectWait {
  kSockets,  ///< wait until the server's UDP port is bound and it has opened one socket per connected player
  kGap,      ///< only wait launch_gap_ms between launches
};

/// Who kicks the match off, and whether the synchronous clock is held while the players join.
enum class Kickoff {
  /// minisim: the evaluator connects as the trainer first with (eye on); its pending (done) holds the synchronous
  /// clock while the players join one by one (each waited for), then (start), (eye off), (done). No cycle runs
  /// before all have joined, so a result depends only on the genome and the seed (the in-process evaluator's).
  kHeld,
  /// the evaluator connects as the offline coach once every player has joined and sends (start). For rcssserver,
  /// which waits at most 1.25 s for a trainer's (done) and so cannot be held.
  kTrainer,
  kServer,  ///< the server kicks off by itself (e.g. --server-arg server::keepaway_start=1)
};

/// "held", "trainer" or "server".
std::string kickoff_name(Kickoff kickoff);
/// The Kickoff named `name`; throws std::invalid_argument naming the allowed values.
Kickoff kickoff_from_name(const std::string& name);

/// Settings of the process evaluator.
struct ProcessEvaluatorOptions {
  std::vector<std::string> server_cmd{"minisim"};          ///< program and its own leading arguments
  std::vector<std::string> player_cmd{"keepaway_player"};  ///< program and its own leading arguments
  std::vector<std::string> server_args;  ///< extra server tokens, after the classic set-up (so they override it)
  bool minisim_flags = true;             ///< pass minisim's `--max-episodes N --seed S` (off for a real rcssserver)
  int jobs = 1;                          ///< matches in parallel
  double match_timeout_s = 0.0;          ///< per attempt; 0 = 60 s + 10 s per episode
  std::filesystem::path work_dir;        ///< match directories are created here
  bool keep_logs = false;                ///< keep the directories of successful matches too
  int keepers = 3;
  int takers = 2;
  std::string keeper_team = "keepers";
  std::string taker_team = "takers";
  std::string taker_policy = "hand";
  ConnectWait connect_wait = ConnectWait::kSockets;
  Kickoff kickoff = Kickoff::kHeld;  ///< kHeld needs minisim_flags (minisim)
  int launch_gap_ms = 20;            ///< pause between launches, ms
  /// Thinks between one player's join and the next's (EvaluatorSettings::join_cycles): held, the trainer releases
  /// that many cycles after each join; otherwise the players join in a chain (keepaway_player --join-after,
  /// --signal-join). 0: every player as soon as the previous one is in.
  int join_cycles = 0;
  double connect_timeout_s = 5.0;  ///< longest wait for one connection (then go on), s
  /// Writes the keepers' policy file for a genome (required).
  std::function<void(const Genome&, const std::filesystem::path&)> write_policy;
};

/// Spawns matches as processes, `jobs` at a time. A crashed or hung attempt is retried once (new ports, new
/// directory); a second failure throws EvaluationError naming the match and both log directories. Server and
/// players are seeded from the request's seed as the in-process evaluator's match is (match_seeds.hpp).
class ProcessEvaluator final : public Evaluator {
 public:
  /// Throws std::invalid_argument on bad options.
  ProcessEvaluator(ProcessEvaluatorOptions options, std::shared_ptr<spdlog::logger> logger);
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override;
  std::string name() const override { return "process"; }
  const ProcessEvaluatorOptions& options() const { return options_; }

  /// The server command line of one match (tokens of the classic keepaway set-up; with kHeld also minisim's
  /// --synch-timeout-ms of the attempt's timeout, so no cycle ever goes on without a client's (done)).
  std::vector<std::string> server_command(const EvalRequest& request, const std::vector<int>& ports,
                                          const std::filesystem::path& log_dir) const;
  /// The player command line of player `index` (0-based, keepers first) of one match; a join chain's files go
  /// beside `policy`.
  std::vector<std::string> player_command(const EvalRequest& request, int index, int player_port,
                                          const std::filesystem::path& policy) const;
  /// Thinks after player i's join before player i + 1 joins (keepaway::match_join_gaps of the request's seed).
  std::vector<int> join_gaps(const EvalRequest& request) const;
  /// Seconds one attempt of `request` may take: match_timeout_s, or 60 + 10 per episode.
  double attempt_timeout_s(const EvalRequest& request) const;

 private:
  struct Attempt {
    bool ok = false;
    std::vector<double> durations_s;
    std::string failure;  ///< what went wrong, when !ok
  };
  Attempt run_attempt_(const EvalRequest& request, const std::filesystem::path& dir) const;
  EvalResult run_match_(const EvalRequest& request) const;

  ProcessEvaluatorOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  double cycle_s_ = 0.1;  ///< from the server tokens' simulator_step
};

}  // namespace trainer
