// PlayerClient over the loopback channel: handshake, synchronous and real-time cycles, bad datagrams, server loss,
// and a whole real transcript replayed through handle().
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <array>
#include <atomic>
#include <fstream>
#include <functional>

#include "rcss_client/net/udp_channel.hpp"
#include "rcss_client/player_client.hpp"

namespace rcss::client {
namespace {

using namespace std::chrono_literals;

const std::string kGt = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/";

/// A brain that sends what `decide` returns, in order, and counts its decisions.
struct ScriptedBrain final : PlayerBrain {
  explicit ScriptedBrain(std::function<Commands(const WorldModel&)> d = nullptr) : decide(std::move(d)) {}
  void act(const WorldModel& wm, Effector& out) override {
    ++decisions;
    if (decide)
      for (const auto& c : decide(wm)) out.add(c);
  }
  std::function<Commands(const WorldModel&)> decide;
  int decisions = 0;
};

std::vector<std::string> drain(DatagramChannel& ch) {
  std::vector<std::string> out;
  for (std::string s; ch.try_receive(s);) out.push_back(s);
  return out;
}

TEST(PlayerClient, HandshakeAndSynchronousCycle) {
  auto [client_end, server_end] = make_loopback_pair();
  PlayerClientOptions o;
  o.team_name = "Keepers";
  o.version = 15;
  ScriptedBrain brain([&](const WorldModel& wm) {
    EXPECT_EQ(wm.self().unum, 2);
    return Commands{cmd::Turn{30}, cmd::Dash{100, 0}, cmd::TurnNeck{10}};  // the dash is one body command too many
  });
  PlayerClient client(*client_end, o, brain);
  client.start();
  EXPECT_EQ(drain(*server_end), std::vector<std::string>{"(init Keepers (version 15))"});
  server_end->send("(init l 2 before_kick_off)");
  server_end->send("(server_param (synch_mode 1)(ball_decay 0.94))");
  server_end->send(
      "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) "
      "(turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  server_end->send("(think)");
  EXPECT_EQ(client.poll(), 4);
  EXPECT_TRUE(client.connected());
  EXPECT_TRUE(client.synchronous());
  EXPECT_EQ(client.world().self().side, protocol::Side::kLeft);
  EXPECT_EQ(brain.decisions, 1);
  EXPECT_EQ(drain(*server_end), (std::vector<std::string>{"(turn 30)(turn_neck 10)", "(done)"}));
  EXPECT_EQ(client.stats().dropped_body_commands, 1);
  // A second (think) in the same cycle (game time stands before kick-off, but sense_bodies count cycles) is
  // answered with (done) alone: one decision per cycle.
  server_end->send("(think)");
  EXPECT_EQ(client.poll(), 1);
  EXPECT_EQ(brain.decisions, 1);
  EXPECT_EQ(drain(*server_end), std::vector<std::string>{"(done)"});
}

TEST(PlayerClient, RealTimeDecidesOncePerSenseBody) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain brain([](const WorldModel&) { return Commands{cmd::Dash{50, 0}}; });
  PlayerClient client(*client_end, {}, brain);
  client.start();
  drain(*server_end);
  client.handle("(init r 1 before_kick_off)");
  client.handle(
      "(sense_body 3 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) "
      "(turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  client.handle("(see 3 ((f c) 10 0) ((l r) 40 90))");
  client.handle(
      "(sense_body 4 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 1) "
      "(turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  EXPECT_EQ(brain.decisions, 2);
  EXPECT_FALSE(client.synchronous());
  EXPECT_EQ(drain(*server_end), (std::vector<std::string>{"(dash 50)", "(dash 50)"}));
}

TEST(PlayerClient, BadDatagramsAreCountedNotFatal) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain idle;
  PlayerClient client(*client_end, {}, idle);
  client.handle("(init l 1 before_kick_off)");
  client.handle("(see 3 ((f c) 10");       // unbalanced
  client.handle(std::string(70000, 'x'));  // garbage, too long
  client.handle("(sense_body nan)");
  client.handle("(error unknown_command)");
  client.handle("(warning message_not_null_terminated)");
  EXPECT_EQ(client.stats().decode_errors, 3);
  EXPECT_EQ(client.stats().server_errors, 1);
  EXPECT_EQ(client.stats().server_warnings, 1);
  EXPECT_EQ(client.stats().datagrams, 6);
  EXPECT_TRUE(client.connected());
}

TEST(PlayerClient, RunEndsWhenTheServerGoesAway) {
  auto [client_end, server_end] = make_loopback_pair();
  PlayerClientOptions o;
  o.server_timeout = 50ms;
  ScriptedBrain idle;
  PlayerClient client(*client_end, o, idle);
  server_end->send("(init l 1 before_kick_off)");  // answered before run() even sends: fine, FIFO
  const auto r = client.run();
  EXPECT_EQ(r.reason, RunResult::Reason::kServerGone);
  EXPECT_EQ(r.message, "server went away: no datagram for 50 ms");
  EXPECT_TRUE(client.connected());
}

TEST(PlayerClient, RunEndsWhenTheChannelCloses) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain idle;
  PlayerClient client(*client_end, {}, idle);
  server_end->send("(init l 1 before_kick_off)");
  server_end->close();
  const auto r = client.run();
  EXPECT_EQ(r.reason, RunResult::Reason::kChannelClosed);
}

TEST(PlayerClient, RefusedInitEndsRun) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain idle;
  PlayerClient client(*client_end, {}, idle);
  server_end->send("(error no_more_team_or_player_or_goalie)");
  const auto r = client.run();
  EXPECT_EQ(r.reason, RunResult::Reason::kRefused);
  EXPECT_EQ(r.message, "the server refused the connection: (error no_more_team_or_player_or_goalie)");
}

TEST(PlayerClient, RunEndsWithNoReplyWhenTheServerNeverAnswers) {
  auto [client_end, server_end] = make_loopback_pair();
  PlayerClientOptions o;
  o.server_timeout = 60ms;
  ScriptedBrain idle;
  PlayerClient client(*client_end, o, idle);
  const auto r = client.run();
  EXPECT_EQ(r.reason, RunResult::Reason::kNoReply);
  EXPECT_EQ(r.message, "no reply from the server to (init Keepers (version 15)) within 60 ms");
  EXPECT_EQ(drain(*server_end), std::vector<std::string>{"(init Keepers (version 15))"});
}

TEST(PlayerClient, RunStopsAtTheDecisionLimitAndOnTheStopFlag) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain brain([](const WorldModel&) { return Commands{cmd::Turn{5}}; });
  PlayerClient client(*client_end, {}, brain);
  server_end->send("(init l 1 before_kick_off)");
  const std::string body =
      " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) "
      "(say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
  for (int t = 1; t <= 5; ++t) server_end->send("(sense_body " + std::to_string(t) + body);
  RunControl limit;
  limit.max_decisions = 3;
  const auto r = client.run(limit);
  EXPECT_EQ(r.reason, RunResult::Reason::kCycleLimit);
  EXPECT_EQ(brain.decisions, 3);

