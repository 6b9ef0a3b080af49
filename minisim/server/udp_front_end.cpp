// Boost.Asio implementation of the UDP front end: listening sockets, per-client reply sockets, timer and signals.
#include "minisim/server/udp_front_end.hpp"

#include <spdlog/logger.h>
#include <spdlog/sinks/null_sink.h>

#include <sys/socket.h>

#include <array>
#include <boost/asio.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace minisim::server {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {
constexpr std::size_t kMaxDatagram = 8192;  ///< rcssserver's receive buffer
}

struct UdpFrontEnd::Impl {
  struct Listener {
    ClientKind kind;
    udp::socket socket;
    udp::endpoint from;
    std::array<char, kMaxDatagram> buf{};
  };
  struct Client {
    ClientKind kind;
    udp::endpoint remote;
    std::unique_ptr<udp::socket> socket;
    std::vector<std::string> out;  ///< queued datagrams (reused buffers)
    std::size_t queued = 0;
  };

  asio::io_context io;
  asio::steady_timer timer{io};
  asio::signal_set signals{io};
  std::shared_ptr<spdlog::logger> log;
  asio::ip::address address;
  std::vector<std::unique_ptr<Listener>> listeners;
  std::unordered_map<ClientId, std::unique_ptr<Client>> clients;
  std::map<std::pair<int, udp::endpoint>, ClientId> by_endpoint;
  ClientId next_id = 1;
  Server* server = nullptr;
  bool by_signal = false;
  bool poll_posted = false;
  std::int64_t armed_ms = -1;   ///< deadline the timer is armed for (-1: none)
  std::vector<ClientId> dirty;  ///< clients with queued datagrams
  std::vector<mmsghdr> mmsg;
  static constexpr std::size_t kBatch = 8;  ///< datagrams per recvmmsg
  std::array<std::array<char, kMaxDatagram>, kBatch> rbufs{};
  std::array<mmsghdr, kBatch> rmsgs{};
  std::array<iovec, kBatch> riov{};
  std::array<sockaddr_storage, kBatch> rnames{};
  std::vector<iovec> iovs;
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();

