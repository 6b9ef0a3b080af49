// The in-memory loopback pair: two FIFO queues shared by two endpoints, guarded for optional cross-thread use.
#include <condition_variable>
#include <deque>
#include <mutex>

#include "rcss_client/net/datagram_channel.hpp"

namespace rcss::client {
namespace {

/// The state both ends share: one queue per direction and the open flags.
struct LoopbackShared {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::string> queue[2];  // queue[i]: datagrams waiting for end i
  bool open[2] = {true, true};
};

class LoopbackChannel final : public DatagramChannel {
 public:
  LoopbackChannel(std::shared_ptr<LoopbackShared> shared, int self) : shared_(std::move(shared)), self_(self) {}
  ~LoopbackChannel() override { close(); }

  void send(std::string_view payload) override {
    {
      std::lock_guard lock(shared_->mutex);
      if (!shared_->open[self_] || !shared_->open[1 - self_]) return;
      shared_->queue[1 - self_].emplace_back(payload);
    }
    shared_->ready.notify_all();
  }

  bool try_receive(std::string& out) override {
    std::lock_guard lock(shared_->mutex);
    return pop(out);
  }

  bool receive(std::string& out, std::chrono::milliseconds timeout) override {
    std::unique_lock lock(shared_->mutex);
    shared_->ready.wait_for(lock, timeout, [&] {
      return !shared_->queue[self_].empty() || !shared_->open[1 - self_] || !shared_->open[self_];
    });
    return pop(out);
  }

  bool is_open() const override {
    std::lock_guard lock(shared_->mutex);
    return shared_->open[self_] && (shared_->open[1 - self_] || !shared_->queue[self_].empty());
  }

  void close() override {
    {
      std::lock_guard lock(shared_->mutex);
      shared_->open[self_] = false;
      shared_->queue[self_].clear();
    }
    shared_->ready.notify_all();
  }

 private:
  bool pop(std::string& out) {
    auto& q = shared_->queue[self_];
    if (q.empty() || !shared_->open[self_]) return false;
    out = std::move(q.front());
    q.pop_front();
    return true;
  }

  std::shared_ptr<LoopbackShared> shared_;
  int self_;
};

}  // namespace

std::pair<std::unique_ptr<DatagramChannel>, std::unique_ptr<DatagramChannel>> make_loopback_pair() {
  auto shared = std::make_shared<LoopbackShared>();
  return {std::make_unique<LoopbackChannel>(shared, 0), std::make_unique<LoopbackChannel>(shared, 1)};
}

}  // namespace rcss::client
