// BatchPool: threads over a queue of batches; a batch's error travels with its result.
#include "trainer/mpi/batch_pool.hpp"

#include <exception>

namespace trainer::mpi {

BatchPool::BatchPool(int threads) {
  for (int t = 0; t < std::max(threads, 1); ++t) threads_.emplace_back([this] { run_(); });
}

BatchPool::~BatchPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  work_ready_.notify_all();
  for (auto& t : threads_) t.join();
}

void BatchPool::submit(Batch batch, std::shared_ptr<Evaluator> evaluator) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(Job{std::move(batch), std::move(evaluator)});
  }
  work_ready_.notify_one();
}

std::vector<BatchResult> BatchPool::take_done(std::chrono::microseconds wait) {
  std::unique_lock lock(mutex_);
  if (done_.empty()) done_ready_.wait_for(lock, wait, [this] { return !done_.empty(); });
  std::vector<BatchResult> out;
  out.swap(done_);
  return out;
}

BatchResult BatchPool::play_(Job& job) {
  BatchResult r;
  r.id = job.batch.id;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (const EvalRequest& request : job.batch.requests) {
      std::vector<EvalResult> one = job.evaluator->evaluate(std::span<const EvalRequest>(&request, 1));
      if (one.size() != 1 || one[0].durations_s.size() != static_cast<std::size_t>(request.episodes)) {
        throw EvaluationError("evaluation " + request.label + " returned the wrong number of durations");
      }
      r.episodes += request.episodes;
      r.results.push_back(std::move(one[0]));
    }
  } catch (const std::exception& e) {
    r.results.clear();
    r.error = e.what();
  }
  r.busy_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void BatchPool::run_() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    BatchResult r = play_(job);
    {
      std::lock_guard lock(mutex_);
      done_.push_back(std::move(r));
    }
    done_ready_.notify_all();
  }
}

}  // namespace trainer::mpi