  std::int64_t now_ms() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - epoch).count();
  }

  void open_listener(ClientKind kind, int port, const char* what) {
    auto l = std::make_unique<Listener>(Listener{kind, udp::socket(io), {}, {}});
    boost::system::error_code ec;
    l->socket.open(address.is_v6() ? udp::v6() : udp::v4(), ec);
    if (!ec) l->socket.bind(udp::endpoint(address, static_cast<unsigned short>(port)), ec);
    if (ec)
      throw std::runtime_error(std::string("cannot bind the ") + what + " port " + address.to_string() + ":" +
                               std::to_string(port) + ": " + ec.message() +
                               (ec == asio::error::address_in_use ? " (another server is running?)" : ""));
    listeners.push_back(std::move(l));
  }

  void listen(Listener& l) {
    l.socket.async_receive_from(asio::buffer(l.buf), l.from,
                                [this, &l](const boost::system::error_code& ec, std::size_t n) {
                                  if (ec == asio::error::operation_aborted) return;
                                  if (!ec) on_first(l, n);
                                  listen(l);
                                });
  }

  void on_first(Listener& l, std::size_t n) {
    const auto key = std::make_pair(static_cast<int>(l.kind), l.from);
    auto known = by_endpoint.find(key);
    if (known != by_endpoint.end()) {  // a client that keeps talking to the main port
      deliver(l.kind, known->second, std::string_view(l.buf.data(), n));
      return;
    }
    auto c = std::make_unique<Client>();
    c->kind = l.kind;
    c->remote = l.from;
    c->socket = std::make_unique<udp::socket>(io);
    boost::system::error_code ec;
    c->socket->open(address.is_v6() ? udp::v6() : udp::v4(), ec);
    if (!ec) c->socket->bind(udp::endpoint(address, 0), ec);
    if (ec) {
      log->error("cannot open a reply socket: {}", ec.message());
      return;
    }
    const ClientId id = next_id++;
    Client& ref = *c;
    clients.emplace(id, std::move(c));
    by_endpoint.emplace(key, id);
    receive_from_client(id, ref);
    deliver(l.kind, id, std::string_view(l.buf.data(), n));
  }

  void receive_from_client(ClientId id, Client& c) {
    // Wait for readiness, then drain the socket with recvmmsg: no speculative reads, one call for a burst.
    c.socket->async_wait(udp::socket::wait_read, [this, id, &c](const boost::system::error_code& ec) {
      if (ec == asio::error::operation_aborted) return;
      if (clients.find(id) == clients.end()) return;
      if (ec) {
        log->debug("client {}: wait error {}", id, ec.message());
      } else if (!drain(id, c)) {
        return;  // the client was dropped while its datagrams were handled
      }
      receive_from_client(id, c);
    });
  }

  /// Delivers every datagram queued on a client's socket; false when the client went away meanwhile.
  bool drain(ClientId id, Client& c) {
    for (;;) {
      for (std::size_t i = 0; i < kBatch; ++i) {
        riov[i].iov_base = rbufs[i].data();
        riov[i].iov_len = rbufs[i].size();
        rmsgs[i].msg_hdr = msghdr{};
        rmsgs[i].msg_hdr.msg_name = &rnames[i];
        rmsgs[i].msg_hdr.msg_namelen = sizeof rnames[i];
        rmsgs[i].msg_hdr.msg_iov = &riov[i];
        rmsgs[i].msg_hdr.msg_iovlen = 1;
      }
      const int n = ::recvmmsg(c.socket->native_handle(), rmsgs.data(), kBatch, MSG_DONTWAIT, nullptr);
      if (n <= 0) return true;
      for (int i = 0; i < n; ++i) {
        udp::endpoint from;
        std::memcpy(from.data(), &rnames[i], rmsgs[i].msg_hdr.msg_namelen);
        from.resize(rmsgs[i].msg_hdr.msg_namelen);
        if (from != c.remote) {
          log->debug("client {}: datagram from port {} ignored", id, from.port());
          continue;
        }
        deliver(c.kind, id, std::string_view(rbufs[i].data(), rmsgs[i].msg_len));
        if (clients.find(id) == clients.end()) return false;
      }
      if (static_cast<std::size_t>(n) < kBatch) return true;
    }
  }

  void deliver(ClientKind kind, ClientId id, std::string_view text) {
    server->receive(kind, id, text, now_ms());
    do_poll();
  }

  /// Queues a datagram (with its NUL) for a client; flush() sends each client's queue with one sendmmsg call.
  void queue(ClientId id, std::string_view text) {
    auto it = clients.find(id);
    if (it == clients.end()) return;
    Client& c = *it->second;
    if (c.queued == 0) dirty.push_back(id);
    if (c.queued == c.out.size()) c.out.emplace_back();
    c.out[c.queued].assign(text);
    c.out[c.queued].push_back('\0');
    ++c.queued;
  }

  void flush() {
    for (ClientId id : dirty) {
      auto it = clients.find(id);
      if (it == clients.end()) continue;
      Client& c = *it->second;
      std::vector<mmsghdr>& msgs = mmsg;
      std::vector<iovec>& iov = iovs;
      msgs.assign(c.queued, mmsghdr{});
      iov.resize(c.queued);
      for (std::size_t i = 0; i < c.queued; ++i) {
        iov[i].iov_base = c.out[i].data();
        iov[i].iov_len = c.out[i].size();
        msgs[i].msg_hdr.msg_name = c.remote.data();
        msgs[i].msg_hdr.msg_namelen = static_cast<socklen_t>(c.remote.size());
        msgs[i].msg_hdr.msg_iov = &iov[i];
        msgs[i].msg_hdr.msg_iovlen = 1;
      }
      std::size_t sent = 0;
      while (sent < c.queued) {
        const int n =
            ::sendmmsg(c.socket->native_handle(), msgs.data() + sent, static_cast<unsigned>(c.queued - sent), 0);
        if (n <= 0) {
          log->debug("client {}: send failed: {}", id, std::strerror(errno));
          break;
        }
        sent += static_cast<std::size_t>(n);
      }
      c.queued = 0;
    }
    dirty.clear();
  }

  void schedule_poll_now() {
    if (poll_posted) return;
    poll_posted = true;
    asio::post(io, [this] {
      poll_posted = false;
      do_poll();
    });
  }

  void do_poll() {
    const std::int64_t now = now_ms();
    const std::int64_t next = server->poll(now);
    flush();
    if (server->finished()) {
      io.stop();
      return;
    }
    if (next <= now) {
      schedule_poll_now();  // free-running: let pending receives in first
      return;
    }
    // re-arming a timer costs a system call: keep an armed earlier deadline (it fires, polls and re-arms then)
    if (armed_ms > now && armed_ms <= next) return;
    armed_ms = next;
    timer.expires_at(epoch + std::chrono::milliseconds(next));
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      armed_ms = -1;
      do_poll();
    });
  }

  void close_client(ClientId id) {
    flush();
    auto it = clients.find(id);
    if (it == clients.end()) return;
    by_endpoint.erase(std::make_pair(static_cast<int>(it->second->kind), it->second->remote));
    boost::system::error_code ec;
    it->second->socket->close(ec);
    // the pending receive handler holds a reference: keep the object until the io_context has run it
    auto doomed = std::make_shared<std::unique_ptr<Client>>(std::move(it->second));
    clients.erase(it);
    asio::post(io, [doomed] {});
  }
};

