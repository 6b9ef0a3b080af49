// Runs one function per evaluation request on a few threads; the first failure stops the batch and is rethrown.
#pragma once

#include <cstddef>
#include <functional>

namespace trainer {

/// Calls `run(i)` for every i in [0, count) on at most `jobs` threads (the caller's included). Requests not yet
/// started when one throws are skipped; the lowest-indexed error is then thrown as EvaluationError.
void run_requests_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& run);

}  // namespace trainer
