// BatchPool: a rank's threads, each playing one batch of evaluation requests at a time through an evaluator.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "trainer/evaluator.hpp"
#include "trainer/mpi/mpi_wire.hpp"

namespace trainer::mpi {

class BatchPool {
 public:
  /// `threads` >= 1 threads, started now.
  explicit BatchPool(int threads);
  /// Waits for the batches in hand, drops those not started.
  ~BatchPool();
  BatchPool(const BatchPool&) = delete;
  BatchPool& operator=(const BatchPool&) = delete;

  /// Queues a batch to be played with `evaluator` (one request at a time; it must allow concurrent calls).
  void submit(Batch batch, std::shared_ptr<Evaluator> evaluator);
  /// Finished batches; waits up to `wait` for the first when none is ready.
  std::vector<BatchResult> take_done(std::chrono::microseconds wait);
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  struct Job {
    Batch batch;
    std::shared_ptr<Evaluator> evaluator;
  };
  void run_();
  static BatchResult play_(Job& job);

  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable done_ready_;
  std::deque<Job> queue_;
  std::vector<BatchResult> done_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace trainer::mpi
