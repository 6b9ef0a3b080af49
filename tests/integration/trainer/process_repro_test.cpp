// Reproducible process evaluator: on minisim (the trainer holding the synchronous clock while the players join),
// one genome and seed give the in-process evaluator's episode durations exactly, and the same again on a second run.
#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>

#include <random>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "tests/support/process_support.hpp"
#include "trainer/inprocess/in_process_evaluator.hpp"
#include "trainer/policy_export.hpp"
#include "trainer/process_evaluator.hpp"

namespace trainer {
namespace {

ProcessEvaluatorOptions minisim_options(const std::filesystem::path& work, const GenomeLayout& layout) {
  const std::string bin = KA_BIN_DIR;
  ProcessEvaluatorOptions o;
  o.server_cmd = {bin + "/minisim"};
  o.player_cmd = {bin + "/keepaway_player"};
  o.work_dir = work;
  o.jobs = 2;
  o.keep_logs = true;  // inspected on failure; the temporary directory goes at the end
  o.write_policy = [layout](const Genome& g, const std::filesystem::path& p) { write_genome_policy(layout, g, p); };
  return o;
}

std::shared_ptr<spdlog::logger> quiet() {
  return std::make_shared<spdlog::logger>("repro", std::make_shared<spdlog::sinks::null_sink_mt>());
}

TEST(ProcessEvaluatorRepro, HeldClockGivesTheInProcessDurationsOnEveryRun) {
  const GenomeLayout layout;
  std::mt19937_64 rng(1);
  const Genome genome = random_genome(layout.gene_count(), GeneBounds{}, rng);
  const std::vector<EvalRequest> requests = {{&genome, 6, 11, "s11"}, {&genome, 6, 12, "s12"}};

  ka::test::TempDir work("ka_process_repro");
  const ProcessEvaluatorOptions options = minisim_options(work.path(), layout);
  ASSERT_EQ(options.kickoff, Kickoff::kHeld);  // the default on minisim
  ProcessEvaluator first(options, quiet());
  const auto a = first.evaluate(requests);
  auto again = options;
  again.work_dir = work.path() / "again";
  ProcessEvaluator second(again, quiet());
  const auto b = second.evaluate(requests);

  inprocess::InProcessEvaluatorOptions io;
  io.layout = layout;
  inprocess::InProcessEvaluator in_process(io, nullptr);
  const auto c = in_process.evaluate(requests);

  ASSERT_EQ(a.size(), requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    ASSERT_EQ(c[i].durations_s.size(), 6u);
    EXPECT_EQ(a[i].durations_s, c[i].durations_s) << "seed " << requests[i].seed << ": process vs in-process";
    EXPECT_EQ(b[i].durations_s, a[i].durations_s) << "seed " << requests[i].seed << ": two process runs";
  }
  EXPECT_NE(c[0].durations_s, c[1].durations_s);  // the seed matters, so equal results are not a coincidence
}

// Seeded join gaps: held, the trainer releases each player's gap of cycles as the in-process match runs them.
TEST(ProcessEvaluatorRepro, SeededJoinGapsGiveTheInProcessDurations) {
  const GenomeLayout layout;
  std::mt19937_64 rng(2);
  const Genome genome = random_genome(layout.gene_count(), GeneBounds{}, rng);
  const std::vector<EvalRequest> requests = {{&genome, 6, 21, "s21"}, {&genome, 6, 22, "s22"}};
  ka::test::TempDir work("ka_process_repro");
  ProcessEvaluatorOptions options = minisim_options(work.path(), layout);
  options.join_cycles = keepaway::kSeededJoinGaps;
  const auto a = ProcessEvaluator(options, quiet()).evaluate(requests);
  inprocess::InProcessEvaluatorOptions io;
  io.layout = layout;
  io.join_cycles = keepaway::kSeededJoinGaps;
  const auto c = inprocess::InProcessEvaluator(io, nullptr).evaluate(requests);
  io.join_cycles = 0;
  const auto together = inprocess::InProcessEvaluator(io, nullptr).evaluate(requests);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    EXPECT_EQ(a[i].durations_s, c[i].durations_s) << "seed " << requests[i].seed << ": process vs in-process";
  }
  EXPECT_NE(c[0].durations_s, together[0].durations_s);  // the gaps were run, not skipped
}

TEST(ProcessEvaluatorRepro, HeldClockNeedsMinisim) {
  ka::test::TempDir work("ka_process_repro");
  auto options = minisim_options(work.path(), GenomeLayout{});
  options.minisim_flags = false;  // --rcssserver
  EXPECT_THROW(ProcessEvaluator(options, quiet()), std::invalid_argument);
  options.kickoff = Kickoff::kTrainer;
  EXPECT_NO_THROW(ProcessEvaluator(options, quiet()));
}

}  // namespace
}  // namespace trainer
