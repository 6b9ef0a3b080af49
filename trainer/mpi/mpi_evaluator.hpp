// MpiEvaluator (rank 0): hands evaluation requests out in small batches to every rank's threads, its own included,
// and gathers the durations; a result depends only on its request, so any number of ranks gives the same numbers.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include "trainer/evaluator.hpp"
#include "trainer/mpi/batch_pool.hpp"
#include "trainer/mpi/mpi_session.hpp"

namespace trainer::mpi {

struct MpiEvaluatorOptions {
  int jobs = 1;             ///< threads per rank
  int batch_requests = 1;   ///< requests per handed-out batch (a request is one match)
  double timeout_s = 600;   ///< a worker with work in hand that sends nothing for this long stops the run
  double share_log_s = 60;  ///< at most this often a line with every rank's share of the work so far
};

/// Work done by one rank so far.
struct RankShare {
  int rank = 0;
  std::string host;
  long batches = 0;
  long episodes = 0;
  double busy_s = 0.0;
};

class MpiEvaluator final : public Evaluator {
 public:
  /// `session` null: this rank's threads only (no launcher). `worker_config` is sent to every worker, which builds
  /// its evaluator from it; `local` plays rank 0's share and must allow concurrent one-request calls.
  MpiEvaluator(MpiSession* session, MpiEvaluatorOptions options, const nlohmann::json& worker_config,
               std::shared_ptr<Evaluator> local, std::shared_ptr<spdlog::logger> logger);
  ~MpiEvaluator() override;
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override;
  std::string name() const override { return "mpi"; }
  const std::vector<RankShare>& shares() const { return shares_; }
  /// Rank 0's own time per handed-out batch in the last evaluate() call (sending, receiving, decoding), s.
  double last_dispatch_s_per_batch() const { return last_dispatch_s_per_batch_; }

 private:
  void log_shares_(bool force);

  MpiSession* session_;
  MpiEvaluatorOptions options_;
  std::shared_ptr<Evaluator> local_;
  std::shared_ptr<spdlog::logger> log_;
  int id_ = 0;
  std::uint64_t calls_ = 0;
  std::unique_ptr<BatchPool> pool_;
  std::vector<RankShare> shares_;  ///< index = rank
  std::chrono::steady_clock::time_point last_share_log_;
  double last_dispatch_s_per_batch_ = 0.0;
};

}  // namespace trainer::mpi
