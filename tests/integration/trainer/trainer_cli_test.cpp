// Integration tests of build/bin/trainer: usage errors, short end-to-end runs, resume (stop and SIGKILL) giving
// the uninterrupted result, and a crash-and-hang retry with a fake server.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "keepaway_agent/policy_file.hpp"
#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::deterministic_columns;
using ka::test::slurp;

const std::string kTrainer = std::string(KA_BIN_DIR) + "/trainer";
const std::string kFakes = KA_TRAINER_TEST_DIR;

/// Live processes whose command line contains `text`.
int processes_mentioning(const std::string& text) {
  int n = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    const std::string cmdline = slurp(entry.path() / "cmdline");
    const std::string status = slurp(entry.path() / "status");
    if (cmdline.find(text) != std::string::npos && status.find("State:\tZ") == std::string::npos) ++n;
  }
  return n;
}

class TrainerCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("trainer_cli_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  /// Runs the trainer to completion with `args`; returns its exit status; output in root_/NAME.out. A new run
  /// gets --final-episodes 0 unless it asks for a final benchmark (which the tests that check it do).
  int run(const std::vector<std::string>& args, const std::string& name = "trainer") {
    std::vector<std::string> argv{kTrainer};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto has = [&](const char* flag) { return std::find(args.begin(), args.end(), flag) != args.end(); };
    if (has("--out") && !has("--final-episodes")) argv.insert(argv.end(), {"--final-episodes", "0"});
    ChildProcess p(argv, root_ / (name + ".out"), root_);
    p.wait_for(std::chrono::seconds(120));
    return p.stop();
  }
  std::string output(const std::string& name = "trainer") const { return slurp(root_ / (name + ".out")); }
  /// A short run on the fake server: population 6, 2 generations (or `small`: population 2, 1 generation).
  std::vector<std::string> fake_server_run(const fs::path& out, const std::string& mode, const std::string& delay = "0",
                                           bool small = false) const {
    return {"--out",
            out.string(),
            "--evaluator",
            "process",
            "--seed",
            "3",
            "--population",
            small ? "2" : "6",
            "--generations",
            small ? "1" : "2",
            "--nb",
            "2",
            "--nd",
            "1",
            "--na",
            "2",
            "--best-list",
            small ? "1" : "2",
            "--jobs",
            "2",
            "--server-cmd",
            kFakes + "/fake_server.sh --mode " + mode + " --delay " + delay,
            "--player-cmd",
            kFakes + "/fake_player.sh",
            "--connect-wait",
            "gap",
            "--kickoff",
            "server",
            "--launch-gap-ms",
            "0",
            "--match-timeout",
            mode.find("hang") != std::string::npos ? "1" : "30",
            "--plot-script",
            KA_PLOT_SCRIPT};
  }
  /// The schedule of a short run: population 4, 2 generations, N_B 2, N_D 1, N_A 2, best list 2, 2 jobs.
  static std::vector<std::string> short_run() {
    return {"--population", "4", "--generations", "2", "--nb",   "2", "--nd", "1",
            "--na",         "2", "--best-list",   "2", "--jobs", "2"};
  }
  /// `a` followed by `b`.
  static std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
  fs::path root_;
};

