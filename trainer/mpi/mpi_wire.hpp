// What the trainer's ranks send each other: batches of evaluation requests and their results, as MessagePack
// (nlohmann::json's binary form, which keeps every double exact).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trainer/evaluator.hpp"

namespace trainer::mpi {

/// Requests handed to one rank at once. The genomes travel with them (requests point into `genomes`).
struct Batch {
  int evaluator = 0;     ///< the evaluator id the worker was configured with
  std::uint64_t id = 0;  ///< the batch's number within its evaluate() call
  std::vector<Genome> genomes;
  std::vector<EvalRequest> requests;  ///< requests[i].genome == &genomes[i] (or null with a keeper_policy)
};

/// A batch's results, or the error that stopped it.
struct BatchResult {
  std::uint64_t id = 0;
  std::vector<EvalResult> results;  ///< one per request, empty when error is set
  std::string error;
  double busy_s = 0.0;  ///< thread time spent on the batch
  long episodes = 0;    ///< episodes played
};

/// A batch of `requests` (copied, with their genomes) as MessagePack.
std::vector<std::uint8_t> encode_batch(int evaluator, std::uint64_t id, std::span<const EvalRequest> requests);
/// Throws std::invalid_argument on malformed bytes.
Batch decode_batch(const std::vector<std::uint8_t>& bytes);

std::vector<std::uint8_t> encode_result(const BatchResult& result);
/// Throws std::invalid_argument on malformed bytes.
BatchResult decode_result(const std::vector<std::uint8_t>& bytes);

}  // namespace trainer::mpi
