// Tests of ProcessEvaluator with a fake server and fake players: log reading, retry after a crash or hang, the
// error after two failures, parallel jobs, and that every child is reaped.
#include "trainer/process_evaluator.hpp"

#include <gtest/gtest.h>

#include <spdlog/sinks/null_sink.h>
#include <sys/wait.h>
#include <unistd.h>
#include "keepaway_agent/join_gaps.hpp"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>

namespace trainer {
namespace {

namespace fs = std::filesystem;

const std::string kDir = KA_TRAINER_TEST_DIR;

class ProcessEvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("trainer_pe_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
  }
  void TearDown() override {
    fs::remove_all(work_);
    // Every child was reaped: no child processes (running or zombie) are left.
    errno = 0;
    EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
    EXPECT_EQ(errno, ECHILD);
  }
  ProcessEvaluatorOptions options(const std::string& mode) const {
    ProcessEvaluatorOptions o;
    o.server_cmd = {kDir + "/fake_server.sh", "--mode", mode};
    o.player_cmd = {kDir + "/fake_player.sh"};
    o.work_dir = work_;
    o.connect_wait = ConnectWait::kGap;
    o.kickoff = Kickoff::kServer;
    o.launch_gap_ms = 0;
    o.match_timeout_s = 30.0;  // the hang tests set their own short timeouts
    o.write_policy = [](const Genome&, const fs::path& p) { std::ofstream(p) << "{}\n"; };
    return o;
  }
  static std::shared_ptr<spdlog::logger> quiet() {
    return std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
  }
  std::vector<EvalRequest> requests(int count, int episodes) const {
    std::vector<EvalRequest> r;
    for (int i = 0; i < count; ++i) {
      EvalRequest q;
      q.genome = &genome_;
      q.episodes = episodes;
      q.seed = 100u + static_cast<unsigned>(i);
      q.label = std::string(1, 'm');
      q.label += std::to_string(i);
      r.push_back(std::move(q));
    }
    return r;
  }
  fs::path work_;
  Genome genome_{{0.1, 0.2}};
};

/// Durations the fake server writes for the trainer's server seed of a request (see fake_server.sh).
std::vector<double> expected(const ProcessEvaluator& ev, const EvalRequest& r) {
  const auto argv = ev.server_command(r, {1, 2, 3}, "/x");
  std::uint64_t seed = 0;
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--seed") seed = std::stoull(argv[i + 1]);
  }
  std::vector<double> d;
  for (int i = 1; i <= r.episodes; ++i) d.push_back(static_cast<double>(5 + (seed * 7 + i * 13) % 40) * 0.1);
  return d;
}

