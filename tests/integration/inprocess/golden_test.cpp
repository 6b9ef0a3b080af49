// Golden test: for fixed seeds, minisim + 5 keepaway_player processes over UDP (synchronous mode; a trainer holds
// the clock until all have joined, then starts play) and the in-process match write the same .kwy log, cycle for cycle.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "trainer/inprocess/in_process_match.hpp"

extern char** environ;

namespace trainer::inprocess {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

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

int free_port_triple(unsigned salt) {
  for (unsigned i = 0; i < 200; ++i) {
    const int p = 21000 + static_cast<int>((static_cast<unsigned>(::getpid()) * 7919u + (i + salt) * 104729u) % 39000u);
    if (ports_free(p)) return p;
  }
  return -1;
}

/// A child process with its output in a file; killed and reaped on destruction.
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
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return status;
      }
      if (std::chrono::steady_clock::now() > end) return std::nullopt;
      std::this_thread::sleep_for(20ms);
    }
    return std::nullopt;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    if (!wait_for(3s)) {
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

bool wait_for_text(const fs::path& file, const std::string& text, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (slurp(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

/// Sends one datagram (with rcssserver's NUL) from `fd` to 127.0.0.1:port.
void send_to(int fd, int port, const std::string& text) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::string payload = text + std::string(1, '\0');
  ::sendto(fd, payload.data(), payload.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
}

/// Receives one datagram on `fd` within `timeout_ms` (empty on timeout).
std::string receive_from(int fd, int timeout_ms) {
  timeval tv{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char buf[8192];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const auto n = ::recvfrom(fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n <= 0) return {};
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

/// The UDP match of `setup`: minisim; a trainer with (eye on), whose pending (done) holds the synchronous clock
/// while keepers then takers join one by one; then (start), (eye off), (done). Returns the .kwy text.
std::string udp_match(const MatchSetup& setup, int episodes, const fs::path& dir) {
  const std::string bin = KA_BIN_DIR;
  const int port = free_port_triple(static_cast<unsigned>(setup.seed));
  if (port < 0) return "no free ports";
  std::vector<std::string> server = {bin + "/minisim"};
  for (const auto& t : classic_server_tokens(setup)) {
    if (t != "server::keepaway_logging=false") server.push_back(t);
  }
  const std::uint64_t server_seed = match_stream_seed(setup.seed, "server");
  for (const std::string& t : std::vector<std::string>{"server::keepaway_logging=true", "server::keepaway_log_dir=" + dir.string(), std::string("server::keepaway_log_fixed=true"),
        std::string("server::keepaway_log_fixed_name=kwy"), "server::port=" + std::to_string(port),
        "server::coach_port=" + std::to_string(port + 1), "server::olcoach_port=" + std::to_string(port + 2),
        std::string("--max-episodes"), std::to_string(episodes), std::string("--seed"), std::to_string(server_seed),
        std::string("--synch-timeout-ms"), std::string("60000")}) {
    server.push_back(t);
  }
  Child srv(server, dir / "minisim.log");
  if (!srv.started() || !wait_for_text(dir / "minisim.log", "listening", 5s)) return "minisim did not start";
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  send_to(fd, port + 1, "(init (version 15))");
  const std::string hello = receive_from(fd, 3000);
  if (hello.rfind("(init ok", 0) != 0) return "the trainer was not accepted: " + hello;
  // The server replies from a per-client port: talk to that one from now on (either port is accepted).
  send_to(fd, port + 1, "(eye on)");
  std::vector<std::unique_ptr<Child>> players;
  for (int i = 0; i < setup.keepers + setup.takers; ++i) {
    const bool keeper = i < setup.keepers;
    const fs::path log = dir / ("player" + std::to_string(i + 1) + ".log");
    players.push_back(std::make_unique<Child>(
        std::vector<std::string>{bin + "/keepaway_player", "--role", keeper ? "keeper" : "taker", "--keepers",
                                 std::to_string(setup.keepers), "--takers", std::to_string(setup.takers), "--host",
                                 "127.0.0.1", "--port", std::to_string(port), "--team", keeper ? "keepers" : "takers",
                                 "--policy", "hand", "--seed",
                                 std::to_string(match_stream_seed(setup.seed, agent_stream_name(setup, i))),
                                 "--server-timeout-ms", "20000"},
        log));
    if (!wait_for_text(log, "connected as", 10s)) return "player " + std::to_string(i + 1) + " did not connect";
  }
  send_to(fd, port + 1, "(start)");
  send_to(fd, port + 1, "(eye off)");
  send_to(fd, port + 1, "(done)");
  const auto status = srv.wait_for(60s);
  if (!status) return "minisim did not finish:\n" + slurp(dir / "minisim.log");
  return slurp(dir / "kwy.kwy");
}

TEST(InProcessGolden, UdpAndInProcessMatchesWriteTheSameEpisodeLog) {
  const fs::path dir = fs::temp_directory_path() / ("ka_inproc_golden_" + std::to_string(::getpid()));
  constexpr int kEpisodes = 10;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    MatchSetup setup;
    setup.seed = seed;
    const std::string udp = udp_match(setup, kEpisodes, dir);
    MatchOptions o;
    o.setup = setup;
    InProcessMatch m(std::move(o));
    m.run(kEpisodes);
    std::vector<EpisodeRecord> udp_eps;
    ASSERT_NO_THROW(udp_eps = parse_kwy_text(udp)) << udp;
    ASSERT_GE(udp_eps.size(), static_cast<std::size_t>(kEpisodes)) << udp;
    udp_eps.resize(kEpisodes);
    std::vector<EpisodeRecord> in_eps(m.episodes().begin(), m.episodes().begin() + kEpisodes);
    for (int e = 0; e < kEpisodes; ++e) {
      EXPECT_EQ(udp_eps[e].start, in_eps[e].start) << "seed " << seed << " episode " << e + 1;
      EXPECT_EQ(udp_eps[e].end, in_eps[e].end) << "seed " << seed << " episode " << e + 1;
      EXPECT_EQ(udp_eps[e].reason, in_eps[e].reason) << "seed " << seed << " episode " << e + 1;
    }
    // byte for byte: header and every episode line
    EXPECT_EQ(udp, m.kwy_text()) << "seed " << seed;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trainer::inprocess