TEST_F(TrainerCli, HelpAndUsageErrors) {
  EXPECT_EQ(run({"--help"}), 0);
  EXPECT_NE(output().find("--population"), std::string::npos);
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--population", "1"}), 2);
  EXPECT_NE(output().find("--population 1 is out of range"), std::string::npos) << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--crossover-rate", "2"}), 2);
  EXPECT_NE(output().find("--crossover-rate 2"), std::string::npos) << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--best-list", "60"}), 2);
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--evaluator", "magic"}), 2);
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--jobs", "0"}), 2);
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--kickoff", "magic"}), 2);
  EXPECT_NE(output().find("allowed: held, trainer, server"), std::string::npos) << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--evaluator", "process", "--rcssserver", "--kickoff", "held"}), 2);
  EXPECT_NE(output().find("--kickoff held needs minisim"), std::string::npos) << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--evaluator", "process", "--join-cycles", "many"}), 2);
  EXPECT_NE(output().find("--join-cycles: 'many' is neither 'seeded' nor a number of cycles 0..1000"),
            std::string::npos)
      << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--mutation-distribution", "uniform"}), 2);
  EXPECT_NE(output().find("allowed: gaussian, cauchy"), std::string::npos) << output();
  EXPECT_FALSE(fs::exists(root_ / "x"));
  EXPECT_EQ(run({"--population", "6"}), 2);  // neither --out nor --resume
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--log-level", "loud"}), 2);
  EXPECT_NE(output().find("--log-level"), std::string::npos) << output();
  EXPECT_EQ(run({"--out", (root_ / "x").string(), "--init-policy", (root_ / "missing.json").string()}), 2);
  EXPECT_NE(output().find("--init-policy: "), std::string::npos) << output();
  EXPECT_EQ(run({"--resume", (root_ / "nothing").string()}), 2);
  EXPECT_NE(output().find("no checkpoint"), std::string::npos) << output();
}

TEST_F(TrainerCli, ASharedNetworkRunWritesOneNetworkForEveryKeeper) {
  const fs::path out = root_ / "shared";
  const std::vector<std::string> common{"--seed",
                                        "5",
                                        "--biases",
                                        "--shared-network",
                                        "--population",
                                        "4",
                                        "--generations",
                                        "1",
                                        "--nb",
                                        "2",
                                        "--nd",
                                        "1",
                                        "--na",
                                        "2",
                                        "--best-list",
                                        "2",
                                        "--jobs",
                                        "2",
                                        "--mutation-distribution",
                                        "cauchy",
                                        "--plot-script",
                                        ""};
  std::vector<std::string> args{"--out", out.string()};
  args.insert(args.end(), common.begin(), common.end());
  ASSERT_EQ(run(args), 0) << output();
  const keepaway::PolicyFile policy = keepaway::load_policy_file(out / "best_policy.json");
  ASSERT_EQ(policy.blocks.size(), 3u);
  EXPECT_EQ(policy.block_for(2)->layers.at(0).weights, policy.block_for(1)->layers.at(0).weights);
  EXPECT_EQ(policy.block_for(3)->layers.at(0).biases, policy.block_for(1)->layers.at(0).biases);
  const auto checkpoint = nlohmann::json::parse(slurp(out / "checkpoint.json"));
  EXPECT_NE(checkpoint.dump().find("\"shared-network\":true"), std::string::npos);
  EXPECT_NE(checkpoint.dump().find("\"mutation-distribution\":\"cauchy\""), std::string::npos);

  // A policy whose keepers differ cannot start a shared-network run: the message says why.
  const fs::path separate = root_ / "separate";
  ASSERT_EQ(run({"--out", separate.string(), "--seed", "6", "--biases", "--population", "2", "--generations", "0",
                 "--nb", "1", "--na", "1", "--best-list", "1", "--jobs", "1", "--plot-script", ""}),
            0)
      << output();
  args = {"--out", (root_ / "from_separate").string(), "--init-policy", (separate / "best_policy.json").string()};
  args.insert(args.end(), common.begin(), common.end());
  EXPECT_EQ(run(args), 2);
  EXPECT_NE(output().find("not one shared network"), std::string::npos) << output();
}