TEST_F(ProcessEvaluatorTest, ReadsEpisodeDurationsFromTheLog) {
  ProcessEvaluator ev(options("ok"), quiet());
  const auto reqs = requests(3, 4);
  const auto results = ev.evaluate(reqs);
  ASSERT_EQ(results.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(results[i].durations_s, expected(ev, reqs[i]));
  EXPECT_NE(results[0].durations_s, results[1].durations_s);
  EXPECT_TRUE(fs::is_empty(work_));  // successful match directories are removed
}

TEST_F(ProcessEvaluatorTest, ServerCommandHasTheClassicSetUp) {
  ProcessEvaluator ev(options("ok"), quiet());
  const auto reqs = requests(1, 10);
  const auto argv = ev.server_command(reqs[0], {7001, 7002, 7003}, "/logs");
  const auto has = [&](const std::string& s) { return std::find(argv.begin(), argv.end(), s) != argv.end(); };
  for (const char* t :
       {"server::port=7001", "server::coach_port=7002", "server::olcoach_port=7003", "server::synch_mode=true",
        "server::keepaway=true", "server::keepaway_start=-1", "server::half_time=-1", "server::use_offside=false",
        "server::forbid_kick_off_offside=false", "server::stamina_inc_max=3500", "server::synch_offset=80",
        "server::visible_angle=360", "server::drop_ball_time=0", "server::keepaway_log_dir=/logs", "--max-episodes"}) {
    EXPECT_TRUE(has(t)) << t;
  }
}

TEST_F(ProcessEvaluatorTest, HeldKickoffWaitsForEveryDoneAndKeepsPlayersPatient) {
  auto o = options("ok");
  o.kickoff = Kickoff::kHeld;
  o.match_timeout_s = 12.5;
  ProcessEvaluator held(o, quiet());
  const auto reqs = requests(1, 10);
  const auto has = [](const std::vector<std::string>& argv, const std::string& flag, const std::string& value) {
    const auto it = std::find(argv.begin(), argv.end(), flag);
    return it != argv.end() && it + 1 != argv.end() && *(it + 1) == value;
  };
  EXPECT_TRUE(has(held.server_command(reqs[0], {7001, 7002, 7003}, "/logs"), "--synch-timeout-ms", "12500"));
  const auto keeper = held.player_command(reqs[0], 0, 7001, "/p.json");
  EXPECT_TRUE(has(keeper, "--server-timeout-ms", "12500"));
  EXPECT_TRUE(has(keeper, "--policy", "nn:/p.json"));
  EXPECT_TRUE(has(held.player_command(reqs[0], 4, 7001, "/p.json"), "--role", "taker"));
  o.kickoff = Kickoff::kTrainer;  // rcssserver's way: no minisim flag, players keep their default patience
  ProcessEvaluator trainer_kickoff(o, quiet());
  const auto server = trainer_kickoff.server_command(reqs[0], {7001, 7002, 7003}, "/logs");
  EXPECT_EQ(std::find(server.begin(), server.end(), "--synch-timeout-ms"), server.end());
  const auto player = trainer_kickoff.player_command(reqs[0], 0, 7001, "/p.json");
  EXPECT_EQ(std::find(player.begin(), player.end(), "--server-timeout-ms"), player.end());
  // Seeds as the in-process match derives them: keeper1's differs from taker1's and from another request's.
  const auto seed_of = [](const std::vector<std::string>& argv) {
    return *(std::find(argv.begin(), argv.end(), "--seed") + 1);
  };
  EXPECT_NE(seed_of(keeper), seed_of(held.player_command(reqs[0], 3, 7001, "/p.json")));
  EXPECT_NE(seed_of(keeper), seed_of(held.player_command(requests(2, 10)[1], 0, 7001, "/p.json")));
}

TEST_F(ProcessEvaluatorTest, WithoutTheHeldClockPlayersJoinInAChainWithTheMatchsGaps) {
  auto o = options("ok");
  o.kickoff = Kickoff::kServer;
  o.minisim_flags = false;
  o.join_cycles = keepaway::kSeededJoinGaps;
  ProcessEvaluator ev(o, quiet());
  const auto reqs = requests(1, 10);
  const auto gaps = ev.join_gaps(reqs[0]);
  ASSERT_EQ(gaps, keepaway::join_gaps(reqs[0].seed, 5));
  const auto value = [](const std::vector<std::string>& argv, const std::string& flag) {
    const auto it = std::find(argv.begin(), argv.end(), flag);
    return it == argv.end() || it + 1 == argv.end() ? std::string("-") : *(it + 1);
  };
  for (int i = 0; i < 5; ++i) {
    const auto argv = ev.player_command(reqs[0], i, 7001, "/m/policy.json");
    EXPECT_EQ(value(argv, "--join-after"), i == 0 ? "-" : "/m/join." + std::to_string(i)) << i;
    // The last one signals its first think, which tells the evaluator that everybody is in.
    EXPECT_EQ(value(argv, "--signal-join"),
              "/m/join." + std::to_string(i + 1) + ":" + std::to_string(i == 4 ? 1 : gaps[static_cast<std::size_t>(i)]))
        << i;
  }
  o.join_cycles = 0;  // no chain: every player as soon as the previous one is in
  const auto plain = ProcessEvaluator(o, quiet()).player_command(reqs[0], 2, 7001, "/m/policy.json");
  EXPECT_EQ(value(plain, "--join-after"), "-");
  o.kickoff = Kickoff::kHeld;  // held, the trainer releases the gaps' cycles itself
  o.minisim_flags = true;
  o.join_cycles = keepaway::kSeededJoinGaps;
  const auto held = ProcessEvaluator(o, quiet()).player_command(reqs[0], 2, 7001, "/m/policy.json");
  EXPECT_EQ(value(held, "--join-after"), "-");
}

TEST_F(ProcessEvaluatorTest, KickoffNamesRoundTrip) {
  for (Kickoff k : {Kickoff::kHeld, Kickoff::kTrainer, Kickoff::kServer})
    EXPECT_EQ(kickoff_from_name(kickoff_name(k)), k);
  EXPECT_THROW(kickoff_from_name("magic"), std::invalid_argument);
}

TEST_F(ProcessEvaluatorTest, ParallelJobsGiveTheSameResults) {
  auto o = options("ok");
  ProcessEvaluator serial(o, quiet());
  o.jobs = 3;
  ProcessEvaluator parallel(o, quiet());
  const auto reqs = requests(5, 3);
  const auto a = serial.evaluate(reqs);
  const auto b = parallel.evaluate(reqs);
  for (std::size_t i = 0; i < reqs.size(); ++i) EXPECT_EQ(a[i].durations_s, b[i].durations_s);
}

TEST_F(ProcessEvaluatorTest, RetriesACrashOnce) {
  ProcessEvaluator ev(options("crash-once"), quiet());
  const auto reqs = requests(1, 3);
  const auto results = ev.evaluate(reqs);
  EXPECT_EQ(results[0].durations_s, expected(ev, reqs[0]));
}

TEST_F(ProcessEvaluatorTest, RetriesAHangOnce) {
  auto o = options("hang-once");
  o.match_timeout_s = 0.5;
  ProcessEvaluator ev(o, quiet());
  const auto reqs = requests(1, 3);
  const auto results = ev.evaluate(reqs);
  EXPECT_EQ(results[0].durations_s, expected(ev, reqs[0]));
}

TEST_F(ProcessEvaluatorTest, TwoCrashesStopTheRunNamingTheMatchAndLogs) {
  ProcessEvaluator ev(options("crash"), quiet());
  const auto reqs = requests(1, 3);
  try {
    ev.evaluate(reqs);
    FAIL() << "no error";
  } catch (const EvaluationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("match m0 failed twice"), std::string::npos) << what;
    EXPECT_NE(what.find("the server ended (exit status 3)"), std::string::npos) << what;
    EXPECT_NE(what.find((work_ / "m0-a1").string()), std::string::npos) << what;
    EXPECT_NE(what.find((work_ / "m0-a2").string()), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(work_ / "m0-a2" / "server.log"));  // failed logs are kept
}

TEST_F(ProcessEvaluatorTest, TwoHangsTimeOut) {
  auto o = options("hang");
  o.match_timeout_s = 0.3;
  ProcessEvaluator ev(o, quiet());
  const auto reqs = requests(1, 3);
  try {
    ev.evaluate(reqs);
    FAIL() << "no error";
  } catch (const EvaluationError& e) {
    EXPECT_NE(std::string(e.what()).find("timed out"), std::string::npos) << e.what();
  }
}

TEST_F(ProcessEvaluatorTest, ShortLogIsAFailureNotAZeroFitness) {
  ProcessEvaluator ev(options("partial"), quiet());
  const auto reqs = requests(1, 4);
  try {
    ev.evaluate(reqs);
    FAIL() << "no error";
  } catch (const EvaluationError& e) {
    EXPECT_NE(std::string(e.what()).find("after 3 of 4 episodes"), std::string::npos) << e.what();
  }
}

TEST_F(ProcessEvaluatorTest, BadOptionsAreRefused) {
  auto o = options("ok");
  o.jobs = 0;
  EXPECT_THROW(ProcessEvaluator(o, quiet()), std::invalid_argument);
  o = options("ok");
  o.write_policy = nullptr;
  EXPECT_THROW(ProcessEvaluator(o, quiet()), std::invalid_argument);
  o = options("ok");
  o.kickoff = Kickoff::kHeld;
  o.minisim_flags = false;  // a real rcssserver cannot hold the clock
  EXPECT_THROW(ProcessEvaluator(o, quiet()), std::invalid_argument);
}

}  // namespace
}  // namespace trainer
