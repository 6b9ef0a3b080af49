// The channel between the in-process server and one player's client: the server's replies queue in it (as text, or
// sees and sense_bodies as decoded records), the player's datagrams collect in it until the match hands them over.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rcss_client/net/datagram_channel.hpp"

namespace trainer::inprocess {

/// Single-threaded and never blocking: the match steps the server and the players in turn.
class PlayerChannel final : public rcss::client::DatagramChannel {
 public:
  /// One queued message: its text, or (typed) a decoded record, which may carry the text it stands for too.
  struct Item {
    std::string text;
    bool typed = false;
    rcss::protocol::Message message;
  };

  // ---- the server's side
  /// The next free item of the queue, to fill in place (its buffers are reused); push() queues it.
  Item& slot();
  void push(bool typed);
  /// Messages queued and not yet received.
  std::size_t waiting() const { return size_ - head_; }
  /// The datagrams the player sent since the last clear_sent(), in order.
  const std::vector<std::string>& sent() const { return sent_; }
  void clear_sent() { sent_.clear(); }
  /// The item the player received last.
  const Item& last() const { return items_[head_ - 1]; }

  // ---- the player's side (DatagramChannel)
  void send(std::string_view payload) override;
  bool try_receive(std::string& out) override;
  bool try_receive_message(std::string& out, const rcss::protocol::Message*& decoded) override;
  bool receive(std::string& out, std::chrono::milliseconds /*timeout*/) override { return try_receive(out); }
  bool is_open() const override { return open_; }
  void close() override;

 private:
  std::vector<Item> items_;
  std::size_t head_ = 0, size_ = 0;
  std::vector<std::string> sent_;
  bool open_ = true;
};

}  // namespace trainer::inprocess
