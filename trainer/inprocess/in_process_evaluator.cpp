// InProcessEvaluator: genome -> policy file in memory -> one in-process match per request, on a pool of threads.
#include "trainer/inprocess/in_process_evaluator.hpp"

#include <algorithm>
#include <stdexcept>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "trainer/inprocess/in_process_match.hpp"
#include "trainer/parallel_requests.hpp"
#include "trainer/policy_export.hpp"

namespace trainer::inprocess {

InProcessEvaluator::InProcessEvaluator(InProcessEvaluatorOptions options, std::shared_ptr<spdlog::logger> logger)
    : options_(std::move(options)), log_(std::move(logger)) {
  if (options_.jobs < 1 || options_.jobs > 256) {
    throw std::invalid_argument("--jobs " + std::to_string(options_.jobs) + " is out of range (allowed: 1..256)");
  }
  (void)keepaway::parse_join_cycles(keepaway::join_cycles_name(options_.join_cycles));  // throws when out of range
  MatchSetup probe;
  probe.keepers = options_.layout.keepers;
  probe.takers = options_.layout.takers;
  probe.server_args = options_.server_args;
  (void)build_match_params(probe);  // bad tokens fail now, not in a worker
}

EvalResult InProcessEvaluator::evaluate_one(const EvalRequest& request) const {
  if ((request.genome == nullptr && request.keeper_policy.empty()) || request.episodes < 1) {
    throw EvaluationError("bad evaluation request " + request.label);
  }
  try {
    MatchOptions mo;
    mo.paired_episodes = options_.paired_episodes;
    mo.join_cycles = options_.join_cycles;
    mo.setup.keepers = options_.layout.keepers;
    mo.setup.takers = options_.layout.takers;
    mo.setup.seed = request.seed;
    mo.setup.server_args = options_.server_args;
    if (!request.keeper_policy.empty()) {
      const int keepers = options_.layout.keepers, takers = options_.layout.takers;
      (void)keepaway::make_policy(request.keeper_policy, keepers, takers, 1);  // a bad spec fails here, once
      mo.keeper_policy = [spec = request.keeper_policy, keepers, takers](int unum) {
        return keepaway::make_policy(spec, keepers, takers, unum);
      };
    } else {
      const auto file =
          std::make_shared<const keepaway::PolicyFile>(genome_to_policy(options_.layout, *request.genome));
      mo.keeper_policy = [file, label = request.label](int unum) {
        return std::unique_ptr<keepaway::Policy>(std::make_unique<keepaway::NeuralPolicy>(*file, unum, "nn:" + label));
      };
    }
    return EvalResult{play_episode_durations_s(std::move(mo), request.episodes)};
  } catch (const EvaluationError&) {
    throw;
  } catch (const std::exception& e) {
    throw EvaluationError("in-process match " + request.label + " (seed " + std::to_string(request.seed) +
                          "): " + e.what());
  }
}

std::vector<EvalResult> InProcessEvaluator::evaluate(std::span<const EvalRequest> requests) {
  std::vector<EvalResult> results(requests.size());
  run_requests_in_parallel(requests.size(), options_.jobs,
                           [&](std::size_t i) { results[i] = evaluate_one(requests[i]); });
  const auto threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(options_.jobs, 1)), requests.size());
  if (log_)
    log_->debug("in-process evaluator: {} matches on {} threads", requests.size(), std::max<std::size_t>(threads, 1));
  return results;
}

}  // namespace trainer::inprocess
