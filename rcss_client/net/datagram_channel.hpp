// The datagram endpoint every client and server speaks through: UDP on the wire, or an in-memory loopback in-process.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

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
