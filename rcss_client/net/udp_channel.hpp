// A DatagramChannel over UDP (Boost.Asio) that follows the server's reply port, as rcssserver clients must.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "rcss_client/net/datagram_channel.hpp"

namespace rcss::client {

/// Thrown by UdpChannel::receive when the server never answered: "no reply from 127.0.0.1:6000 after 3 s".
class NoReplyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where to talk to and how long to wait for the first answer.
struct UdpChannelOptions {
  std::string host = "127.0.0.1";                 ///< server host name or address
  std::uint16_t port = 6000;                      ///< the server's well-known port (6000 player, 6001 trainer)
  std::chrono::milliseconds reply_timeout{3000};  ///< no reply this long after the first send: NoReplyError
  bool follow_reply_port = true;                  ///< send to the source port of the server's first reply
};

/// A UDP client socket: the first datagram goes to host:port, later ones to wherever the first reply
/// came from. Appends the NUL terminator on send and strips trailing NULs on receive.
class UdpChannel final : public DatagramChannel {
 public:
  /// Resolves the host and opens an ephemeral local socket; throws std::runtime_error naming the host on failure.
  explicit UdpChannel(UdpChannelOptions options);
  ~UdpChannel() override;
  UdpChannel(const UdpChannel&) = delete;
  UdpChannel& operator=(const UdpChannel&) = delete;

  void send(std::string_view payload) override;
  bool try_receive(std::string& out) override;
  /// As DatagramChannel::receive; throws NoReplyError when nothing ever arrived within reply_timeout of the first send.
  bool receive(std::string& out, std::chrono::milliseconds timeout) override;
  bool is_open() const override;
  void close() override;

  /// The local UDP port (host byte order).
  std::uint16_t local_port() const;
  /// The port datagrams now go to (the reply port once followed).
  std::uint16_t remote_port() const;
  /// True once any datagram has been received.
  bool got_reply() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcss::client
