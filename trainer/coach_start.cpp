// CoachStart: a minimal offline-coach UDP exchange ((init), (eye on), (start), (eye off), (done)) with timeouts and
// resends.
#include "trainer/coach_start.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace trainer {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kResendMs = 300;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
}

bool send_to(int fd, const sockaddr_in& to, const std::string& text) {
  return ::sendto(fd, text.c_str(), text.size() + 1, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) >= 0;
}

/// Waits until `until` for a datagram starting with `prefix` (others are skipped); `from` gets its source.
bool receive(int fd, const std::string& prefix, Clock::time_point until, sockaddr_in& from) {
  char buf[16384];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, buf, sizeof buf - 1, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) continue;
    buf[n] = '\0';
    if (std::strncmp(buf, prefix.c_str(), prefix.size()) == 0) return true;
  }
}

}  // namespace

CoachStart::~CoachStart() {
  if (fd_ >= 0) ::close(fd_);
}

bool CoachStart::connect(int coach_port, double timeout_s, std::string& error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) {
    error = "cannot open a UDP socket";
    return false;
  }
  sockaddr_in listener{};
  listener.sin_family = AF_INET;
  listener.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  listener.sin_port = htons(static_cast<std::uint16_t>(coach_port));
  const auto deadline = after(timeout_s);
  while (Clock::now() < deadline) {
    send_to(fd_, listener, "(init (version 15))");
    if (receive(fd_, "(init ok)", std::min(deadline, after(kResendMs / 1000.0)), server_)) return true;
  }
  error = "the server did not answer the offline coach on port " + std::to_string(coach_port);
  return false;
}

bool CoachStart::request(const std::string& command, const std::string& reply, double timeout_s, std::string& error) {
  const auto deadline = after(timeout_s);
  while (fd_ >= 0 && Clock::now() < deadline) {
    send_to(fd_, server_, command);
    sockaddr_in ignored{};
    if (receive(fd_, reply, std::min(deadline, after(kResendMs / 1000.0)), ignored)) return true;
  }
  error = "the server did not answer " + command + " with " + reply;
  return false;
}

bool CoachStart::await(const std::string& prefix, double timeout_s, std::string& error) {
  sockaddr_in ignored{};
  if (fd_ >= 0 && receive(fd_, prefix, after(timeout_s), ignored)) return true;
  error = "the server sent no " + prefix + " to the offline coach";
  return false;
}

bool CoachStart::send(const std::string& command) { return fd_ >= 0 && send_to(fd_, server_, command); }

bool CoachStart::start(int coach_port, double timeout_s, std::string& error) {
  const auto deadline = after(timeout_s);
  if (!connect(coach_port, timeout_s, error)) return false;
  const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
  return request("(start)", "(ok start)", left_s, error);
}

}  // namespace trainer
