// UdpChannel: Boost.Asio UDP socket, poll(2) for timed waits, reply-port following and NUL framing.
#include "rcss_client/net/udp_channel.hpp"

#include <poll.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <array>
#include <sstream>

namespace rcss::client {

namespace asio = boost::asio;
using asio::ip::udp;

struct UdpChannel::Impl {
  UdpChannelOptions options;
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint remote;
  bool open = true;
  bool got_reply = false;
  bool sent_any = false;
  std::chrono::steady_clock::time_point first_send{};
  std::array<char, 65536> buffer{};

  bool read_one(std::string& out) {
    boost::system::error_code ec;
    udp::endpoint from;
    const std::size_t n = socket.receive_from(asio::buffer(buffer), from, 0, ec);
    if (ec) return false;  // would_block, or an ICMP-induced error: nothing to deliver
    std::size_t len = n;
    while (len > 0 && buffer[len - 1] == '\0') --len;
    out.assign(buffer.data(), len);
    if (!got_reply) {
      got_reply = true;
      if (options.follow_reply_port) remote = from;
    }
    return true;
  }

  std::string no_reply_text() const {
    std::ostringstream os;
    const auto ms = options.reply_timeout.count();
    os << "no reply from " << options.host << ':' << options.port << " after ";
    if (ms % 1000 == 0)
      os << ms / 1000 << " s";
    else
      os << ms << " ms";
    return os.str();
  }
};

UdpChannel::UdpChannel(UdpChannelOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  boost::system::error_code ec;
  udp::resolver resolver(impl_->io);
  auto results = resolver.resolve(udp::v4(), impl_->options.host, std::to_string(impl_->options.port), ec);
  if (ec || results.empty())
    throw std::runtime_error("cannot resolve host '" + impl_->options.host + "': " + ec.message());
  impl_->remote = *results.begin();
  impl_->socket.open(udp::v4(), ec);
  if (!ec) impl_->socket.bind(udp::endpoint(udp::v4(), 0), ec);
  if (!ec) impl_->socket.non_blocking(true, ec);
  if (ec) throw std::runtime_error("cannot open a UDP socket: " + ec.message());
}

UdpChannel::~UdpChannel() = default;

void UdpChannel::send(std::string_view payload) {
  if (!impl_->open) return;
  std::string framed;
  framed.reserve(payload.size() + 1);
  framed.append(payload);
  framed.push_back('\0');
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(framed), impl_->remote, 0, ec);
  if (!impl_->sent_any) {
    impl_->sent_any = true;
    impl_->first_send = std::chrono::steady_clock::now();
  }
}

bool UdpChannel::try_receive(std::string& out) { return impl_->open && impl_->read_one(out); }

bool UdpChannel::receive(std::string& out, std::chrono::milliseconds timeout) {
  if (!impl_->open) return false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (impl_->read_one(out)) return true;
    const auto now = std::chrono::steady_clock::now();
    if (!impl_->got_reply && impl_->sent_any && now - impl_->first_send >= impl_->options.reply_timeout)
      throw NoReplyError(impl_->no_reply_text());
    auto until = deadline;
    if (!impl_->got_reply && impl_->sent_any) until = std::min(until, impl_->first_send + impl_->options.reply_timeout);
    if (now >= deadline) return false;
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count() + 1;
    pollfd pfd{impl_->socket.native_handle(), POLLIN, 0};
    ::poll(&pfd, 1, static_cast<int>(std::max<long long>(wait_ms, 0)));
  }
}

bool UdpChannel::is_open() const { return impl_->open; }

void UdpChannel::close() {
  if (!impl_->open) return;
  impl_->open = false;
  boost::system::error_code ec;
  impl_->socket.close(ec);
}

std::uint16_t UdpChannel::local_port() const {
  boost::system::error_code ec;
  return impl_->socket.local_endpoint(ec).port();
}

std::uint16_t UdpChannel::remote_port() const { return impl_->remote.port(); }

bool UdpChannel::got_reply() const { return impl_->got_reply; }

}  // namespace rcss::client
