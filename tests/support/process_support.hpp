// Helpers of the tests that spawn processes and talk UDP: free ports, a child-process guard that always reaps,
// temporary directories, file slurp / wait-for-text, and a UDP client that talks to a server as rcssserver clients do.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ka::test {

/// Whether UDP ports base .. base+count-1 can all be bound on 127.0.0.1 right now.
inline bool udp_ports_free(int base, int count = 3) {
  std::vector<int> fds;
  bool ok = true;
  for (int port = base; port < base + count && ok; ++port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    if (fd >= 0) fds.push_back(fd);
  }
  for (int fd : fds) ::close(fd);
  return ok;
}

/// Polls until a server has bound all of UDP ports base .. base+count-1 (true) or `timeout` has passed (false).
inline bool wait_udp_ports_bound(int base, int count, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool all = true;
    for (int p = base; p < base + count && all; ++p) all = !udp_ports_free(p, 1);
    if (all) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

/// A base port P such that P, P+1 and P+2 are free for UDP on 127.0.0.1 right now, drawn below Linux's ephemeral
/// range (32768+) so reply sockets bound to port 0 cannot take it. Throws std::runtime_error after 200 tries.
inline int free_port_triple() {
  std::mt19937 rng(static_cast<unsigned>(::getpid()) * 7919u + static_cast<unsigned>(std::random_device{}()));
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int base = 20000 + static_cast<int>(rng() % 12000u);
    if (udp_ports_free(base)) return base;
  }
  throw std::runtime_error("no free UDP port triple");
}

/// A running program with stdout and stderr in a file (truncated). The destructor (or stop()) sends SIGTERM,
/// waits, then SIGKILLs; the child is always reaped.
class ChildProcess {
 public:
  /// Starts argv[0] (a path) with `argv`, in `cwd` (empty: this process's directory). Throws std::runtime_error
  /// when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& output,
               const std::filesystem::path& cwd = {}) {
    if (argv.empty()) throw std::runtime_error("ChildProcess: empty command");
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    const int rc = posix_spawn(&pid_, argv[0].c_str(), &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  /// Waits up to `timeout` for the exit; the exit code (128 + signal number when killed, -1 when it was reaped
  /// elsewhere), or nullopt while it still runs. Once it has ended, every call returns the same code.
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!code_) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (r < 0 && errno != EINTR) {
        code_ = -1;  // not a child of this process (any more): nothing left to reap
        break;
      }
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code_;
  }

  /// Sends `sig` to the child while it runs.
  void signal(int sig) {
    if (!code_) ::kill(pid_, sig);
  }

  /// SIGTERM, up to `grace` to exit, then SIGKILL; reaps the child and returns its exit code (as wait_for).
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(5)) {
    if (!code_) {
      ::kill(pid_, SIGTERM);
      if (!wait_for(grace)) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
    }
    return *code_;
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> code_;
};

/// A fresh temporary directory named after `prefix`, the process and a counter; removed with its contents at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ka_test")
      : path_(std::filesystem::temp_directory_path() /
              (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(next_index()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  static int next_index() {
    static int n = 0;  // per test binary; tests spawn from one thread
    return n++;
  }
  std::filesystem::path path_;
};

/// The whole content of a file (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The lines of a file.
inline std::vector<std::string> read_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A trainer run's generations.csv without its last (wall seconds) column: what a seed determines.
inline std::string deterministic_columns(const std::filesystem::path& csv) {
  std::istringstream in(slurp(csv));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

/// Polls `file` until it contains `text` (true) or `timeout` has passed (false).
inline bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                          std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (slurp(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// A UDP client as rcssserver clients are: send to the server's port, then to the reply port of the first answer.
class UdpClient {
 public:
  UdpClient() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {}
  ~UdpClient() { ::close(fd_); }
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  /// Sends `text` (NUL-terminated unless `nul` is false) to 127.0.0.1:`port`, or to the learnt reply port when
  /// port is 0.
  void send(const std::string& text, int port = 0, bool nul = true) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port != 0 ? port : reply_port_));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::sendto(fd_, text.c_str(), text.size() + (nul ? 1 : 0), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  /// The next datagram without its trailing NULs, or nullopt after `timeout_ms`.
  std::optional<std::string> receive(int timeout_ms = 3000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buf[16384];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return std::nullopt;
    if (reply_port_ == 0) reply_port_ = ntohs(from.sin_port);
    std::string s(buf, static_cast<std::size_t>(n));
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  /// Receives until a message starting with `prefix` arrives (returned), collecting every message on the way.
  std::optional<std::string> receive_until(const std::string& prefix, std::vector<std::string>* seen = nullptr,
                                           int timeout_ms = 3000) {
    for (;;) {
      auto m = receive(timeout_ms);
      if (!m) return std::nullopt;
      if (seen) seen->push_back(*m);
      if (m->rfind(prefix, 0) == 0) return m;
    }
  }
  /// The server's reply port learnt from the first answer (0 before it).
  int reply_port() const { return reply_port_; }

 private:
  int fd_;
  int reply_port_ = 0;
};

/// "sense_body" for "(sense_body 0 ...)".
inline std::string head_of(const std::string& msg) {
  const auto end = msg.find_first_of(" )", 1);
  return msg.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

/// The classic keepaway set-up as server tokens, as scripts/lib_match.sh's ka_classic_server_args gives them:
/// synchronous keepaway, the episode log as `log_dir`/kwy.kwy, no game or text log, the three ports from `port`, and
/// keepaway_start (seconds after the first step, -1: a trainer's start).
inline std::vector<std::string> classic_server_args(const std::filesystem::path& log_dir, int port,
                                                    int keepaway_start) {
  return {"server::synch_mode=true",
          "server::keepaway=true",
          "server::keepaway_start=" + std::to_string(keepaway_start),
          "server::keepaway_logging=true",
          "server::keepaway_log_dir=" + log_dir.string(),
          "server::keepaway_log_fixed=true",
          "server::keepaway_log_fixed_name=kwy",
          "server::half_time=-1",
          "server::use_offside=false",
          "server::forbid_kick_off_offside=false",
          "server::drop_ball_time=0",
          "server::stamina_inc_max=3500",
          "server::synch_offset=80",
          "server::visible_angle=360",
          "server::game_logging=false",
          "server::text_logging=false",
          "server::port=" + std::to_string(port),
          "server::coach_port=" + std::to_string(port + 1),
          "server::olcoach_port=" + std::to_string(port + 2)};
}

/// What a program run to its end printed (stdout and stderr) and its exit status.
struct ProgramRun {
  int status = -1;
  std::string output;
};

/// Runs `argv` in a scratch directory until it exits (stopped after `timeout`); its status and output.
inline ProgramRun run_program(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  TempDir dir("ka_run");
  const auto out = dir.path() / "out.txt";
  int status = -1;
  {
    ChildProcess p(argv, out);
    p.wait_for(timeout);
    status = p.stop();
  }
  return {status, slurp(out)};
}

}  // namespace ka::test
