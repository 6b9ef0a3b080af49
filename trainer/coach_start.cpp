// CoachStart: a minimal offline-coach UDP exchange ((init (version 15)), (start)) with timeouts and resends.
#include "trainer/coach_start.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace trainer {
namespace {

using Clock = std::chrono::steady_clock;

bool send_to(int fd, const sockaddr_in& to, const char* text) {
  return ::sendto(fd, text, std::strlen(text) + 1, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) >= 0;
}

/// Waits up to `ms` for a datagram starting with `prefix`; `from` gets its source.
bool receive(int fd, const char* prefix, int ms, sockaddr_in& from) {
  const auto until = Clock::now() + std::chrono::milliseconds(ms);
  char buf[8192];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, buf, sizeof buf - 1, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) continue;
    buf[n] = '\0';
    if (std::strncmp(buf, prefix, std::strlen(prefix)) == 0) return true;
  }
}

}  // namespace

CoachStart::~CoachStart() {
  if (fd_ >= 0) ::close(fd_);
}

bool CoachStart::start(int coach_port, double timeout_s, std::string& error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) {
    error = "cannot open a UDP socket";
    return false;
  }
  sockaddr_in server{};
  server.sin_family = AF_INET;
  server.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  server.sin_port = htons(static_cast<std::uint16_t>(coach_port));
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  sockaddr_in from{};
  bool joined = false;
  while (!joined && Clock::now() < deadline) {
    send_to(fd_, server, "(init (version 15))");
    joined = receive(fd_, "(init ok)", 300, from);
  }
  if (!joined) {
    error = "the server did not answer the offline coach on port " + std::to_string(coach_port);
    return false;
  }
  while (Clock::now() < deadline) {
    send_to(fd_, from, "(start)");
    sockaddr_in ignored{};
    if (receive(fd_, "(ok start)", 300, ignored)) return true;
  }
  error = "the server did not confirm (start)";
  return false;
}

}  // namespace trainer
