// Tests of the transport-independent Server: handshake order, per-mode timing of sense_body/see/think, synchronous
// timeouts, bad input, vanishing clients, keepaway start and max episodes, determinism. No sockets, virtual time.
#include "minisim/server/server.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "minisim/core/episode_log.hpp"
#include "minisim/server/encoders.hpp"

namespace {

using minisim::MatchParams;
using minisim::server::ClientId;
using minisim::server::ClientKind;
using minisim::server::Server;
using minisim::server::ServerOptions;
namespace rp = rcss::protocol;

/// Records every datagram per client.
class RecordingOutbox : public minisim::server::Outbox {
 public:
  void send(ClientId client, std::string_view text) override { sent[client].emplace_back(text); }
  void drop(ClientId client) override { dropped.push_back(client); }
  /// The heads ("sense_body", "see", "think") of what a client got, from index `from` on.
  std::vector<std::string> heads(ClientId c, std::size_t from = 0) {
    std::vector<std::string> out;
    auto& v = sent[c];
    for (std::size_t i = from; i < v.size(); ++i) out.push_back(v[i].substr(1, v[i].find_first_of(" )") - 1));
    return out;
  }
  int count(ClientId c, const std::string& head) {
    int n = 0;
    for (auto& h : heads(c)) n += h == head;
    return n;
  }
  std::map<ClientId, std::vector<std::string>> sent;
  std::vector<ClientId> dropped;
};

MatchParams make_params(bool synch, bool keepaway = true) {
  rp::ServerParams sp;
  sp.synch_mode = synch;
  sp.keepaway = keepaway;
  sp.keepaway_start = -1;
  sp.drop_ball_time = 0;
  sp.half_time = -1;
  sp.use_offside = false;
  sp.forbid_kick_off_offside = false;
  sp.coach_w_referee = true;  // the tests' trainers are offline coaches
  return MatchParams::build(sp, rp::PlayerParams{}, 1);
}

std::string with_nul(std::string s) {
  s.push_back('\0');
  return s;
}

TEST(Server, HandshakeOrderAsTheTranscript) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  auto heads = out.heads(1);
  ASSERT_EQ(heads.size(), 21u);
  EXPECT_EQ(out.sent[1][0], "(init l 1 before_kick_off)");
  EXPECT_EQ(heads[1], "server_param");
  EXPECT_EQ(heads[2], "player_param");
  for (int i = 0; i < 18; ++i) {
    EXPECT_EQ(heads[3 + i], "player_type");
    EXPECT_EQ(out.sent[1][3 + i].rfind("(player_type (id " + std::to_string(i) + ")", 0), 0u);
  }
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 12))"), 0);
  EXPECT_EQ(out.sent[2][0], "(init r 1 before_kick_off)");
  server.receive(ClientKind::kPlayer, 3, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_EQ(out.sent[3][0], "(init l 2 before_kick_off)");
  server.receive(ClientKind::kTrainer, 4, with_nul("(init (version 15))"), 0);
  EXPECT_EQ(out.sent[4][0], "(init ok)");
  server.receive(ClientKind::kOnlineCoach, 5, with_nul("(init Takers (version 15))"), 0);
  EXPECT_EQ(out.sent[5][0], "(init r ok)");
  server.receive(ClientKind::kPlayer, 6, with_nul("(init Third (version 15))"), 0);
  EXPECT_EQ(out.sent[6][0], "(error no_more_team_or_player_or_goalie)");
  server.receive(ClientKind::kPlayer, 7, with_nul("(init Keepers (version 19))"), 0);
  EXPECT_EQ(out.sent[7].at(21), "(ok synch_see)");
  EXPECT_EQ(server.player_count(), 4);
}

TEST(Server, BeforeTheClockStartsCyclesComeAtRcssserversPace) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  ServerOptions options;
  options.prekickoff_think_ms = 50;  // as the minisim program sets it
  Server server(params, 1, options, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.poll(0);   // a think to nobody, then the init is read
  server.poll(50);  // the player's first think
  ASSERT_EQ(out.count(1, "think"), 1);
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 51);
  const auto cycles = server.stats().cycles;
  // rcssserver sleeps 50 ms in each think while the game time is 0: the next cycle is not due before then.
  EXPECT_EQ(server.poll(51), 100);
  EXPECT_EQ(server.stats().cycles, cycles);
  server.poll(100);
  EXPECT_EQ(server.stats().cycles, cycles + 1);
}

