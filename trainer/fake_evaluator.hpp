// FakeEvaluator: a deterministic stand-in for matches, episode durations a smooth function of the genes plus
// seeded noise; for GA tests and dry runs (`--evaluator fake`).
#pragma once

#include "trainer/evaluator.hpp"

namespace trainer {

/// Duration of each episode = base_s + span_s * max(0, 1 - mean((g - target)^2)) + N(0, noise_s) clamped >= 0.1 s,
/// with the noise drawn from a stream seeded by the request's seed; the ideal genome scores base + span.
class FakeEvaluator final : public Evaluator {
 public:
  struct Options {
    double base_s = 3.0;   ///< duration of the worst genome, s
    double span_s = 20.0;  ///< extra duration of the ideal genome, s
    double target = 0.5;   ///< the ideal value of every gene
    double noise_s = 1.0;  ///< standard deviation of per-episode noise, s
  };
  FakeEvaluator() = default;
  explicit FakeEvaluator(Options options) : options_(options) {}
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override;
  std::string name() const override { return "fake"; }
  /// Noise-free expected duration of a genome, s.
  double expected_duration_s(const Genome& genome) const;

 private:
  Options options_{};
};

}  // namespace trainer
