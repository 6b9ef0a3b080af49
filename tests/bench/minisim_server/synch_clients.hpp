// SynchClients: trivial synchronous-mode UDP clients for benchmarks — N players that answer every (think) with
// (done), plus an optional trainer that kicks off. Plain POSIX sockets and poll(2), one thread.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace minisim::bench {

/// N players (keepers first, then takers) connected to a server on 127.0.0.1.
class SynchClients {
 public:
  /// Connects `keepers` + `takers` players (protocol `version`) to `player_port`; with `trainer_port` > 0 a trainer
  /// connects and sends (start). Throws std::runtime_error when the server does not answer within 2 s.
  SynchClients(int player_port, int trainer_port, int keepers, int takers, int version = 15);
  ~SynchClients();
  SynchClients(const SynchClients&) = delete;
  SynchClients& operator=(const SynchClients&) = delete;

  /// Answers (think) with (done) until player 0 has seen `cycles` thinks; returns false on a 2 s silence.
  bool run_cycles(std::int64_t cycles);
  /// Datagrams received so far.
  std::int64_t received() const { return received_; }

 private:
  struct Peer {
    int fd = -1;
    std::uint16_t reply_port = 0;  ///< the server's per-client port, learnt from the first reply
  };
  void send_to(Peer& p, const std::string& text);
  std::vector<Peer> players_;
  Peer trainer_;
  std::int64_t received_ = 0;
};

}  // namespace minisim::bench
