// SynchClients implementation: non-blocking UDP sockets polled together; think -> done, everything else dropped.
#include "synch_clients.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

namespace minisim::bench {
namespace {

int open_socket() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("socket() failed");
  return fd;
}

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

/// Sends `text` + NUL to `port`; waits for the first reply and returns its source port.
std::uint16_t handshake(int fd, std::uint16_t port, const std::string& text) {
  const sockaddr_in to = loopback(port);
  if (::sendto(fd, text.c_str(), text.size() + 1, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) < 0)
    throw std::runtime_error("sendto failed");
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, 2000) <= 0) throw std::runtime_error("no answer from the server on port " + std::to_string(port));
  char buf[8192];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  if (::recvfrom(fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len) < 0)
    throw std::runtime_error("recvfrom failed");
  return ntohs(from.sin_port);
}

}  // namespace

SynchClients::SynchClients(int player_port, int trainer_port, int keepers, int takers, int version) {
  for (int i = 0; i < keepers + takers; ++i) {
    Peer p;
    p.fd = open_socket();
    const std::string team = i < keepers ? "Keepers" : "Takers";
    p.reply_port = handshake(p.fd, static_cast<std::uint16_t>(player_port),
                             "(init " + team + " (version " + std::to_string(version) + "))");
    players_.push_back(p);
  }
  if (trainer_port > 0) {
    trainer_.fd = open_socket();
    trainer_.reply_port = handshake(trainer_.fd, static_cast<std::uint16_t>(trainer_port), "(init (version 15))");
    send_to(trainer_, "(start)");
  }
}

SynchClients::~SynchClients() {
  for (auto& p : players_) {
    send_to(p, "(bye)");
    ::close(p.fd);
  }
  if (trainer_.fd >= 0) {
    send_to(trainer_, "(bye)");
    ::close(trainer_.fd);
  }
}

void SynchClients::send_to(Peer& p, const std::string& text) {
  const sockaddr_in to = loopback(p.reply_port);
  (void)::sendto(p.fd, text.c_str(), text.size() + 1, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

bool SynchClients::run_cycles(std::int64_t cycles) {
  std::vector<pollfd> fds;
  for (auto& p : players_) fds.push_back(pollfd{p.fd, POLLIN, 0});
  if (trainer_.fd >= 0) fds.push_back(pollfd{trainer_.fd, POLLIN, 0});
  constexpr unsigned kBatch = 16;
  static char bufs[kBatch][8192];
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  std::int64_t thinks = 0;
  while (thinks < cycles) {
    if (::poll(fds.data(), fds.size(), 2000) <= 0) return false;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      for (;;) {
        for (unsigned k = 0; k < kBatch; ++k) {
          iov[k] = iovec{bufs[k], sizeof bufs[k]};
          msgs[k] = mmsghdr{};
          msgs[k].msg_hdr.msg_iov = &iov[k];
          msgs[k].msg_hdr.msg_iovlen = 1;
        }
        const int n = ::recvmmsg(fds[i].fd, msgs, kBatch, MSG_DONTWAIT, nullptr);
        if (n <= 0) break;
        received_ += n;
        for (int k = 0; k < n; ++k)
          if (i < players_.size() && msgs[k].msg_len >= 7 && std::memcmp(bufs[k], "(think)", 7) == 0) {
            send_to(players_[i], "(done)");
            if (i == 0) ++thinks;
          }
        if (static_cast<unsigned>(n) < kBatch) break;
      }
    }
  }
  return true;
}

}  // namespace minisim::bench
