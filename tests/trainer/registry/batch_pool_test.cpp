// BatchPool plays every batch it is given once, on its threads, and a failing request turns into that batch's error.
#include "trainer/mpi/batch_pool.hpp"

#include <gtest/gtest.h>

#include <set>

#include "trainer/fake_evaluator.hpp"

namespace trainer::mpi {
namespace {

/// Fails the requests labelled "fail".
class PickyEvaluator final : public Evaluator {
 public:
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override {
    std::vector<EvalResult> out;
    for (const EvalRequest& r : requests) {
      if (r.label == "fail") throw EvaluationError("request fail refused");
      out.push_back(EvalResult{std::vector<double>(static_cast<std::size_t>(r.episodes), static_cast<double>(r.seed))});
    }
    return out;
  }
  std::string name() const override { return "picky"; }
};

TEST(BatchPool, PlaysEachBatchOnceAndReportsErrorsPerBatch) {
  auto evaluator = std::make_shared<PickyEvaluator>();
  BatchPool pool(3);
  for (std::uint64_t id = 0; id < 20; ++id) {
    Batch b;
    b.id = id;
    b.requests.push_back(EvalRequest{nullptr, 2, id, id == 13 ? "fail" : "ok"});
    b.requests.push_back(EvalRequest{nullptr, 1, id + 100, "ok"});
    pool.submit(std::move(b), evaluator);
  }
  std::set<std::uint64_t> seen;
  for (int waits = 0; seen.size() < 20 && waits < 300; ++waits) {
    for (const BatchResult& r : pool.take_done(std::chrono::milliseconds(100))) {
      EXPECT_TRUE(seen.insert(r.id).second) << "batch " << r.id << " twice";
      if (r.id == 13) {
        EXPECT_EQ(r.error, "request fail refused");
        EXPECT_TRUE(r.results.empty());
      } else {
        EXPECT_TRUE(r.error.empty());
        ASSERT_EQ(r.results.size(), 2u);
        EXPECT_EQ(r.results[0].durations_s, (std::vector<double>{double(r.id), double(r.id)}));
        EXPECT_EQ(r.results[1].durations_s, (std::vector<double>{double(r.id + 100)}));
        EXPECT_EQ(r.episodes, 3);
      }
    }
  }
  EXPECT_EQ(seen.size(), 20u);
  EXPECT_TRUE(pool.take_done(std::chrono::microseconds(0)).empty());
}

}  // namespace
}  // namespace trainer::mpi
