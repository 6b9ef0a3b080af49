// Integration: minisim (synchronous keepaway) with 3 keeper and 2 taker processes for 20 episodes; checks the .kwy log.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// True when UDP ports p, p+1, p+2 can all be bound on 127.0.0.1 right now.
bool ports_free(int p) {
  std::vector<int> fds;
  bool ok = true;
  for (int q = p; q < p + 3 && ok; ++q) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(q));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    if (fd >= 0) fds.push_back(fd);
  }
  for (int fd : fds) ::close(fd);
  return ok;
}

int free_port_triple() {
  for (int i = 0; i < 200; ++i) {
    const int p = 20000 + static_cast<int>((static_cast<unsigned>(::getpid()) * 7919u + static_cast<unsigned>(i) * 104729u) % 40000u);
    if (ports_free(p)) return p;
  }
  return -1;
}

// A child process with stdout and stderr sent to a file; killed and reaped on destruction.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool started() const { return pid_ > 0; }
  // Waits up to `timeout` for the exit; returns the wait status, or nullopt on timeout.
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        return status;
      }
      if (std::chrono::steady_clock::now() > end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    if (!wait_for(std::chrono::seconds(3))) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
    }
  }

 private:
  pid_t pid_ = -1;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(KeepawayMatch, ThreeKeepersTwoTakersPlayTwentyEpisodesOnMinisim) {
  const std::string bin = KA_BIN_DIR;
  const fs::path dir = fs::temp_directory_path() / ("ka_keepaway_it_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int port = free_port_triple();
  ASSERT_GT(port, 0) << "no free UDP ports";
  const std::string p = std::to_string(port);
  std::vector<std::string> server_args = {
      bin + "/minisim", "server::synch_mode=true", "server::keepaway=true", "server::keepaway_start=0",
      "server::keepaway_logging=true", "server::keepaway_log_dir=" + dir.string(), "server::keepaway_log_fixed=true",
      "server::keepaway_log_fixed_name=kwy", "server::half_time=-1", "server::use_offside=false",
      "server::forbid_kick_off_offside=false", "server::drop_ball_time=0", "server::stamina_inc_max=3500",
      "server::synch_offset=80", "server::visible_angle=360", "server::game_logging=false", "server::text_logging=false",
      "server::port=" + p, "server::coach_port=" + std::to_string(port + 1), "server::olcoach_port=" + std::to_string(port + 2),
      "--max-episodes", "20", "--seed", "7"};
  auto server = std::make_unique<Child>(server_args, dir / "minisim.log");
  ASSERT_TRUE(server->started());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<std::unique_ptr<Child>> players;
  for (int i = 1; i <= 5; ++i) {
    const bool keeper = i <= 3;
    players.push_back(std::make_unique<Child>(
        std::vector<std::string>{bin + "/keepaway_player", "--role", keeper ? "keeper" : "taker", "--keepers", "3", "--takers", "2",
                                 "--host", "127.0.0.1", "--port", p, "--team", keeper ? "Keepers" : "Takers", "--policy", "hand",
                                 "--seed", std::to_string(100 + i), "--server-timeout-ms", "2000"},
        dir / ("player" + std::to_string(i) + ".log")));
    ASSERT_TRUE(players.back()->started());
    if (i == 3) std::this_thread::sleep_for(std::chrono::milliseconds(200));  // keepers first: the left side
  }
  const auto status = server->wait_for(std::chrono::seconds(60));
  ASSERT_TRUE(status.has_value()) << "minisim did not finish 20 episodes in 60 s; log:\n" << slurp(dir / "minisim.log");
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << slurp(dir / "minisim.log");
  // Players notice the server is gone and exit cleanly by themselves.
  for (auto& pl : players) {
    const auto st = pl->wait_for(std::chrono::seconds(10));
    ASSERT_TRUE(st.has_value()) << "a player did not exit after the server went away";
    EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0);
  }
  const std::string p1 = slurp(dir / "player1.log");
  EXPECT_NE(p1.find("seed 101"), std::string::npos) << p1;
  EXPECT_NE(p1.find("went away"), std::string::npos) << p1;

  std::ifstream kwy(dir / "kwy.kwy");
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

}  // namespace
