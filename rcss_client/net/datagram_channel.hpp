// The datagram endpoint every client and server speaks through: UDP on the wire, or an in-memory loopback in-process.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "rcss_client/protocol/messages.hpp"

namespace rcss::client {

/// One end of a datagram conversation. Payloads are the message text without the NUL terminator
/// (the UDP implementation appends it on send and strips it on receive).
class DatagramChannel {
 public:
  virtual ~DatagramChannel() = default;

  /// Sends one datagram. Never blocks for long; a failure is reported by is_open() turning false.
  virtual void send(std::string_view payload) = 0;
  /// Takes the oldest waiting datagram into `out` without blocking; false when none is waiting.
  virtual bool try_receive(std::string& out) = 0;
  /// try_receive for a peer in the same process, which may hand a message over already decoded (an in-process server
  /// does so for sees and sense_bodies, to skip printing and parsing them): then `decoded` points at the record, valid
  /// until the next receive, and `out` is unspecified. Otherwise `decoded` is null and `out` holds the text. Channels
  /// that carry text only (UDP, loopback) need not override it.
  virtual bool try_receive_message(std::string& out, const protocol::Message*& decoded) {
    decoded = nullptr;
    return try_receive(out);
  }
  /// Waits up to `timeout` for a datagram; false on timeout or when the channel is closed.
  virtual bool receive(std::string& out, std::chrono::milliseconds timeout) = 0;
  /// False once the channel (or, for a loopback, its peer) has been closed.
  virtual bool is_open() const = 0;
  /// Closes this end; later sends are dropped and the peer sees is_open() false once drained.
  virtual void close() = 0;
};

/// Two connected in-memory endpoints: what one sends the other receives, in FIFO order, with no
/// loss and no reordering. Single-threaded use needs no threads (send, then try_receive on the
/// other end); the pair is also safe to use from two threads (receive then waits for the peer).
std::pair<std::unique_ptr<DatagramChannel>, std::unique_ptr<DatagramChannel>> make_loopback_pair();

}  // namespace rcss::client
