// A small work queue over threads for evaluator batches.
#include "trainer/parallel_requests.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "trainer/evaluator.hpp"

namespace trainer {

void run_requests_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& run) {
  std::vector<std::string> errors(count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abort{false};
  const auto worker = [&] {
    while (!abort.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        run(i);
      } catch (const std::exception& e) {
        errors[i] = e.what();
        abort.store(true);
      }
    }
  };
  const auto threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), count);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw EvaluationError(e);
}

}  // namespace trainer
