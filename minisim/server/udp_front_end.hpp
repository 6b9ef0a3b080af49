// UdpFrontEnd: Boost.Asio UDP transport for the Server — ports for players, trainer and online coach, a reply socket
// per client as rcssserver has, the steady clock that drives Server::poll, and SIGINT/SIGTERM handling.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "minisim/server/server.hpp"

namespace spdlog {
class logger;
}

namespace minisim::server {

/// Where to listen.
struct UdpConfig {
  std::string bind_address = "127.0.0.1";
  int player_port = 6000;      ///< server::port
  int trainer_port = 6001;     ///< server::coach_port
  int olcoach_port = 6002;     ///< server::olcoach_port
  bool handle_signals = true;  ///< stop cleanly on SIGINT / SIGTERM
};

/// The UDP transport. Binding happens in the constructor (throws std::runtime_error naming the port when taken).
class UdpFrontEnd final : public Outbox {
 public:
  UdpFrontEnd(const UdpConfig& config, std::shared_ptr<spdlog::logger> logger);
  ~UdpFrontEnd() override;
  UdpFrontEnd(const UdpFrontEnd&) = delete;
  UdpFrontEnd& operator=(const UdpFrontEnd&) = delete;

  /// Serves until the server has finished (max episodes), stop() is called or a signal arrives.
  void run(Server& server);
  /// Asks run() to return (thread-safe).
  void stop();
  /// The bound ports (useful when 0 asked for an ephemeral port).
  int player_port() const;
  int trainer_port() const;
  int olcoach_port() const;
  /// True when run() ended because of SIGINT or SIGTERM.
  bool stopped_by_signal() const;

  void send(ClientId client, std::string_view text) override;
  void drop(ClientId client) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minisim::server