TEST_F(TrainerCli, ATiedPassRunWithAFallingFloorResumesAndStartsAnother) {
  const fs::path out = root_ / "tied";
  const std::vector<std::string> common =
      join({"--seed", "7", "--biases", "--shared-network", "--tied-passes", "--cem-elite", "2", "--cem-sigma-floor",
            "1", "--cem-sigma-floor-end", "0.1", "--gene-min", "-10", "--gene-max", "10", "--plot-script", ""},
           short_run());
  std::vector<std::string> args{"--out", out.string(), "--stop-after-generation", "1"};
  args.insert(args.end(), common.begin(), common.end());
  ASSERT_EQ(run(args), 0) << output();
  const auto checkpoint = nlohmann::json::parse(slurp(out / "checkpoint.json"));
  EXPECT_EQ(checkpoint.at("ga").at("tied-passes"), true) << checkpoint.at("ga").dump();
  EXPECT_EQ(checkpoint.at("ga").at("cem-sigma-floor-end"), 0.1) << checkpoint.at("ga").dump();
  ASSERT_EQ(run({"--resume", out.string(), "--jobs", "1"}), 0) << output();
  const keepaway::PolicyFile policy = keepaway::load_policy_file(out / "best_policy.json");
  const auto& w = policy.block_for(2)->layers.at(0).weights;  // rows of 13: hold, pass to K2, pass to K3
  for (const auto& [k2, k3] : {std::pair{1, 2}, std::pair{5, 6}, std::pair{9, 10}, std::pair{11, 12}}) {
    EXPECT_EQ(w.at(13 + k2), w.at(26 + k3)) << "the pass rows weigh K2's and K3's own inputs alike";
    EXPECT_EQ(w.at(26 + k2), 0.0);
    EXPECT_EQ(w.at(k2), 0.0) << "the hold row ignores the teammates' inputs";
  }
  EXPECT_EQ(policy.block_for(1)->layers.at(0).biases.at(1), 0.0);

  // The result starts another tied run; a network that is not tied cannot, and the message says why.
  args = {"--out", (root_ / "again").string(), "--init-policy", (out / "best_policy.json").string()};
  args.insert(args.end(), common.begin(), common.end());
  EXPECT_EQ(run(args), 0) << output();
  args = {"--out", (root_ / "untied").string(), "--init-policy",
          KA_TRAINER_TEST_DIR "/../../policies/runs/cem_3v2/seed1/best_policy.json"};
  args.insert(args.end(), common.begin(), common.end());
  EXPECT_EQ(run(args), 2);
  EXPECT_NE(output().find("not a tied-pass one"), std::string::npos) << output();
}

TEST_F(TrainerCli, ATiedRunWithAHiddenLayerStartsFromAHandWrittenRule) {
  // policies/runs/rule_ceiling/'s keeper is a tied network with 2 hidden units an action; a run starts from it.
  const fs::path out = root_ / "tied_hidden";
  const std::string rule = KA_TRAINER_TEST_DIR "/../../policies/runs/rule_ceiling/rule_4.3_20_g10.json";
  const std::vector<std::string> layout{
      "--biases", "--shared-network", "--tied-passes", "--hidden", "2", "--plot-script", ""};
  std::vector<std::string> args = join(join({"--out", out.string(), "--seed", "7", "--cem-elite", "2", "--gene-min",
                                             "-10", "--gene-max", "10", "--init-policy", rule},
                                            layout),
                                       short_run());
  ASSERT_EQ(run(args), 0) << output();
  const keepaway::PolicyFile policy = keepaway::load_policy_file(out / "best_policy.json");
  EXPECT_EQ(policy.layer_sizes, (std::vector<int>{13, 6, 3}));
  const auto& hidden = policy.block_for(3)->layers.at(0).weights;  // rows of 13: 2 hold units, 2 for K2, 2 for K3
  for (const auto& [k2, k3] : {std::pair{1, 2}, std::pair{5, 6}, std::pair{9, 10}, std::pair{11, 12}}) {
    for (int unit = 0; unit < 2; ++unit) {
      EXPECT_EQ(hidden.at(static_cast<std::size_t>((2 + unit) * 13 + k2)),
                hidden.at(static_cast<std::size_t>((4 + unit) * 13 + k3)))
          << "K2's and K3's units weigh their own inputs alike";
      EXPECT_EQ(hidden.at(static_cast<std::size_t>(unit * 13 + k2)), 0.0) << "the hold units ignore the teammates";
    }
  }
  // Its genes must lie within the bounds: with the default [-1, 1] the result (genes up to 10) is refused.
  args = join(
      join({"--out", (root_ / "out_of_bounds").string(), "--init-policy", (out / "best_policy.json").string()}, layout),
      short_run());
  EXPECT_EQ(run(args), 2);
  EXPECT_NE(output().find("--init-policy"), std::string::npos) << output();
}

