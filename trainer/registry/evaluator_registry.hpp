// Every evaluator the trainer can use, built in one place above trainer_core: "inprocess" (matches in this process)
// and "mpi" (in-process matches on every rank of an MPI job) here, "process" and "fake" through
// trainer::make_evaluator.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trainer/evaluator_factory.hpp"
#include "trainer/mpi/mpi_session.hpp"
#include "trainer/mpi/mpi_worker.hpp"
#include "trainer/training_run.hpp"

namespace trainer::registry {

/// The kinds --evaluator accepts, in the order help texts list them.
const std::vector<std::string>& evaluator_kinds();

/// Checks `settings` before anything is made: a known kind, and --server-arg tokens minisim knows (every server
/// but a real rcssserver is minisim's parameter table; for rcssserver each token must read NAME::PARAM=VALUE).
/// Throws std::invalid_argument naming the flag and the bad value.
void validate_settings(const EvaluatorSettings& settings);

/// Builds the evaluator `settings.kind` names; `paired_episodes` (--common-seeds) for in-process matches; `session`
/// (may be null: this process alone) for "mpi". Throws std::invalid_argument on an unknown kind or bad options.
std::unique_ptr<Evaluator> make_any_evaluator(const EvaluatorSettings& settings, const GenomeLayout& layout,
                                              std::shared_ptr<spdlog::logger> logger, bool paired_episodes,
                                              mpi::MpiSession* session = nullptr);

/// make_any_evaluator as RunSpec::evaluator_factory takes it.
decltype(RunSpec::evaluator_factory) evaluator_factory(bool paired_episodes, mpi::MpiSession* session = nullptr);

/// What an MPI worker rank builds from the configuration rank 0's MPI evaluator sends it.
mpi::WorkerEvaluatorFactory worker_evaluator_factory(const std::shared_ptr<spdlog::logger>& logger);

/// How a program that offers --evaluator mpi starts: MPI when an MPI launcher started it (`session`, else null), and
/// on a worker rank (not 0) the whole life of that rank, serving rank 0 (`worker_exit` its exit code). `program`
/// names the process in messages and logs.
struct RankStart {
  std::unique_ptr<mpi::MpiSession> session;
  std::optional<int> worker_exit;
};
RankStart start_rank(int* argc, char*** argv, const std::string& program);

}  // namespace trainer::registry
