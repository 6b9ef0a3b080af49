// The trainer's evaluators come from one registry: every kind it lists is built, an unknown one is refused, and the
// MPI evaluator without a launcher gives the in-process evaluator's durations.
#include "trainer/registry/evaluator_registry.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "trainer/fake_evaluator.hpp"
#include "trainer/inprocess/in_process_evaluator.hpp"
#include "trainer/mpi/mpi_evaluator.hpp"

namespace trainer::registry {
namespace {

TEST(EvaluatorRegistry, BuildsEveryListedKindAndRefusesOthers) {
  EXPECT_EQ(evaluator_kinds(), (std::vector<std::string>{"inprocess", "mpi", "process", "fake"}));
  GenomeLayout layout;
  EvaluatorSettings s;
  s.kind = "inprocess";
  auto in = make_any_evaluator(s, layout, nullptr, true);
  EXPECT_NE(dynamic_cast<inprocess::InProcessEvaluator*>(in.get()), nullptr);
  s.kind = "mpi";
  EXPECT_NE(dynamic_cast<mpi::MpiEvaluator*>(make_any_evaluator(s, layout, nullptr, false).get()), nullptr);
  s.kind = "fake";
  EXPECT_NE(dynamic_cast<FakeEvaluator*>(make_any_evaluator(s, layout, nullptr, false).get()), nullptr);
  s.kind = "telepathy";
  EXPECT_THROW(make_any_evaluator(s, layout, nullptr, false), std::invalid_argument);
  // The factory a RunSpec takes builds the same kinds.
  const auto factory = evaluator_factory(false);
  s.kind = "inprocess";
  EXPECT_NE(dynamic_cast<inprocess::InProcessEvaluator*>(factory(s, layout, nullptr).get()), nullptr);
}

std::vector<EvalRequest> some_requests(const std::vector<Genome>& genomes) {
  std::vector<EvalRequest> requests;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    EvalRequest r;
    r.genome = &genomes[i];
    r.episodes = 2 + static_cast<int>(i % 3);
    r.seed = 1000 + i;
    r.label = fmt::format("r{}", i);  // not "r" + std::to_string(i): g++ 12 warns -Wrestrict there (a false alarm)
    requests.push_back(r);
  }
  requests.push_back(EvalRequest{nullptr, 2, 77, "hand", "hand"});
  return requests;
}

TEST(EvaluatorRegistry, MpiEvaluatorAloneGivesTheInProcessDurationsWhateverItsBatchesAndThreads) {
  GenomeLayout layout;
  std::mt19937_64 rng(5);
  std::vector<Genome> genomes;
  for (int i = 0; i < 5; ++i) genomes.push_back(random_genome(layout.gene_count(), GeneBounds{-1, 1}, rng));
  const auto requests = some_requests(genomes);
  EvaluatorSettings s;
  s.kind = "inprocess";
  s.join_cycles = 2;
  const auto expected = make_any_evaluator(s, layout, nullptr, false)->evaluate(requests);
  for (const int jobs : {1, 2}) {
    for (const int batch : {1, 4}) {
      s.kind = "mpi";
      s.process.jobs = jobs;
      s.mpi.batch = batch;
      const auto got = make_any_evaluator(s, layout, nullptr, false)->evaluate(requests);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].durations_s, expected[i].durations_s) << i;
    }
  }
}

TEST(EvaluatorRegistry, MpiEvaluatorReportsABadRequestAndStaysUsable) {
  GenomeLayout layout;
  EvaluatorSettings s;
  s.kind = "mpi";
  s.process.jobs = 2;
  auto ev = make_any_evaluator(s, layout, nullptr, false);
  std::vector<EvalRequest> bad{EvalRequest{nullptr, 2, 1, "bad", "no-such-policy"}};
  EXPECT_THROW(ev->evaluate(bad), EvaluationError);
  std::vector<EvalRequest> good{EvalRequest{nullptr, 1, 1, "hold", "hold"}};
  EXPECT_EQ(ev->evaluate(good).at(0).durations_s.size(), 1u);
}

TEST(EvaluatorRegistry, WorkerFactoryBuildsTheRankEvaluatorFromTheSentConfiguration) {
  GenomeLayout layout;
  layout.hidden_sizes = {4};
  EvaluatorSettings s;
  s.kind = "mpi";
  s.mpi.inner = "fake";
  GaConfig shape;
  shape.layout = layout;
  const auto ev = worker_evaluator_factory(nullptr)(
      nlohmann::json{{"settings", to_json(s)}, {"ga", to_json(shape)}, {"paired", false}});
  EXPECT_NE(dynamic_cast<FakeEvaluator*>(ev.get()), nullptr);
}

}  // namespace
}  // namespace trainer::registry
