// Helpers of minisim's end-to-end tests: free UDP ports, a child-process guard that always reaps, a UDP test client.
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

namespace minisim::test {

/// A base port P such that P, P+1 and P+2 are free for UDP on 127.0.0.1 right now.
inline int free_port_triple() {
  std::mt19937 rng(static_cast<unsigned>(::getpid()) * 7919u + static_cast<unsigned>(std::random_device{}()));
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int base = 20000 + static_cast<int>(rng() % 30000);
    bool ok = true;
    std::vector<int> fds;
    for (int i = 0; i < 3 && ok; ++i) {
      const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(base + i));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      fds.push_back(fd);
    }
    for (int fd : fds) ::close(fd);
    if (ok) return base;
  }
  throw std::runtime_error("no free UDP ports");
}

/// Runs a program; the destructor sends SIGTERM, waits up to 5 s, then SIGKILLs and reaps. Output goes to a file.
class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& cwd,
               const std::filesystem::path& output) {
    std::vector<std::string> all{program};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    const int rc = posix_spawn(&pid_, program.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + program);
  }
  ~ChildProcess() {
    if (pid_ <= 0 || exited_) return;
    ::kill(pid_, SIGTERM);
    if (!wait_for(std::chrono::seconds(5))) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits for the exit; returns the exit code, or nullopt after `timeout`.
  std::optional<int> wait_for(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!exited_) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code_;
  }
  void signal(int sig) { ::kill(pid_, sig); }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int code_ = -1;
};

/// A UDP client as rcssserver clients are: send to the server's port, then to the reply port of the first answer.
class UdpClient {
 public:
  UdpClient() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {}
  ~UdpClient() { ::close(fd_); }
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  /// Sends `text` (NUL-terminated unless `nul` is false) to `port`, or to the learnt reply port when port is 0.
  void send(const std::string& text, int port = 0, bool nul = true) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port != 0 ? port : reply_port_));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::sendto(fd_, text.c_str(), text.size() + (nul ? 1 : 0), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  /// The next datagram without its NUL, or nullopt after `timeout_ms`.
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
    if (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  /// Receives until a message starting with `prefix` arrives (returned), collecting the heads on the way.
  std::optional<std::string> receive_until(const std::string& prefix, std::vector<std::string>* seen = nullptr,
                                           int timeout_ms = 3000) {
    for (;;) {
      auto m = receive(timeout_ms);
      if (!m) return std::nullopt;
      if (seen) seen->push_back(*m);
      if (m->rfind(prefix, 0) == 0) return m;
    }
  }

 private:
  int fd_;
  int reply_port_ = 0;
};

/// "sense_body" for "(sense_body 0 ...)".
inline std::string head_of(const std::string& msg) {
  const auto end = msg.find_first_of(" )", 1);
  return msg.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

/// The lines of a file.
inline std::vector<std::string> read_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace minisim::test