TEST(Server, AnInitSentDuringThePauseBeforeAThinkIsReadAfterThatThink) {
  // rcssserver reads its sockets only while it waits for (done)s, so a player that joins a waiting server misses
  // the think that ends the pause, and its see timer starts one cycle later than the moment it sent its init.
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  ServerOptions options;
  options.prekickoff_think_ms = 50;
  Server server(params, 1, options, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_TRUE(out.sent[1].empty());
  server.poll(0);
  ASSERT_FALSE(out.sent[1].empty());
  EXPECT_EQ(out.sent[1][0], "(init l 1 before_kick_off)");
  EXPECT_EQ(out.count(1, "think"), 0);
  server.poll(50);
  EXPECT_EQ(out.count(1, "think"), 1);
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 51);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Keepers (version 15))"), 70);
  EXPECT_TRUE(out.sent[2].empty());
  EXPECT_EQ(server.poll(70), 100);
  EXPECT_TRUE(out.sent[2].empty());
  server.poll(100);
  EXPECT_EQ(out.count(1, "think"), 2);
  ASSERT_FALSE(out.sent[2].empty());
  EXPECT_EQ(out.sent[2][0], "(init l 2 before_kick_off)");
  EXPECT_EQ(out.count(2, "think"), 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 101);
  server.poll(150);
  EXPECT_EQ(out.count(1, "think"), 3);
  EXPECT_EQ(out.count(2, "think"), 1);
}

TEST(Server, RefusesATrainerOutsideCoachModeAsRcssserver) {
  rp::ServerParams sp;
  sp.synch_mode = true;
  sp.keepaway = true;
  const MatchParams params = MatchParams::build(sp, rp::PlayerParams{}, 1);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kTrainer, 4, with_nul("(init (version 15))"), 0);
  ASSERT_EQ(out.sent[4].size(), 1u);
  EXPECT_EQ(out.sent[4][0], "(error connected_offline_coach_without_coach_mode)");
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_EQ(out.sent[1][0], "(init l 1 before_kick_off)");  // players are not affected
}

TEST(Server, SynchronousCycleSendsSenseBodySeeThinkAndWaitsForDone) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  const std::size_t base = out.sent[1].size();
  // rcssserver's loop thinks at synch_offset, before its first step at simulator_step: the first think comes alone.
  server.poll(0);
  auto heads = out.heads(1, base);
  ASSERT_EQ(heads.size(), 1u);
  EXPECT_EQ(heads.front(), "think");
  EXPECT_EQ(server.stats().cycles, 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 0);
  const std::size_t second = out.sent[1].size();
  server.poll(0);
  heads = out.heads(1, second);
  ASSERT_FALSE(heads.empty());
  EXPECT_EQ(heads.front(), "sense_body");
  EXPECT_EQ(heads.back(), "think");
  const auto cycles = server.stats().cycles;
  server.poll(10);  // no (done): nothing happens
  EXPECT_EQ(server.stats().cycles, cycles);
  server.receive(ClientKind::kPlayer, 1, with_nul("(turn 10)(done)"), 10);
  server.poll(10);
  EXPECT_EQ(server.stats().cycles, cycles + 1);
  // 30 cycles at normal width: a see every 150 ms, two in three cycles
  const int sees_before = out.count(1, "see");
  for (int i = 0; i < 30; ++i) {
    server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 20);
    server.poll(20);
  }
  EXPECT_EQ(out.count(1, "see") - sees_before, 20);
  EXPECT_EQ(server.stats().missed_cycles, 0);
}

int sees_in_30_cycles(const char* view) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.poll(0);
  server.receive(ClientKind::kPlayer, 1, with_nul(std::string(view) + "(done)"), 0);
  server.poll(0);  // the change_view takes effect in this step
  const int before = out.count(1, "see");
  for (int i = 0; i < 30; ++i) {
    server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 0);
    server.poll(0);
  }
  return out.count(1, "see") - before;
}

TEST(Server, SeeRatePerViewMode) {
  EXPECT_EQ(sees_in_30_cycles("(change_view wide high)"), 10);    // 300 ms
  EXPECT_EQ(sees_in_30_cycles("(change_view normal low)"), 40);   // 75 ms
  EXPECT_EQ(sees_in_30_cycles("(change_view narrow high)"), 40);  // 75 ms
}

TEST(Server, RealTimeCyclesEvery100msWithSenseBodyEachCycle) {
  const MatchParams params = make_params(false);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_EQ(server.poll(0), 100);
  EXPECT_EQ(server.stats().cycles, 0);
  server.poll(99);
  EXPECT_EQ(server.stats().cycles, 0);
  server.poll(100);
  EXPECT_EQ(server.stats().cycles, 1);
  for (std::int64_t t = 200; t <= 3000; t += 50) server.poll(t);
  EXPECT_EQ(server.stats().cycles, 30);
  EXPECT_EQ(out.count(1, "sense_body"), 30);
  EXPECT_EQ(out.count(1, "see"), 20);
  EXPECT_EQ(out.count(1, "think"), 0);
}