UdpFrontEnd::UdpFrontEnd(const UdpConfig& config, std::shared_ptr<spdlog::logger> logger)
    : impl_(std::make_unique<Impl>()) {
  impl_->log = logger
                   ? std::move(logger)
                   : std::make_shared<spdlog::logger>("minisim.udp", std::make_shared<spdlog::sinks::null_sink_mt>());
  boost::system::error_code ec;
  impl_->address = asio::ip::make_address(config.bind_address, ec);
  if (ec) throw std::invalid_argument("--bind " + config.bind_address + ": not an IP address");
  impl_->open_listener(ClientKind::kPlayer, config.player_port, "player (server::port)");
  impl_->open_listener(ClientKind::kTrainer, config.trainer_port, "trainer (server::coach_port)");
  impl_->open_listener(ClientKind::kOnlineCoach, config.olcoach_port, "online coach (server::olcoach_port)");
  if (config.handle_signals) {
    impl_->signals.add(SIGINT);
    impl_->signals.add(SIGTERM);
  }
}

UdpFrontEnd::~UdpFrontEnd() = default;

void UdpFrontEnd::run(Server& server) {
  Impl& m = *impl_;
  m.server = &server;
  for (auto& l : m.listeners) m.listen(*l);
  m.signals.async_wait([&m](const boost::system::error_code& ec, int sig) {
    if (ec) return;
    m.log->info("signal {}: shutting down", sig);
    m.by_signal = true;
    m.io.stop();
  });
  m.log->info("listening on {} ports {} (players), {} (trainer), {} (online coach)", m.address.to_string(),
              player_port(), trainer_port(), olcoach_port());
  m.do_poll();
  m.io.run();
  m.server = nullptr;
}

void UdpFrontEnd::stop() {
  asio::post(impl_->io, [this] { impl_->io.stop(); });
}

int UdpFrontEnd::player_port() const { return impl_->listeners[0]->socket.local_endpoint().port(); }
int UdpFrontEnd::trainer_port() const { return impl_->listeners[1]->socket.local_endpoint().port(); }
int UdpFrontEnd::olcoach_port() const { return impl_->listeners[2]->socket.local_endpoint().port(); }
bool UdpFrontEnd::stopped_by_signal() const { return impl_->by_signal; }

void UdpFrontEnd::send(ClientId client, std::string_view text) { impl_->queue(client, text); }

void UdpFrontEnd::drop(ClientId client) { impl_->close_client(client); }

}  // namespace minisim::server