TEST_F(TrainerCli, EndToEndWithAFakeServer) {
  const fs::path out = root_ / "run";
  ASSERT_EQ(run(fake_server_run(out, "ok")), 0) << output();
  for (const char* f : {"checkpoint.json", "generations.csv", "best_policy.json", "result.json", "trainer.log"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string csv = slurp(out / "generations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header + generations 0, 1, 2
  const keepaway::PolicyFile policy = keepaway::load_policy_file(out / "best_policy.json");
  EXPECT_EQ(policy.provenance.trainer_seed, std::optional<std::uint64_t>(3));
  EXPECT_EQ(policy.layer_sizes, (std::vector<int>{13, 3}));
  const auto result = nlohmann::json::parse(slurp(out / "result.json"));
  EXPECT_EQ(result.at("best_episodes").get<int>(), 2);
  EXPECT_EQ(result.at("generations").get<int>(), 2);
  EXPECT_NE(output().find("generation 2/2"), std::string::npos) << output();
  EXPECT_NE(output().find("ETA"), std::string::npos);
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "learning_curve.png"));
  }
  EXPECT_EQ(run(fake_server_run(out, "ok"), "again"), 1);  // refuses to overwrite a run
  EXPECT_NE(output("again").find("--resume"), std::string::npos);
}

TEST_F(TrainerCli, LearningCurveOfARunNamedByARelativePath) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot for the plot script";
  ASSERT_EQ(run({"--out", "relative_run", "--evaluator", "fake", "--population", "4", "--generations", "1", "--nb", "1",
                 "--nd", "1", "--na", "1", "--best-list", "2", "--plot-script", KA_PLOT_SCRIPT}),
            0)
      << output();
  EXPECT_EQ(output().find("plot_learning_curve failed"), std::string::npos) << output();
  EXPECT_TRUE(fs::exists(root_ / "relative_run" / "learning_curve.png")) << output();
}

TEST_F(TrainerCli, EndToEndOnMinisim) {
#ifndef KA_HAVE_MINISIM
  GTEST_SKIP() << "minisim and keepaway_player are not built";
#else
  const fs::path out = root_ / "run";
  ASSERT_EQ(run({"--out",
                 out.string(),
                 "--evaluator",
                 "process",
                 "--seed",
                 "4",
                 "--population",
                 "6",
                 "--generations",
                 "2",
                 "--nb",
                 "2",
                 "--nd",
                 "1",
                 "--na",
                 "2",
                 "--best-list",
                 "2",
                 "--jobs",
                 "2",
                 "--match-timeout",
                 "60",
                 "--final-episodes",
                 "10",
                 "--final-matches",
                 "2",
                 "--final-rcssserver",
                 "",
                 "--plot-script",
                 KA_PLOT_SCRIPT}),
            0)
      << output();
  const auto result = nlohmann::json::parse(slurp(out / "result.json"));
  EXPECT_GT(result.at("best_fitness").get<double>(), 0.0);
  // The final benchmark: the result and hand-coded on fresh in-process minisim matches, with CIs.
  const auto& bench = result.at("benchmark");
  ASSERT_EQ(bench.size(), 1u) << bench.dump();
  EXPECT_EQ(bench[0].at("server"), "minisim");
  for (const char* side : {"evolved", "hand"}) {
    EXPECT_EQ(bench[0].at(side).at("episodes").get<int>(), 10) << side;
    EXPECT_GT(bench[0].at(side).at("mean_s").get<double>(), 0.5) << side;
    EXPECT_GT(bench[0].at(side).at("ci95_s").get<double>(), 0.0) << side;
  }
  EXPECT_NEAR(bench[0].at("gain").get<double>(),
              bench[0].at("evolved").at("mean_s").get<double>() / bench[0].at("hand").at("mean_s").get<double>(), 1e-9);
  EXPECT_NE(output().find("final benchmark on minisim: evolved"), std::string::npos) << output();
  EXPECT_GE(result.at("episodes").get<int>(), 6 * 2 + 2 * 6 * 1 + 2 * 2);  // pre + generations + post (+ re-checks)
  EXPECT_NO_THROW(keepaway::load_policy_file(out / "best_policy.json"));
  EXPECT_NE(slurp(out / "checkpoint.json").find("\"held\""), std::string::npos);  // minisim's default kick-off
#endif
}