TEST(Server, SilentClientIsSkippedAfterTheTimeoutAndThenNotWaitedFor) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  ServerOptions opt;
  opt.absent_after_missed = 3;
  Server server(params, 1, opt, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 15))"), 0);
  server.poll(0);
  std::int64_t now = 0;
  // client 2 answers, client 1 has vanished
  for (int i = 0; i < 3; ++i) {
    server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), now);
    EXPECT_EQ(server.poll(now), now + 1250);
    const auto cycles = server.stats().cycles;
    now += 1250;
    server.poll(now);
    EXPECT_EQ(server.stats().cycles, cycles + 1);
  }
  EXPECT_EQ(server.stats().missed_cycles, 3);
  // now it is not waited for: client 2 alone drives the cycles
  for (int i = 0; i < 10; ++i) {
    const auto cycles = server.stats().cycles;
    server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), now);
    server.poll(now);
    EXPECT_EQ(server.stats().cycles, cycles + 1);
  }
  // when it talks again it is waited for again
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), now);
  server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), now);
  server.poll(now);
  const auto cycles = server.stats().cycles;
  server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), now);
  server.poll(now + 1);
  EXPECT_EQ(server.stats().cycles, cycles);
}

TEST(Server, GarbageGetsErrorsAndTheServerRunsOn) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 9, "garbage", 0);
  EXPECT_EQ(out.sent[9].at(0), "(error illegal_command_form)");
  EXPECT_EQ(out.dropped, std::vector<ClientId>{9});
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.poll(0);
  const std::size_t base = out.sent[1].size();
  server.receive(ClientKind::kPlayer, 1, with_nul("(dash"), 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(fly 1)"), 0);
  server.receive(ClientKind::kPlayer, 1, "(turn 5)", 0);
  ASSERT_GE(out.sent[1].size(), base + 3);
  EXPECT_EQ(out.sent[1][base], "(error illegal_command_form)");
  EXPECT_EQ(out.sent[1][base + 1], "(error unknown_command)");
  EXPECT_EQ(out.sent[1][base + 2], "(warning message_not_null_terminated)");
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 0);
  const auto cycles = server.stats().cycles;
  server.poll(0);
  EXPECT_EQ(server.stats().cycles, cycles + 1);
  EXPECT_EQ(server.stats().bad_commands, 2);
}

/// Scripted keepaway: 1 keeper, 1 taker, trainer with eye on; the taker runs at the ball.
struct Match {
  explicit Match(std::uint64_t seed, int max_episodes)
      : params(make_params(true)), server(params, seed, options(max_episodes), out, nullptr) {
    server.set_episode_log(std::make_shared<minisim::EpisodeLog>(log));
    server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
    server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 12))"), 0);
    server.receive(ClientKind::kTrainer, 3, with_nul("(init (version 15))"), 0);
    server.receive(ClientKind::kTrainer, 3, with_nul("(eye on)(ear on)(start)"), 0);
    server.poll(0);
  }
  static ServerOptions options(int max_episodes) {
    ServerOptions o;
    o.max_episodes = max_episodes;
    return o;
  }
  /// The trainer plays the taker: it puts the taker on the ball (a 't' after 4 cycles), and every 7th cycle it moves
  /// the ball out of the region instead (an 'o').
  void run(int cycles) {
    for (int i = 0; i < cycles && !server.finished(); ++i) {
      server.receive(ClientKind::kPlayer, 1, with_nul("(turn 20)(say \"k1\")(done)"), 0);
      server.receive(ClientKind::kPlayer, 2, with_nul("(turn 5)(done)"), 0);  // stays where the trainer puts it
      server.receive(ClientKind::kTrainer, 3,
                     with_nul(i % 7 == 6 ? "(move (ball) 15 0)(done)" : "(move (player Takers 1) -6 -6.5)(done)"), 0);
      server.poll(0);
    }
  }
  MatchParams params;
  RecordingOutbox out;
  std::ostringstream log;
  Server server;
};

TEST(Server, TrainerStartsPlayAndGetsSeeGlobalAndThink) {
  Match m(5, 0);
  EXPECT_EQ(m.out.sent[3].at(21), "(ok eye on)");
  EXPECT_EQ(m.out.sent[3].at(22), "(ok ear on)");
  EXPECT_EQ(m.out.sent[3].at(23), "(ok start)");
  EXPECT_EQ(m.out.sent[3].at(24), "(hear referee 0 play_on)");
  bool heard = false;
  for (auto& s : m.out.sent[1]) heard = heard || s == "(hear 0 referee play_on)";
  EXPECT_TRUE(heard);
  m.run(5);
  EXPECT_GE(m.out.count(3, "see_global"), 5);
  EXPECT_GE(m.out.count(3, "think"), 5);
  EXPECT_GE(m.out.count(3, "hear"), 5);  // the keeper's says
  EXPECT_EQ(m.server.simulation().state().play_mode, minisim::PlayMode::kPlayOn);
}

