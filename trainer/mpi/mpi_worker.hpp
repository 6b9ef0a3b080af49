// The life of a worker rank: say hello, build the evaluators rank 0 configures, play the batches it hands out.
#pragma once

#include <functional>
#include <memory>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include "trainer/evaluator.hpp"
#include "trainer/mpi/mpi_session.hpp"

namespace trainer::mpi {

/// Builds a worker's evaluator from the `worker_config` rank 0's MpiEvaluator sent (one request per call, called
/// from several threads at once).
using WorkerEvaluatorFactory = std::function<std::shared_ptr<Evaluator>(const nlohmann::json& config)>;

/// Serves rank 0 until it says stop; returns the process's exit code (0, or 1 after an error it reported).
int serve_worker(MpiSession& session, const WorkerEvaluatorFactory& factory,
                 const std::shared_ptr<spdlog::logger>& log);

}  // namespace trainer::mpi