// Needs a real rcssserver: RCSSSERVER=/path/to/rcssserver (CI has none, so there it says it was skipped).
TEST_F(TrainerCli, ShortRunOnRcssserverCheckpointsAndResumes) {
#ifndef KA_HAVE_MINISIM
  GTEST_SKIP() << "keepaway_player is not built";
#else
  const char* rcss = std::getenv("RCSSSERVER");
  if (rcss == nullptr || *rcss == '\0') GTEST_SKIP() << "RCSSSERVER is not set: no real rcssserver to train on";
  const fs::path out = root_ / "run";
  const std::vector<std::string> part = join({"--out",
                                              out.string(),
                                              "--evaluator",
                                              "process",
                                              "--rcssserver",
                                              "--server-cmd",
                                              rcss,
                                              "--seed",
                                              "5",
                                              "--match-timeout",
                                              "60",
                                              "--stop-after-generation",
                                              "1",
                                              "--final-episodes",
                                              "6",
                                              "--final-matches",
                                              "1",
                                              "--final-rcssserver",
                                              rcss,
                                              "--plot-script",
                                              KA_PLOT_SCRIPT},
                                             short_run());
  ASSERT_EQ(run(part, "part"), 0) << output("part");
  ASSERT_TRUE(fs::exists(out / "checkpoint.json"));
  EXPECT_FALSE(fs::exists(out / "result.json"));
  ASSERT_EQ(run({"--resume", out.string()}, "resume"), 0) << output("resume");
  const auto result = nlohmann::json::parse(slurp(out / "result.json"));
  EXPECT_GT(result.at("best_fitness").get<double>(), 0.0);
  EXPECT_NO_THROW(keepaway::load_policy_file(out / "best_policy.json"));
  const std::string csv = slurp(out / "generations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3) << csv;                 // header, generations 0..2
  EXPECT_NE(slurp(out / "checkpoint.json").find("\"trainer\""), std::string::npos);  // rcssserver's kick-off
  const auto& bench = result.at("benchmark");  // kept through the resume, on both servers
  ASSERT_EQ(bench.size(), 2u) << bench.dump();
  EXPECT_EQ(bench[1].at("server"), "rcssserver");
  EXPECT_FALSE(bench[1].contains("error")) << bench.dump();
  EXPECT_EQ(bench[1].at("hand").at("episodes").get<int>(), 6) << bench.dump();
#endif
}

TEST_F(TrainerCli, StopAndResumeGiveTheUninterruptedRun) {
  const std::vector<std::string> common{"--evaluator",   "fake", "--seed",      "17", "--population",  "10",
                                        "--generations", "5",    "--nb",        "4",  "--nd",          "2",
                                        "--na",          "5",    "--best-list", "3",  "--plot-script", ""};
  std::vector<std::string> full{"--out", (root_ / "full").string()};
  full.insert(full.end(), common.begin(), common.end());
  ASSERT_EQ(run(full, "full"), 0) << output("full");
  std::vector<std::string> part{"--out", (root_ / "part").string(), "--stop-after-generation", "1"};
  part.insert(part.end(), common.begin(), common.end());
  ASSERT_EQ(run(part, "part"), 0) << output("part");
  EXPECT_FALSE(fs::exists(root_ / "part" / "result.json"));
  ASSERT_EQ(run({"--resume", (root_ / "part").string()}, "resume"), 0) << output("resume");
  EXPECT_EQ(deterministic_columns(root_ / "full" / "generations.csv"),
            deterministic_columns(root_ / "part" / "generations.csv"));
  const auto a = nlohmann::json::parse(slurp(root_ / "full" / "result.json"));
  const auto b = nlohmann::json::parse(slurp(root_ / "part" / "result.json"));
  EXPECT_EQ(a.at("best_id"), b.at("best_id"));
  EXPECT_EQ(a.at("best_fitness"), b.at("best_fitness"));
  EXPECT_EQ(keepaway::load_policy_file(root_ / "full" / "best_policy.json").blocks,
            keepaway::load_policy_file(root_ / "part" / "best_policy.json").blocks);
}

TEST_F(TrainerCli, KilledDuringARunResumesToTheSameResult) {
  const fs::path full = root_ / "full";
  ASSERT_EQ(run(fake_server_run(full, "ok"), "full"), 0) << output("full");

  const fs::path killed = root_ / "killed";
  std::vector<std::string> argv{kTrainer};
  const auto args = fake_server_run(killed, "ok", "0.05");
  argv.insert(argv.end(), args.begin(), args.end());
  {
    ChildProcess p(argv, root_ / "killed.out", root_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    int generation = -1;
    while (generation < 1 && !p.wait_for(std::chrono::milliseconds(0)) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      const auto j = nlohmann::json::parse(slurp(killed / "checkpoint.json"), nullptr, false);
      if (!j.is_discarded() && j.contains("state")) generation = j["state"]["generation"].get<int>();
    }
    ASSERT_GE(generation, 1) << slurp(root_ / "killed.out");
    ::kill(p.pid(), SIGKILL);  // only the trainer: its matches must die with it (PR_SET_PDEATHSIG)
    p.stop();
  }
  int orphans = 1;
  // Up to 10 s: under ctest -j on two cores the kernel may take a while to deliver every PR_SET_PDEATHSIG.
  for (const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
       orphans > 0 && std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    orphans = processes_mentioning((killed / "matches").string());
  }
  EXPECT_EQ(orphans, 0) << "match processes outlived the killed trainer";
  ASSERT_EQ(run({"--resume", killed.string()}, "resume"), 0) << output("resume");
  EXPECT_EQ(deterministic_columns(full / "generations.csv"), deterministic_columns(killed / "generations.csv"));
  EXPECT_EQ(nlohmann::json::parse(slurp(full / "result.json")).at("best_fitness"),
            nlohmann::json::parse(slurp(killed / "result.json")).at("best_fitness"));
}

TEST_F(TrainerCli, CrashAndHangAreRetriedOnceThenStopTheRun) {
  ASSERT_EQ(run(fake_server_run(root_ / "crash_once", "crash-once", "0", true), "crash_once"), 0)
      << output("crash_once");
  EXPECT_NE(output("crash_once").find("retrying once"), std::string::npos);
  ASSERT_EQ(run(fake_server_run(root_ / "hang_once", "hang-once", "0", true), "hang_once"), 0) << output("hang_once");
  EXPECT_NE(output("hang_once").find("timed out"), std::string::npos);

  EXPECT_EQ(run(fake_server_run(root_ / "crash", "crash", "0", true), "crash"), 1);
  const std::string msg = output("crash");
  EXPECT_NE(msg.find("failed twice"), std::string::npos) << msg;
  EXPECT_NE(msg.find((root_ / "crash" / "matches").string()), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(root_ / "crash" / "result.json"));
}

}  // namespace
