// Integration: monitors on a minisim match over UDP. Two monitors (protocol 3 and 4) watch a synchronous match of our
// players joined in the seeded chain; one goes away without a word halfway. The match's .kwy is the same as without
// monitors for the same seed, and the shows the monitors got have the fields rcssserver 15.0.1's have.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"
#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::slurp;

/// A monitor: sends (dispinit version V) and keeps every datagram until it stops or has `quit_after` of them.
class TestMonitor {
 public:
  TestMonitor(int port, int version, int quit_after) : quit_after_(quit_after) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const std::string init = "(dispinit version " + std::to_string(version) + ")";
    ::sendto(fd_, init.c_str(), init.size() + 1, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    thread_ = std::thread([this] {
      char buf[65536];
      while (!stop_) {
        const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n <= 0) continue;
        got_.emplace_back(buf, static_cast<std::size_t>(n) - (buf[n - 1] == '\0' ? 1 : 0));
        if (quit_after_ > 0 && static_cast<int>(got_.size()) >= quit_after_) {
          ::close(fd_);  // gone: no dispbye; later shows find a closed port
          fd_ = -1;
          return;
        }
      }
    });
  }
  ~TestMonitor() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  /// Call after the match: the datagrams received.
  const std::vector<std::string>& datagrams() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return got_;
  }

 private:
  int fd_ = -1;
  int quit_after_;
  std::atomic<bool> stop_{false};
  std::vector<std::string> got_;
  std::thread thread_;
};

/// Plays `episodes` episodes of hand-coded keepers on minisim with seed `seed`, the players joined in the seeded
/// chain as scripts/benchmark_policies.sh joins them, with monitors of `versions` attached before the players (the
/// first of them leaves after `quit_after` datagrams). Returns the .kwy episode lines.
std::vector<std::string> play(const fs::path& dir, std::uint64_t seed, int episodes, const std::vector<int>& versions,
                              int quit_after, std::vector<std::vector<std::string>>* shows) {
  const std::string bin = KA_BIN_DIR;
  fs::create_directories(dir);
  const int port = ka::test::free_port_triple();
  const std::string p = std::to_string(port);
  std::vector<std::string> server_args = ka::test::classic_server_args(dir, port, 2);
  server_args.insert(server_args.begin(), bin + "/minisim");
  server_args.insert(server_args.end(), {"--max-episodes", std::to_string(episodes), "--seed", std::to_string(seed)});
  auto server = std::make_unique<ChildProcess>(server_args, dir / "minisim.log");
  EXPECT_TRUE(ka::test::wait_udp_ports_bound(port, 3, std::chrono::seconds(20)));
  std::vector<std::unique_ptr<TestMonitor>> monitors;
  for (std::size_t i = 0; i < versions.size(); ++i) {
    monitors.push_back(std::make_unique<TestMonitor>(port, versions[i], i == 0 ? quit_after : 0));
  }
  const auto gaps = keepaway::join_gaps(seed, 4);
  std::vector<std::unique_ptr<ChildProcess>> players;
  for (int j = 0; j < 5; ++j) {
    std::vector<std::string> argv{bin + "/keepaway_player",
                                  "--role",
                                  j < 3 ? "keeper" : "taker",
                                  "--port",
                                  p,
                                  "--team",
                                  j < 3 ? "keepers" : "takers",
                                  "--seed",
                                  std::to_string(seed * 100 + j + 1),
                                  "--server-timeout-ms",
                                  "3000",
                                  "--log-level",
                                  "warn"};
    if (j > 0) argv.insert(argv.end(), {"--join-after", (dir / ("join." + std::to_string(j))).string()});
    if (j < 4) {
      argv.insert(argv.end(), {"--signal-join", (dir / ("join." + std::to_string(j + 1))).string() + ":" +
                                                    std::to_string(gaps[static_cast<std::size_t>(j)])});
    }
    players.push_back(std::make_unique<ChildProcess>(argv, dir / ("player" + std::to_string(j) + ".log")));
  }
  const auto status = server->wait_for(std::chrono::seconds(120));
  EXPECT_TRUE(status.has_value()) << slurp(dir / "minisim.log");
  for (auto& pl : players) EXPECT_TRUE(pl->wait_for(std::chrono::seconds(10)).has_value());
  if (shows) {
    for (auto& m : monitors) shows->push_back(m->datagrams());
  }
  std::vector<std::string> lines;
  std::ifstream kwy(dir / "kwy.kwy");
  for (std::string line; std::getline(kwy, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

TEST(MonitorMatch, MonitorsComingAndGoingChangeNothingForThePlayers) {
  const fs::path dir = fs::temp_directory_path() / ("ka_monitor_match_" + std::to_string(::getpid()));
  const auto plain = play(dir / "plain", 7, 6, {}, 0, nullptr);
  ASSERT_EQ(plain.size(), 6u);
  std::vector<std::vector<std::string>> got;
  const auto watched = play(dir / "watched", 7, 6, {3, 4}, 150, &got);
  EXPECT_EQ(watched, plain);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].size(), 150u);  // the one that left
  EXPECT_GT(got[1].size(), 300u);
  // The v4 monitor's shows: 22 player slots, keepers and takers in play with stamina capacities, play_on.
  int play_on_shows = 0;
  for (const auto& d : got[1]) {
    if (d.rfind("(show ", 0) != 0) continue;
    rcss::protocol::GameLog log;
    const auto err = rcss::protocol::GameLogReader().read("ULG5\n" + d + "\n", log);
    ASSERT_FALSE(err.has_value()) << err->to_string();
    const auto& s = log.shows.front();
    ASSERT_EQ(s.players.size(), 22u);
    EXPECT_TRUE(s.players[0].stamina_capacity.has_value());
    if (s.play_mode_id == 3) {
      ++play_on_shows;
      EXPECT_TRUE(s.players[0].enabled() && s.players[11].enabled());
    }
  }
  EXPECT_GT(play_on_shows, 100);
  EXPECT_EQ(got[1][0].rfind("(server_param ", 0), 0u);
  fs::remove_all(dir);
}

}  // namespace
