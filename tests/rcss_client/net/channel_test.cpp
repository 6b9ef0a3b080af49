// Tests of the datagram channels: the in-memory loopback pair and the UDP channel against a small Asio fake server.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <array>
#include <thread>

#include "rcss_client/net/datagram_channel.hpp"
#include "rcss_client/net/udp_channel.hpp"

namespace rcss::client {
namespace {

using namespace std::chrono_literals;
namespace asio = boost::asio;
using asio::ip::udp;

TEST(ClientLoopback, DeliversInFifoOrderBothWays) {
  auto [a, b] = make_loopback_pair();
  std::string got;
  EXPECT_FALSE(b->try_receive(got));
  a->send("one");
  a->send("two");
  b->send("back");
  ASSERT_TRUE(b->try_receive(got));
  EXPECT_EQ(got, "one");
  ASSERT_TRUE(b->receive(got, 0ms));
  EXPECT_EQ(got, "two");
  EXPECT_FALSE(b->try_receive(got));
  ASSERT_TRUE(a->try_receive(got));
  EXPECT_EQ(got, "back");
}

TEST(ClientLoopback, KeepsEmbeddedBytesAndEmptyDatagrams) {
  auto [a, b] = make_loopback_pair();
  const std::string odd("x\0y", 3);
  a->send(odd);
  a->send("");
  std::string got = "junk";
  ASSERT_TRUE(b->try_receive(got));
  EXPECT_EQ(got, odd);
  ASSERT_TRUE(b->try_receive(got));
  EXPECT_EQ(got, "");
}

TEST(ClientLoopback, CloseIsSeenByThePeerAfterDraining) {
  auto [a, b] = make_loopback_pair();
  a->send("last");
  a->close();
  EXPECT_FALSE(a->is_open());
  EXPECT_TRUE(b->is_open());  // one datagram still to read
  std::string got;
  ASSERT_TRUE(b->try_receive(got));
  EXPECT_EQ(got, "last");
  EXPECT_FALSE(b->is_open());
  EXPECT_FALSE(b->receive(got, 10s));  // returns at once: the peer is gone
  b->send("nobody");                   // dropped, no crash
}

TEST(ClientLoopback, ReceiveWaitsForAnotherThread) {
  auto [a, b] = make_loopback_pair();
  std::thread t([&] { a->send("hello"); });
  std::string got;
  const bool ok = b->receive(got, 10s);
  t.join();
  ASSERT_TRUE(ok);
  EXPECT_EQ(got, "hello");
}

/// A fake rcssserver: answers on a second socket (a new port), as rcssserver does after (init).
struct FakeServer {
  asio::io_context io;
  udp::socket welcome{io, udp::endpoint(asio::ip::address_v4::loopback(), 0)};
  udp::socket session{io, udp::endpoint(asio::ip::address_v4::loopback(), 0)};
  std::uint16_t port() const { return welcome.local_endpoint().port(); }
  std::string recv(udp::socket& s, udp::endpoint& from) {
    std::array<char, 4096> buf{};
    const auto n = s.receive_from(asio::buffer(buf), from);
    return std::string(buf.data(), n);
  }
};

TEST(ClientUdp, FollowsTheReplyPortAndFramesWithNul) {
  FakeServer server;
  UdpChannelOptions o;
  o.port = server.port();
  UdpChannel ch(o);
  ch.send("(init Keepers (version 15))");
  udp::endpoint client;
  const std::string first = server.recv(server.welcome, client);
  EXPECT_EQ(first, std::string("(init Keepers (version 15))\0", 28));
  const std::string reply("(init l 1 before_kick_off)\0", 27);
  server.session.send_to(asio::buffer(reply), client);
  std::string got;
  ASSERT_TRUE(ch.receive(got, 5s));
  EXPECT_EQ(got, "(init l 1 before_kick_off)");
  EXPECT_TRUE(ch.got_reply());
  EXPECT_EQ(ch.remote_port(), server.session.local_endpoint().port());
  ch.send("(turn 30)");
  udp::endpoint from;
  EXPECT_EQ(server.recv(server.session, from), std::string("(turn 30)\0", 10));
  EXPECT_EQ(from.port(), ch.local_port());
  EXPECT_FALSE(ch.try_receive(got));
}

TEST(ClientUdp, NoReplyGivesAClearError) {
  FakeServer server;  // bound but silent
  UdpChannelOptions o;
  o.port = server.port();
  o.reply_timeout = 200ms;
  UdpChannel ch(o);
  ch.send("(init Keepers (version 15))");
  std::string got;
  try {
    ch.receive(got, 5s);
    FAIL() << "expected NoReplyError";
  } catch (const NoReplyError& e) {
    EXPECT_EQ(std::string(e.what()), "no reply from 127.0.0.1:" + std::to_string(server.port()) + " after 200 ms");
  }
}

TEST(ClientUdp, TimesOutWithoutThrowingOnceConnected) {
  FakeServer server;
  UdpChannelOptions o;
  o.port = server.port();
  o.reply_timeout = 100ms;
  UdpChannel ch(o);
  ch.send("(init Keepers (version 15))");
  udp::endpoint client;
  server.recv(server.welcome, client);
  server.session.send_to(asio::buffer(std::string("(init l 1 before_kick_off)")), client);  // no NUL: still fine
  std::string got;
  ASSERT_TRUE(ch.receive(got, 5s));
  EXPECT_EQ(got, "(init l 1 before_kick_off)");
  EXPECT_FALSE(ch.receive(got, 150ms));  // connected: a quiet server is a timeout, not an error
  ch.close();
  EXPECT_FALSE(ch.is_open());
  EXPECT_FALSE(ch.receive(got, 10s));
}

}  // namespace
}  // namespace rcss::client
