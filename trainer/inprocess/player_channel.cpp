// PlayerChannel: a reused queue of items from the server, and the player's datagrams back.
#include "trainer/inprocess/player_channel.hpp"

namespace trainer::inprocess {

PlayerChannel::Item& PlayerChannel::slot() {
  if (head_ == size_) head_ = size_ = 0;  // drained: start over, keeping the buffers
  if (size_ == items_.size()) items_.emplace_back();
  return items_[size_];
}

void PlayerChannel::push(bool typed) {
  if (!open_) return;
  items_[size_++].typed = typed;
}

void PlayerChannel::send(std::string_view payload) {
  if (open_) sent_.emplace_back(payload);
}

bool PlayerChannel::try_receive(std::string& out) {
  if (!open_ || head_ == size_) return false;
  out = items_[head_++].text;  // a record's text, when the server kept it
  return true;
}

bool PlayerChannel::try_receive_message(std::string& out, const rcss::protocol::Message*& decoded) {
  if (!open_ || head_ == size_) return false;
  const Item& item = items_[head_++];
  decoded = item.typed ? &item.message : nullptr;
  if (!item.typed) out = item.text;
  return true;
}

void PlayerChannel::close() {
  open_ = false;
  head_ = size_ = 0;
  sent_.clear();
}

}  // namespace trainer::inprocess
