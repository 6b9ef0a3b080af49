// Reproducible process evaluator: on minisim (the trainer holding the synchronous clock while the players join),
// one genome and seed give the in-process evaluator's episode durations exactly, and the same again on a second run.
#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy_file.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"
#include "tests/support/process_support.hpp"
#include "trainer/inprocess/in_process_evaluator.hpp"
#include "trainer/policy_export.hpp"
#include "trainer/process_evaluator.hpp"

namespace trainer {
namespace {

namespace fs = std::filesystem;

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

// Monitors change nothing for the players: the held kick-off's match with two monitors attached after its first
// episode (a protocol-3 one that goes away without a word after 60 datagrams, a protocol-4 one to the end) gives the
// same durations as without them (and as in-process), and the monitors got what rcssserver 15.0.1 sends: the
// parameters, then a show a step. (Before the first episode the evaluator counts the server's sockets to follow the
// players' joins, and a monitor's socket would count as a player.)
TEST(ProcessEvaluatorRepro, MonitorsComingAndGoingChangeNothingForThePlayers) {
  // Hand-coded keepers (as a linear network): episodes long enough for the monitors to watch several.
  const GenomeLayout layout;
  const Genome genome = policy_to_genome(
      layout, keepaway::load_policy_file(std::string(KA_SOURCE_DIR) + "/policies/hand_linear_3v2.json"));
  const std::vector<EvalRequest> requests = {{&genome, 10, 31, "s31"}};
  ka::test::TempDir work("ka_process_monitors");
  const ProcessEvaluatorOptions plain = minisim_options(work.path() / "plain", layout);
  const auto a = ProcessEvaluator(plain, quiet()).evaluate(requests);
  ProcessEvaluatorOptions watched = minisim_options(work.path() / "watched", layout);
  const fs::path monitors = work.path() / "monitors";
  watched.server_cmd = {std::string(KA_SOURCE_DIR) + "/tests/integration/keepaway/minisim_with_monitors.sh",
                        std::string(KA_BIN_DIR) + "/minisim",
                        std::string(KA_SOURCE_DIR) + "/scripts/dev/monitor_client.py", "60", monitors.string()};
  const auto b = ProcessEvaluator(watched, quiet()).evaluate(requests);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(a[0].durations_s.size(), 10u);
  EXPECT_EQ(b[0].durations_s, a[0].durations_s);
  inprocess::InProcessEvaluatorOptions io;
  io.layout = layout;
  EXPECT_EQ(inprocess::InProcessEvaluator(io, nullptr).evaluate(requests)[0].durations_s, a[0].durations_s);

  // The monitors finish a moment after the match (their files end "# done").
  auto lines_of = [&](const std::string& name) {
    std::vector<std::string> lines;
    for (int i = 0; i < 100; ++i) {
      lines = ka::test::read_lines(monitors / name);
      if (!lines.empty() && lines.back() == "# done") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::vector<std::string> datagrams;
    for (const auto& l : lines) {
      if (!l.empty() && l[0] != '#') datagrams.push_back(l.substr(l.find(' ') + 1));
    }
    return datagrams;
  };
  const auto v3 = lines_of("monitor_v3.txt");
  const auto v4 = lines_of("monitor_v4.txt");
  EXPECT_EQ(v3.size(), 60u);
  double watched_s = 0.0;  // play after the first episode
  for (std::size_t e = 1; e < a[0].durations_s.size(); ++e) watched_s += a[0].durations_s[e];
  ASSERT_GT(v4.size(), 20 + 60u);
  EXPECT_EQ(v4[0].rfind("(server_param ", 0), 0u);
  int play_on = 0;
  for (const auto& d : v4) {
    if (d.rfind("(show ", 0) != 0) continue;
    rcss::protocol::GameLog log;
    const auto err = rcss::protocol::GameLogReader().read("ULG5\n" + d + "\n", log);
    ASSERT_FALSE(err.has_value()) << err->to_string();
    const auto& s = log.shows.front();
    ASSERT_EQ(s.players.size(), 22u);
    EXPECT_TRUE(s.players[0].stamina_capacity.has_value());
    if (s.play_mode_id == 3 && s.players[0].enabled() && s.players[11].enabled()) ++play_on;
  }
  EXPECT_GT(play_on, 60);
  EXPECT_GT(watched_s, 30.0);  // nine hand-coded episodes: minutes of play for the monitors to see
}

}  // namespace
}  // namespace trainer
