// ThreePhaseGa: Eker and Akin's schedule (pre-evolution, evolution, post-evolution) as resumable steps.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <spdlog/logger.h>

#include "trainer/best_list.hpp"
#include "trainer/evaluator.hpp"
#include "trainer/ga_config.hpp"
#include "trainer/ga_state.hpp"

namespace trainer {

/// The algorithm (pagmo's noun): evolve(state) runs the schedule; step(state) one unit of it, after which the
/// state can be checkpointed. Every random draw comes from the state's named streams, so a run continued from a
/// checkpoint with a deterministic evaluator repeats an uninterrupted one exactly.
class ThreePhaseGa {
 public:
  /// Called after every step with the updated state (checkpoint here).
  using StepCallback = std::function<void(const GaState&)>;

  /// `config` is validated (std::invalid_argument); the evaluator and logger must outlive the algorithm.
  ThreePhaseGa(GaConfig config, Evaluator& evaluator, std::shared_ptr<spdlog::logger> logger);

  /// The state of a new run: pre-evolution, streams from config.seed.
  GaState initial_state() const;
  /// Advances one unit: the whole pre-evolution, one generation, or the whole post-evolution.
  void step(GaState& state);
  /// Steps until done (or until `stop` returns true after a step); calls `after_step` after each.
  void evolve(GaState& state, const StepCallback& after_step = {}, const std::function<bool()>& stop = {});

  /// Children of one generation bred from `parents` (roulette, one-point crossover, Gaussian or Cauchy mutation).
  Population breed(const Population& parents, GaState& state, int generation) const;
  /// Winner of post-evolution (state.final_scores.front()); throws std::logic_error before it ran.
  static const Individual& result(const GaState& state);

  const GaConfig& config() const { return config_; }

 private:
  void pre_evolution_(GaState& state);
  /// Pre-evolution's draw, also every restart's: random genes (or around --init-policy), born in row.generation;
  /// with --screen, raced down to --population.
  void draw_start_(GaState& state, GenerationRow& row);
  /// A generation's measurement: the race (--race-episodes) or N_D episodes each.
  void measure_generation_(GaState& state, GenerationRow& row);
  /// --screen: races state.population (the drawn chromosomes) down to config.population and keeps those.
  void screen_(GaState& state, GenerationRow& row);
  /// Successive halving over state.population, every measurement cleared first: the chromosomes still in play
  /// `episodes` new ones (doubling each rung), pooled, and the better half goes on, never fewer than `keep`; the
  /// race ends with the rung that leaves `keep`. The others keep the means they had when they dropped out.
  void race_(GaState& state, GenerationRow& row, int episodes, std::size_t keep, const std::string& tag,
             spdlog::level::level_enum level);
  void generation_(GaState& state);
  void post_evolution_(GaState& state);
  /// Evaluates every one of `inds` with `episodes`, sets their fitness, counts into state and row.
  void evaluate_(Population& inds, int episodes, const char* tag, GaState& state, GenerationRow& row);

  GaConfig config_;
  Evaluator& evaluator_;
  std::shared_ptr<spdlog::logger> log_;
};

}  // namespace trainer
