// EvaluatorSettings: which evaluator a run uses and its options, as stored in checkpoints; builds the evaluator.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include "trainer/evaluator.hpp"
#include "trainer/genome.hpp"
#include "trainer/process_evaluator.hpp"

namespace trainer {

/// Options of the MPI evaluator (--evaluator mpi).
struct MpiSettings {
  int batch = 1;                    ///< requests (matches) per handed-out batch (--mpi-batch)
  double timeout_s = 600;           ///< a worker silent this long with work in hand stops the run (--mpi-timeout)
  std::string inner = "inprocess";  ///< what every rank plays: "inprocess", or "fake" (dispatch benchmarks, tests)
};

/// The evaluator of a run (--evaluator and its flags).
struct EvaluatorSettings {
  /// "process" (matches as processes), "fake" (function of the genes), "inprocess" or "mpi" (built above
  /// trainer_core, by trainer/registry).
  std::string kind = "process";
  MpiSettings mpi;                  ///< used when kind == "mpi"
  ProcessEvaluatorOptions process;  ///< used when kind == "process" (write_policy is filled by make_evaluator)
  /// Cycles (thinks) between one player's join and the next's, so the players' vision timers start at different
  /// cycles as when processes join a running server: 0..1000, or keepaway::kSeededJoinGaps (each match draws its
  /// gaps from its seed). 0: all join before the first cycle.
  int join_cycles = 0;
  /// After post-evolution the result is benchmarked against hand-coded: this many episodes per policy (0: none),
  /// over final_matches matches, in-process on minisim and, when final_rcssserver_cmd is set, on that rcssserver.
  int final_episodes = 0;
  int final_matches = 10;
  std::vector<std::string> final_rcssserver_cmd;
};

/// JSON of the settings (without the write_policy callback).
nlohmann::json to_json(const EvaluatorSettings& settings);
/// Settings from JSON; throws std::invalid_argument on unknown kinds or malformed fields.
EvaluatorSettings evaluator_settings_from_json(const nlohmann::json& j);

/// Builds the evaluator; the process evaluator writes policies with `layout`. Throws std::invalid_argument.
std::unique_ptr<Evaluator> make_evaluator(const EvaluatorSettings& settings, const GenomeLayout& layout,
                                          std::shared_ptr<spdlog::logger> logger);

}  // namespace trainer
