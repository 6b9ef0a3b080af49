// Integration: minisim (synchronous keepaway) with 3 keeper and 2 taker processes for 20 episodes; checks the .kwy log,
// and Sarsa keepers learning over UDP into one weight file.
// With RCSSSERVER set, the same players on that real rcssserver keep the ball as the classic hand-coded keepers do.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::slurp;

// Plays minisim with 3 keepers (`keeper_args` after the usual flags) and 2 hand-coded takers for `episodes`
// episodes in `dir`; checks that every process ends cleanly and returns the kwy log's path.
fs::path play_minisim_match(const fs::path& dir, const std::vector<std::string>& keeper_args, int episodes) {
  const std::string bin = KA_BIN_DIR;
  fs::create_directories(dir);
  const int port = ka::test::free_port_triple();
  const std::string p = std::to_string(port);
  std::vector<std::string> server_args = ka::test::classic_server_args(dir, port, 0);
  server_args.insert(server_args.begin(), bin + "/minisim");
  server_args.insert(server_args.end(), {"--max-episodes", std::to_string(episodes), "--seed", "7"});
  auto server = std::make_unique<ChildProcess>(server_args, dir / "minisim.log");
  EXPECT_TRUE(ka::test::wait_udp_ports_bound(port, 3, std::chrono::seconds(20))) << slurp(dir / "minisim.log");
  std::vector<std::unique_ptr<ChildProcess>> players;
  for (int i = 1; i <= 5; ++i) {
    const bool keeper = i <= 3;
    std::vector<std::string> argv{bin + "/keepaway_player",
                                  "--role",
                                  keeper ? "keeper" : "taker",
                                  "--keepers",
                                  "3",
                                  "--takers",
                                  "2",
                                  "--host",
                                  "127.0.0.1",
                                  "--port",
                                  p,
                                  "--team",
                                  keeper ? "Keepers" : "Takers",
                                  "--seed",
                                  std::to_string(100 + i),
                                  "--server-timeout-ms",
                                  "2000"};
    if (keeper) argv.insert(argv.end(), keeper_args.begin(), keeper_args.end());
    players.push_back(std::make_unique<ChildProcess>(argv, dir / ("player" + std::to_string(i) + ".log")));
    // Keepers first (the left side): each player joins once the one before it is in.
    const fs::path log = dir / ("player" + std::to_string(i) + ".log");
    EXPECT_TRUE(ka::test::wait_for_text(log, "connected as", std::chrono::seconds(20))) << slurp(log);
  }
  const auto status = server->wait_for(std::chrono::seconds(90));
  EXPECT_TRUE(status.has_value()) << "minisim did not finish " << episodes << " episodes in 90 s; log:\n"
                                  << slurp(dir / "minisim.log");
  if (status) {
    EXPECT_EQ(*status, 0) << slurp(dir / "minisim.log");
  }
  // Players notice the server is gone and exit cleanly by themselves.
  for (std::size_t i = 0; i < players.size(); ++i) {
    const auto st = players[i]->wait_for(std::chrono::seconds(10));
    EXPECT_TRUE(st.has_value()) << "a player did not exit after the server went away";
    if (st) {
      EXPECT_EQ(*st, 0) << slurp(dir / ("player" + std::to_string(i + 1) + ".log"));
    }
  }
  return dir / "kwy.kwy";
}

