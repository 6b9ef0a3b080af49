// InProcessEvaluator: the trainer's Evaluator over InProcessMatch, independent matches on --jobs threads.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "trainer/evaluator.hpp"
#include "trainer/genome.hpp"

namespace trainer::inprocess {

/// Settings of the in-process evaluator.
struct InProcessEvaluatorOptions {
  GenomeLayout layout;                   ///< network shape of the genomes (and n keepers vs t takers)
  int jobs = 1;                          ///< matches in parallel (threads), 1..256
  std::vector<std::string> server_args;  ///< extra server::name=value tokens, after the classic set-up
  bool paired_episodes = false;          ///< MatchOptions::paired_episodes for every match
  int join_cycles = 0;                   ///< MatchOptions::join_cycles for every match (0..1000 or kSeededJoinGaps)
};

/// Plays each request as one InProcessMatch seeded with request.seed; keepers use the genome's network (no
/// file is written), takers are hand-coded. A result depends only on the genome and the seed.
class InProcessEvaluator final : public Evaluator {
 public:
  /// Throws std::invalid_argument on bad options. `logger` (may be null) gets one line per batch.
  InProcessEvaluator(InProcessEvaluatorOptions options, std::shared_ptr<spdlog::logger> logger);
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override;
  std::string name() const override { return "inprocess"; }
  const InProcessEvaluatorOptions& options() const { return options_; }
  /// One request in the calling thread (what each worker does). Throws EvaluationError.
  EvalResult evaluate_one(const EvalRequest& request) const;

 private:
  InProcessEvaluatorOptions options_;
  std::shared_ptr<spdlog::logger> log_;
};

}  // namespace trainer::inprocess
