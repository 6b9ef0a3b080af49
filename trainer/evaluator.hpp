// Evaluator interface: play episodes for a batch of genomes and return each one's episode durations.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "trainer/genome.hpp"

namespace trainer {

/// One evaluation: play `episodes` episodes with the keepers driven by `genome`.
struct EvalRequest {
  const Genome* genome = nullptr;
  int episodes = 0;        ///< episodes to play (>= 1)
  std::uint64_t seed = 0;  ///< seed of the match (server and players derive theirs from it)
  std::string label;       ///< names the evaluation in logs and errors, e.g. "g3-i17-nd"
  /// Non-empty: the keepers play this policy ("hand", "random", "hold", "nn:FILE") and `genome` is not used; for
  /// benchmarks beside the genomes. Evaluators of real matches support it; the fake one refuses it.
  std::string keeper_policy{};  // {}: brace-initialised requests may leave it out (-Wmissing-field-initializers)
};

/// Durations of the episodes of one evaluation.
struct EvalResult {
  std::vector<double> durations_s;  ///< one per episode, s, in play order
};

/// An evaluation that could not be completed (after its retries); what() names the match and its logs.
class EvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Plays matches for genomes. Implementations: ProcessEvaluator (spawns a server and players), FakeEvaluator
/// (fitness a function of the genes), and an in-process evaluator (issue 6).
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  /// Evaluates every request; result i belongs to request i and has exactly requests[i].episodes durations.
  /// Throws EvaluationError when a match cannot be played. Must not depend on batch order for determinism.
  virtual std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) = 0;
  /// Short name for logs ("process", "fake", ...).
  virtual std::string name() const = 0;
};

}  // namespace trainer
