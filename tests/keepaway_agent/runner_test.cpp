// The join chain around a player's cycle (run_player): the signal file at the N-th think, the wait for join_after.
#include "keepaway_agent/runner.hpp"

#include <gtest/gtest.h>

#include <spdlog/sinks/null_sink.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process_support.hpp"

namespace keepaway {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kBody =
    " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0) "
    "(turn_neck 0) (catch 0) (move 0) (change_view 0))";

struct RunnerTest : ::testing::Test {
  /// A taker whose server (the loopback's other end) has already sent the init reply and `thinks` cycles.
  std::unique_ptr<KeepawayPlayer> taker(int thinks) {
    ends = rcss::client::make_loopback_pair();
    AgentConfig cfg;
    cfg.role = Role::kTaker;
    auto p = std::make_unique<KeepawayPlayer>(*ends.first, cfg, nullptr, std::mt19937_64(1), log);
    ends.second->send("(init r 1 before_kick_off)");
    ends.second->send("(server_param (synch_mode 1))");
    for (int t = 1; t <= thinks; ++t) {
      ends.second->send("(sense_body 0" + kBody);
      ends.second->send("(think)");
    }
    return p;
  }
  ka::test::TempDir temp{"runner_test"};
  const fs::path& dir = temp.path();
  std::shared_ptr<spdlog::logger> log =
      std::make_shared<spdlog::logger>("runner_test", std::make_shared<spdlog::sinks::null_sink_mt>());
  std::pair<std::unique_ptr<rcss::client::DatagramChannel>, std::unique_ptr<rcss::client::DatagramChannel>> ends;
};

TEST_F(RunnerTest, SignalsTheNextPlayerAtTheNthThink) {
  auto player = taker(5);
  RunOptions o;
  o.max_cycles = 3;
  o.signal_file = dir / "join.2";
  o.signal_after_thinks = 3;
  EXPECT_EQ(run_player(*player, o, *log), RunEnd::kCycleLimit);
  ASSERT_TRUE(fs::exists(o.signal_file));
  std::ifstream in(o.signal_file);
  int n = 0;
  in >> n;
  EXPECT_EQ(n, 3);
}

TEST_F(RunnerTest, NoSignalBeforeTheNthThink) {
  auto player = taker(3);
  RunOptions o;
  o.max_cycles = 3;
  o.signal_file = dir / "join.2";
  o.signal_after_thinks = 4;
  EXPECT_EQ(run_player(*player, o, *log), RunEnd::kCycleLimit);
  EXPECT_FALSE(fs::exists(o.signal_file));
}

TEST_F(RunnerTest, WaitsForJoinAfterAndGivesUpNamingIt) {
  auto player = taker(1);
  RunOptions o;
  o.join_after = dir / "never";
  o.join_wait_limit = 50ms;
  try {
    run_player(*player, o, *log);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--join-after: " + o.join_after.string() + " did not appear"),
              std::string::npos)
        << e.what();
  }
  std::string init;
  EXPECT_FALSE(ends.second->try_receive(init)) << "the init was sent before its turn: " << init;
}

TEST_F(RunnerTest, ARefusedInitIsAnError) {
  ends = rcss::client::make_loopback_pair();
  AgentConfig cfg;
  cfg.role = Role::kTaker;
  KeepawayPlayer player(*ends.first, cfg, nullptr, std::mt19937_64(1), log);
  ends.second->send("(error no_more_team_or_player_or_goalie)");
  EXPECT_THROW(run_player(player, RunOptions{}, *log), std::runtime_error);
}

}  // namespace
}  // namespace keepaway