TEST(Server, StartWaitsForKeepersAndTakers) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kTrainer, 3, with_nul("(init (version 15))"), 0);
  server.receive(ClientKind::kTrainer, 3, with_nul("(start)"), 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  for (int i = 0; i < 3; ++i) {
    server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 0);
    server.poll(0);
  }
  EXPECT_EQ(server.simulation().state().play_mode, minisim::PlayMode::kBeforeKickOff);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(done)"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), 0);
  server.poll(0);
  EXPECT_EQ(server.simulation().state().play_mode, minisim::PlayMode::kPlayOn);
}

TEST(Server, MaxEpisodesFinishesAndSameSeedGivesTheSameLog) {
  Match a(11, 3), b(11, 3);
  a.run(5000);
  b.run(5000);
  EXPECT_TRUE(a.server.finished());
  EXPECT_EQ(a.server.simulation().episodes_ended(), 3);
  EXPECT_EQ(a.log.str(), b.log.str());
  EXPECT_EQ(a.server.simulation().state_hash(), b.server.simulation().state_hash());
  EXPECT_EQ(a.out.sent, b.out.sent);
  EXPECT_NE(a.log.str().find("\tt\n"), std::string::npos) << a.log.str();
  EXPECT_NE(a.log.str().find("\to\n"), std::string::npos);
  Match c(12, 3);
  c.run(5000);
  EXPECT_NE(a.out.sent, c.out.sent);  // another seed, another match
}

TEST(Server, ByeRemovesThePlayer) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(bye)"), 0);
  EXPECT_EQ(server.player_count(), 1);
  EXPECT_EQ(out.dropped, std::vector<ClientId>{1});
  server.poll(0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(done)"), 0);
  const auto cycles = server.stats().cycles;
  server.poll(0);
  EXPECT_EQ(server.stats().cycles, cycles + 1);
}

}  // namespace

namespace {

TEST(Server, ReconnectTakesOverThePlayer) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 3, with_nul("(reconnect Keepers 2)"), 0);
  EXPECT_EQ(out.sent[3].at(0), "(reconnect l 2 before_kick_off)");
  EXPECT_EQ(out.heads(3).at(1), "server_param");
  EXPECT_EQ(out.dropped, std::vector<ClientId>{2});
  EXPECT_EQ(server.player_count(), 2);
  server.receive(ClientKind::kPlayer, 4, with_nul("(reconnect Keepers 7)"), 0);
  EXPECT_EQ(out.sent[4].at(0), "(error no_such_team_or_player)");
}

TEST(Server, KeepawayStartKicksOffAfterNSecondsOnceBothTeamsAreThere) {
  rp::ServerParams sp;
  sp.keepaway = true;
  sp.keepaway_start = 2;
  const MatchParams params = MatchParams::build(sp, rp::PlayerParams{}, 1);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.poll(0);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  for (std::int64_t t = 100; t <= 3000; t += 100) server.poll(t);
  EXPECT_EQ(server.simulation().state().play_mode, minisim::PlayMode::kBeforeKickOff);  // no takers: it waits
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 15))"), 3000);
  server.poll(3100);
  EXPECT_EQ(server.simulation().state().play_mode, minisim::PlayMode::kPlayOn);
  bool heard = false;
  for (auto& s : out.sent[2]) heard = heard || s.find("referee play_on") != std::string::npos;
  EXPECT_TRUE(heard);
}

TEST(Server, OnlineCoachHearsRefereeAndSaysWithEarOn) {
  const MatchParams params = make_params(true);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(init Keepers (version 15))"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(init Takers (version 15))"), 0);
  server.receive(ClientKind::kOnlineCoach, 5, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_EQ(out.sent[5].at(0), "(init l ok)");
  server.receive(ClientKind::kOnlineCoach, 6, with_nul("(init Keepers (version 15))"), 0);
  EXPECT_EQ(out.sent[6].at(0), "(error no_such_team_or_already_have_coach)");
  server.receive(ClientKind::kOnlineCoach, 5, with_nul("(ear on)(team_names)"), 0);
  EXPECT_EQ(out.sent[5].at(21), "(ok ear on)");
  EXPECT_EQ(out.sent[5].at(22), "(ok team_names (team l Keepers) (team r Takers))");
  server.receive(ClientKind::kPlayer, 1, with_nul("(say \"abc\")"), 0);
  EXPECT_EQ(out.sent[5].back(), "(hear 0 (p \"Keepers\" 1) \"abc\")");
  server.receive(ClientKind::kTrainer, 3, with_nul("(init (version 15))"), 0);
  server.receive(ClientKind::kTrainer, 3, with_nul("(start)"), 0);
  EXPECT_EQ(out.sent[5].back(), "(hear 0 referee play_on)");
  EXPECT_EQ(out.count(5, "think"), 0);  // eye off: no think, not waited for
}

}  // namespace