TEST(KeepawayMatch, ThreeKeepersTwoTakersPlayTwentyEpisodesOnMinisim) {
  const fs::path dir = fs::temp_directory_path() / ("ka_keepaway_it_" + std::to_string(::getpid()));
  const fs::path kwy_path = play_minisim_match(dir, {"--policy", "hand"}, 20);
  const std::string p1 = slurp(dir / "player1.log");
  EXPECT_NE(p1.find("seed 101"), std::string::npos) << p1;
  EXPECT_NE(p1.find("went away"), std::string::npos) << p1;

  std::ifstream kwy(kwy_path);
  ASSERT_TRUE(kwy.good()) << "no kwy.kwy in " << dir;
  std::string line;
  int episodes = 0;
  long cycles = 0;
  while (std::getline(kwy, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int n = 0, start = 0, end = 0, duration = 0;
    std::string how;
    ASSERT_TRUE(fields >> n >> start >> end >> duration >> how) << line;
    EXPECT_TRUE(how == "o" || how == "t") << line;
    EXPECT_EQ(duration, end - start) << line;
    EXPECT_GT(duration, 0) << line;
    cycles += duration;
    ++episodes;
  }
  EXPECT_GE(episodes, 20);
  // Hand-coded keepers should keep the ball clearly longer than the ~30 cycles of always-hold.
  EXPECT_GT(cycles / std::max(episodes, 1), 35);
  fs::remove_all(dir);
}

// Every keeper process learns into one weight file over UDP, as in the classic set-up; a second match continues
// from it, and greedy play reads it.
TEST(KeepawayMatch, SarsaKeepersLearnOverUdpIntoOneWeightFile) {
  const fs::path dir = fs::temp_directory_path() / ("ka_keepaway_sarsa_" + std::to_string(::getpid()));
  const std::string weights = (dir / "weights.json").string();
  (void)play_minisim_match(dir / "a", {"--policy", "sarsa:" + weights, "--learn", "--save-every", "5"}, 20);
  auto tables = [&] {
    std::vector<std::pair<long, long>> out;  // episodes, updates per keeper
    const auto doc = nlohmann::json::parse(slurp(weights));
    for (const auto& t : doc.at("tables")) out.emplace_back(t.at("episodes").get<long>(), t.at("updates").get<long>());
    return out;
  };
  ASSERT_TRUE(fs::exists(weights)) << slurp(dir / "a" / "player1.log");
  const auto first = tables();
  ASSERT_EQ(first.size(), 3u);
  long episodes = 0;
  for (const auto& [e, u] : first) {
    EXPECT_GT(u, 0);
    episodes += e;
  }
  EXPECT_GE(episodes, 20);  // every episode ends a learning episode of at least one keeper
  (void)play_minisim_match(dir / "b", {"--policy", "sarsa:" + weights, "--learn"}, 10);
  const auto second = tables();
  ASSERT_EQ(second.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GE(second[k].second, first[k].second);
  EXPECT_GT(second[0].second + second[1].second + second[2].second,
            first[0].second + first[1].second + first[2].second);
  const fs::path kwy = play_minisim_match(dir / "c", {"--policy", "sarsa:" + weights}, 5);
  EXPECT_TRUE(fs::exists(kwy));
  EXPECT_EQ(tables(), second);  // greedy play does not write
  fs::remove_all(dir);
}

/// Episode durations (cycles) of a .kwy log; empty when there is none yet.
std::vector<int> kwy_durations(const fs::path& file) {
  std::vector<int> out;
  std::ifstream kwy(file);
  std::string line;
  while (std::getline(kwy, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int n = 0, start = 0, end = 0, duration = 0;
    if (fields >> n >> start >> end >> duration) out.push_back(duration);
  }
  return out;
}

// Needs a real server: RCSSSERVER=/path/to/rcssserver (CI has none, so there it says it was skipped). Before the
// fixes of the real-server issue our hand-coded keepers kept the ball 3.8 s there; the classic players keep it
// 14.8-16.7 s. 40 episodes (std about 11 s) put the mean far above 8 s unless something is broken.
TEST(KeepawayMatch, HandCodedKeepersKeepTheBallOnARealRcssserver) {
  const char* rcss = std::getenv("RCSSSERVER");
  if (rcss == nullptr || *rcss == '\0') GTEST_SKIP() << "RCSSSERVER is not set: no real rcssserver to play on";
  const std::string bin = KA_BIN_DIR;
  const fs::path dir = fs::temp_directory_path() / ("ka_keepaway_rcss_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int port = ka::test::free_port_triple();
  const std::string p = std::to_string(port);
  std::vector<std::string> server_args = ka::test::classic_server_args(dir, port, 1);
  server_args.insert(server_args.begin(),
                     {"/usr/bin/env", "HOME=" + dir.string(), "RCSS_CONF_DIR=" + dir.string(), rcss});
  auto server = std::make_unique<ChildProcess>(server_args, dir / "rcssserver.log", dir);
  ASSERT_TRUE(ka::test::wait_udp_ports_bound(port, 3, std::chrono::seconds(20))) << slurp(dir / "rcssserver.log");
  std::vector<std::unique_ptr<ChildProcess>> players;
  for (int i = 1; i <= 5; ++i) {
    const bool keeper = i <= 3;
    players.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{bin + "/keepaway_player", "--role", keeper ? "keeper" : "taker", "--port", p, "--team",
                                 keeper ? "keepers" : "takers", "--policy", "hand", "--seed", std::to_string(200 + i),
                                 "--server-timeout-ms", "3000"},
        dir / ("player" + std::to_string(i) + ".log")));
    // Keepers first (the left side): each player joins once the one before it is in.
    const fs::path log = dir / ("player" + std::to_string(i) + ".log");
    ASSERT_TRUE(ka::test::wait_for_text(log, "connected as", std::chrono::seconds(20))) << slurp(log);
  }
  constexpr int kEpisodes = 40;
  std::vector<int> durations;
  for (int waited_s = 0; waited_s < 120; ++waited_s) {
    durations = kwy_durations(dir / "kwy.kwy");
    if (static_cast<int>(durations.size()) >= kEpisodes) break;
    ASSERT_FALSE(server->wait_for(std::chrono::milliseconds(1000)).has_value()) << "rcssserver ended early; its log:\n"
                                                                                << slurp(dir / "rcssserver.log");
  }
  server->stop();
  ASSERT_GE(static_cast<int>(durations.size()), kEpisodes) << "rcssserver played too few episodes in 120 s";
  durations.resize(kEpisodes);
  double mean_s = 0.0;
  for (int d : durations) mean_s += d / 10.0 / kEpisodes;
  EXPECT_GT(mean_s, 8.0) << "hand-coded keepers on " << rcss;
  for (auto& pl : players) pl->stop();
  fs::remove_all(dir);
}

}  // namespace