  auto [client_end2, server_end2] = make_loopback_pair();
  PlayerClient stopped(*client_end2, {}, brain);
  std::atomic<bool> stop{true};
  RunControl control;
  control.stop = &stop;
  EXPECT_EQ(stopped.run(control).reason, RunResult::Reason::kStopped);
}

TEST(PlayerClient, OptionsAreChecked) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain idle;
  PlayerClientOptions o;
  o.version = 11;
  EXPECT_THROW(PlayerClient(*client_end, o, idle), std::invalid_argument);
  o.version = 20;
  EXPECT_THROW(PlayerClient(*client_end, o, idle), std::invalid_argument);
  o.version = 19;
  o.team_name = "bad name";
  EXPECT_THROW(PlayerClient(*client_end, o, idle), std::invalid_argument);
  o.team_name = "ok";
  o.server_timeout = 0ms;
  EXPECT_THROW(PlayerClient(*client_end, o, idle), std::invalid_argument);
  o.server_timeout = 1ms;
  o.version = 12;
  EXPECT_NO_THROW(PlayerClient(*client_end, o, idle));
}

TEST(PlayerClient, ReplaysARealGameAnsweringEveryThink) {
  auto [client_end, server_end] = make_loopback_pair();
  ScriptedBrain brain([](const WorldModel&) { return Commands{cmd::Turn{10}}; });
  PlayerClient client(*client_end, {}, brain);
  std::ifstream in(kGt + "gt_v15_keeper1.txt");
  ASSERT_TRUE(in);
  int thinks = 0;
  for (std::string line; std::getline(in, line);) {
    client.handle(line);
    if (line == "(think)") ++thinks;
  }
  EXPECT_EQ(client.stats().decode_errors, 0);
  EXPECT_EQ(thinks, 1505);
  const auto sent = drain(*server_end);
  EXPECT_EQ(std::count(sent.begin(), sent.end(), "(done)"), thinks);
  EXPECT_EQ(client.world().self().unum, 1);
  EXPECT_EQ(client.world().time(), 1501);  // the file ends with sense_body 1501
}

TEST(PlayerClient, OverUdpAgainstAFakeServer) {
  namespace asio = boost::asio;
  using asio::ip::udp;
  asio::io_context io;
  udp::socket welcome(io, udp::endpoint(asio::ip::address_v4::loopback(), 0));
  udp::socket session(io, udp::endpoint(asio::ip::address_v4::loopback(), 0));
  UdpChannelOptions uo;
  uo.port = welcome.local_endpoint().port();
  UdpChannel channel(uo);
  PlayerClientOptions o;
  o.version = 12;
  o.team_name = "Takers";
  ScriptedBrain brain([](const WorldModel&) { return Commands{cmd::Dash{80, 0}}; });
  PlayerClient client(channel, o, brain);
  client.start();
  std::array<char, 4096> buf{};
  udp::endpoint peer;
  auto n = welcome.receive_from(asio::buffer(buf), peer);
  EXPECT_EQ(std::string(buf.data(), n), std::string("(init Takers (version 12))\0", 27));
  for (const std::string m : {"(init r 1 before_kick_off)", "(think)"}) session.send_to(asio::buffer(m + '\0'), peer);
  std::string got;
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(channel.receive(got, 5s));
    client.handle(got);
  }
  EXPECT_TRUE(client.connected());
  EXPECT_EQ(client.world().self().side, protocol::Side::kRight);
  n = session.receive_from(asio::buffer(buf), peer);
  EXPECT_EQ(std::string(buf.data(), n), std::string("(dash 80)\0", 10));
  n = session.receive_from(asio::buffer(buf), peer);
  EXPECT_EQ(std::string(buf.data(), n), std::string("(done)\0", 7));
}

}  // namespace
}  // namespace rcss::client
