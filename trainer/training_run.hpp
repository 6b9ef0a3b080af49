// TrainingRun: drives ThreePhaseGa over a run directory (checkpoint and CSV after every step, progress lines,
// the best policy with provenance, the learning curve), for new runs and `--resume`.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include "trainer/evaluator_factory.hpp"
#include "trainer/ga_config.hpp"
#include "trainer/ga_state.hpp"

namespace trainer {

/// Everything a run needs besides its state.
struct RunSpec {
  std::filesystem::path dir;  ///< run directory (--out / --resume)
  GaConfig ga;
  EvaluatorSettings evaluator;
  std::string command;                ///< the command line, for provenance
  std::filesystem::path plot_script;  ///< scripts/plot_learning_curve (empty: no plot)
  int stop_after_generation = -1;     ///< exit after checkpointing this generation (-1: run to the end)
  /// Builds the evaluator instead of make_evaluator when set (the trainer sets trainer::inprocess::evaluator_factory,
  /// which builds every kind).
  std::function<std::unique_ptr<Evaluator>(const EvaluatorSettings&, const GenomeLayout&,
                                           std::shared_ptr<spdlog::logger>)>
      evaluator_factory;
};

/// Spec and state of the run in `dir` (from its checkpoint); throws std::runtime_error naming the file.
std::pair<RunSpec, GaState> load_run(const std::filesystem::path& dir);

/// One run over a directory.
class TrainingRun {
 public:
  TrainingRun(RunSpec spec, std::shared_ptr<spdlog::logger> logger);
  /// Starts a new run; throws std::runtime_error when the directory already holds a checkpoint.
  GaState start_state() const;
  /// Runs from `state` until done (or the stop generation); returns true when the run finished.
  bool run(GaState& state);
  const RunSpec& spec() const { return spec_; }

 private:
  void after_step_(GaState& state, double step_wall_s);
  void finish_(const GaState& state);
  /// The final benchmark's results (EvaluatorSettings::final_episodes), one per server.
  nlohmann::json final_benchmark_(const Individual& best) const;
  std::unique_ptr<Evaluator> build_evaluator_(const EvaluatorSettings& settings) const;

  RunSpec spec_;
  std::shared_ptr<spdlog::logger> log_;
  double evolution_wall_s_ = 0.0;  ///< wall time of the generations run by this process
  int evolution_steps_ = 0;
  double episode_wall_s_ = 0.0;  ///< wall time per episode measured in this process
};

}  // namespace trainer
