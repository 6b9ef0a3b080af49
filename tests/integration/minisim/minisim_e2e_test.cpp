// End-to-end tests of build/bin/minisim over UDP: handshake and parameters as rcssserver 15.0.1's transcripts,
// see / sense_body timing per mode, bad input, a vanishing client, determinism, command-line errors, clean exits.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::head_of;
using ka::test::TempDir;
using ka::test::UdpClient;

const std::string kMinisim = std::string(KA_BIN_DIR) + "/minisim";
const fs::path kTranscripts = fs::path(KA_TEST_DATA_DIR) / "transcripts" / "rcssserver15";

/// A running minisim on free ports with the transcripts' keepaway settings plus `extra` arguments.
struct Minisim {
  explicit Minisim(std::vector<std::string> extra = {}, bool synch = true) : port(ka::test::free_port_triple()) {
    std::vector<std::string> args = {kMinisim,
                                     std::string("server::synch_mode=") + (synch ? "true" : "false"),
                                     "server::keepaway=true",
                                     "server::keepaway_start=-1",
                                     "server::keepaway_log_dir=./logs",
                                     "server::keepaway_log_fixed=true",
                                     "server::keepaway_log_fixed_name=kwy",
                                     "server::half_time=-1",
                                     "server::use_offside=false",
                                     "server::forbid_kick_off_offside=false",
                                     "server::drop_ball_time=0",
                                     "server::coach_w_referee=true",
                                     "server::text_logging=false",
                                     "server::game_logging=false",
                                     "server::port=" + std::to_string(port),
                                     "server::coach_port=" + std::to_string(port + 1),
                                     "server::olcoach_port=" + std::to_string(port + 2)};
    args.insert(args.end(), extra.begin(), extra.end());
    process.emplace(args, dir.path() / "minisim.log", dir.path());
    // Wait until its three ports are bound. (Not with a probe client: in synchronous mode minisim, as rcssserver,
    // reads a newcomer's init only after the next think, so a probe that gives up early stays connected.)
    for (int i = 0; i < 250 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  bool ready() const {
    for (int p = port; p < port + 3; ++p) {
      if (ka::test::udp_ports_free(p, 1)) return false;
    }
    return true;
  }
  std::string log() const {
    std::string all;
    for (auto& l : ka::test::read_lines(dir.path() / "minisim.log")) all += l + "\n";
    return all;
  }
  TempDir dir{"minisim_e2e"};
  int port;
  std::optional<ChildProcess> process;
};

std::string normalise_ports(std::string s) {
  return std::regex_replace(s, std::regex(R"(\((port|coach_port|olcoach_port) \d+\))"), "($1 P)");
}

/// Every message is one balanced s-expression (quotes respected).
void expect_decodes(const std::vector<std::string>& msgs) {
  for (const auto& s : msgs) {
    int depth = 0;
    bool quoted = false, closed_early = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const char c = s[i];
      if (c == '"') quoted = !quoted;
      if (quoted) continue;
      depth += c == '(' ? 1 : c == ')' ? -1 : 0;
      closed_early = closed_early || (depth == 0 && i + 1 < s.size());
    }
    EXPECT_TRUE(depth == 0 && !quoted && !closed_early && s.front() == '(') << s.substr(0, 120);
  }
}

int key_count(const std::string& msg) {
  const std::regex key(R"(\(([a-z_0-9]+) )");
  return static_cast<int>(std::distance(std::sregex_iterator(msg.begin(), msg.end(), key), std::sregex_iterator())) - 1;
}

class Handshake : public ::testing::TestWithParam<int> {};

TEST_P(Handshake, SameMessagesAndParametersAsRcssserver15) {
  const int version = GetParam();
  const auto transcript = ka::test::read_lines(kTranscripts / ("v" + std::to_string(version) + "_player.txt"));
  ASSERT_GE(transcript.size(), 40u);
  Minisim server;
  UdpClient keeper;
  keeper.send("(init Keepers (version " + std::to_string(version) + "))", server.port);
  std::vector<std::string> got;
  for (int i = 0; i < 21; ++i) got.push_back(keeper.receive().value_or("(timeout)"));
  for (int i = 0; i < 21; ++i) EXPECT_EQ(head_of(got[i]), head_of(transcript[i])) << i;
  EXPECT_EQ(got[0], transcript[0]);
  EXPECT_EQ(normalise_ports(got[1]), normalise_ports(transcript[1]));
  const std::regex seed(R"(\(random_seed -?\d+\))");
  EXPECT_EQ(std::regex_replace(got[2], seed, ""), std::regex_replace(transcript[2], seed, ""));
  EXPECT_EQ(got[3], transcript[3]);  // player type 0 is the default player
  EXPECT_EQ(key_count(got[1]), version == 15 ? 188 : 173);
  EXPECT_EQ(key_count(got[2]), version == 15 ? 29 : 24);
  expect_decodes(got);
  // then every cycle: sense_body, a see in two cycles of three, think. The loop thinks once before its first step, and
  // a see whose visual tick falls after a think arrives before the next sense_body.
  std::vector<std::string> first;
  ASSERT_TRUE(keeper.receive_until("(think)", &first));
  keeper.send("(done)");
  std::map<std::string, int> counts;
  for (int cycle = 0; cycle < 30; ++cycle) {
    std::vector<std::string> seen;
    ASSERT_TRUE(keeper.receive_until("(think)", &seen));
    const auto body = std::find_if(seen.begin(), seen.end(), [](const std::string& m) { return head_of(m) != "see"; });
    ASSERT_NE(body, seen.end());
    EXPECT_EQ(head_of(*body), "sense_body");
    for (auto& s : seen) ++counts[head_of(s)];
    expect_decodes(seen);
    keeper.send("(turn 10)(done)");
  }
  EXPECT_EQ(counts["sense_body"], 30);
  EXPECT_EQ(counts["think"], 30);
  EXPECT_EQ(counts["see"], 20);
  std::map<std::string, int> transcript_counts;
  for (std::size_t i = 21; i < transcript.size(); ++i) ++transcript_counts[head_of(transcript[i])];
  for (const char* kind : {"sense_body", "see", "think"}) EXPECT_GT(transcript_counts[kind], 0) << kind;
}

INSTANTIATE_TEST_SUITE_P(Versions, Handshake, ::testing::Values(15, 12));

TEST(Minisim, TrainerHandshakeAndSeeGlobal) {
  Minisim server;
  UdpClient keeper, taker, trainer;
  keeper.send("(init Keepers (version 15))", server.port);
  taker.send("(init Takers (version 15))", server.port);
  ASSERT_TRUE(keeper.receive());
  ASSERT_TRUE(taker.receive());
  trainer.send("(init (version 15))", server.port + 1);
  std::vector<std::string> got;
  for (int i = 0; i < 21; ++i) got.push_back(trainer.receive().value_or("(timeout)"));
  EXPECT_EQ(got[0], "(init ok)");
  EXPECT_EQ(head_of(got[1]), "server_param");
  EXPECT_EQ(head_of(got[20]), "player_type");
  trainer.send("(eye on)");
  trainer.send("(start)");
  std::vector<std::string> seen;
  ASSERT_TRUE(trainer.receive_until("(see_global", &seen, 5000));
  EXPECT_EQ(seen[0], "(ok eye on)");
  EXPECT_EQ(seen[1], "(ok start)");
  expect_decodes(seen);
}

TEST(Minisim, RealTimeSeeAndSenseBodyRates) {
  Minisim server({}, false);
  UdpClient keeper;
  keeper.send("(init Keepers (version 15))", server.port);
  std::map<std::string, int> counts;
  std::vector<std::string> seen;
  ASSERT_TRUE(keeper.receive_until("(sense_body", &seen));  // counting starts at a cycle boundary
  for (int i = 0; i < 30; ++i) {
    seen.clear();
    ASSERT_TRUE(keeper.receive_until("(sense_body", &seen));
    for (auto& s : seen) ++counts[head_of(s)];
  }
  EXPECT_EQ(counts["sense_body"], 30);
  EXPECT_EQ(counts["think"], 0);
  EXPECT_EQ(counts["see"], 20);  // a see every 150 ms
  keeper.send("(change_view wide high)");
  ASSERT_TRUE(keeper.receive_until("(sense_body"));
  ASSERT_TRUE(keeper.receive_until("(sense_body"));
  counts.clear();
  for (int i = 0; i < 15; ++i) {
    seen.clear();
    ASSERT_TRUE(keeper.receive_until("(sense_body", &seen));
    for (auto& s : seen) ++counts[head_of(s)];
  }
  EXPECT_EQ(counts["see"], 5);  // a see every 300 ms
}

TEST(Minisim, GarbageGetsErrorRepliesAndTheServerRunsOn) {
  Minisim server;
  UdpClient keeper, stranger;
  stranger.send("hello?", server.port);
  EXPECT_EQ(stranger.receive(), "(error illegal_command_form)");
  keeper.send("(init Keepers (version 15))", server.port);
  ASSERT_TRUE(keeper.receive_until("(think)"));
  keeper.send("(dash");
  EXPECT_EQ(keeper.receive_until("(error"), "(error illegal_command_form)");
  keeper.send("(fly 3)");
  EXPECT_EQ(keeper.receive_until("(error"), "(error unknown_command)");
  keeper.send("(turn 5)", 0, false);
  EXPECT_EQ(keeper.receive_until("(warning"), "(warning message_not_null_terminated)");
  std::string junk(3000, '(');
  keeper.send(junk);
  EXPECT_EQ(keeper.receive_until("(error"), "(error illegal_command_form)");
  for (int i = 0; i < 5; ++i) {
    keeper.send("(done)");
    ASSERT_TRUE(keeper.receive_until("(think)"));
  }
}

TEST(Minisim, AVanishedClientDoesNotStopTheOthers) {
  Minisim server({"--synch-timeout-ms", "100", "--absent-after", "2"});
  UdpClient keeper, taker;
  {
    UdpClient quitter;
    quitter.send("(init Keepers (version 15))", server.port);
    ASSERT_TRUE(quitter.receive_until("(think)"));
  }  // its socket is gone without a bye
  taker.send("(init Takers (version 15))", server.port);
  int thinks = 0;
  for (int i = 0; i < 40; ++i) {
    if (!taker.receive_until("(think)", nullptr, 3000)) break;
    ++thinks;
    taker.send("(done)");
  }
  EXPECT_EQ(thinks, 40);
  EXPECT_NE(server.log().find("no (done)"), std::string::npos);
}

/// A scripted match in synchronous mode: keeper turns, taker dashes; the trainer puts the taker on the ball
/// (episodes end with t) and every 7th cycle moves the ball out (o). minisim exits after 3 episodes.
std::vector<std::string> scripted_episode_log(int seed) {
  Minisim server({"--seed", std::to_string(seed), "--max-episodes", "3"});
  UdpClient keeper, taker, trainer;
  keeper.send("(init Keepers (version 15))", server.port);
  taker.send("(init Takers (version 12))", server.port);
  trainer.send("(init (version 15))", server.port + 1);
  for (int i = 0; i < 21; ++i) trainer.receive();
  trainer.send("(eye on)");
  trainer.send("(start)");
  std::optional<int> code;
  for (int cycle = 0; cycle < 2000 && !code; ++cycle) {
    if (keeper.receive_until("(think)", nullptr, 2000)) keeper.send("(turn 20)(done)");
    if (taker.receive_until("(think)", nullptr, 2000)) taker.send("(dash 100)(done)");
    if (trainer.receive_until("(think)", nullptr, 2000))
      trainer.send(cycle % 7 == 6 ? "(move (ball) 15 0)(done)" : "(move (player Takers 1) -6 -6.5)(done)");
    code = server.process->wait_for(std::chrono::milliseconds(0));
  }
  if (!code) code = server.process->wait_for(std::chrono::seconds(5));
  EXPECT_EQ(code, 0) << server.log();
  return ka::test::read_lines(server.dir.path() / "logs" / "kwy.kwy");
}

TEST(Minisim, SameSeedSameEpisodeLogAndExitAfterMaxEpisodes) {
  const auto a = scripted_episode_log(7);
  const auto b = scripted_episode_log(7);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  int episodes = 0;
  for (auto& l : a) episodes += !l.empty() && l[0] != '#';
  EXPECT_EQ(episodes, 3);
  EXPECT_EQ(a.front(), "# Keepers: 1");
}

TEST(Minisim, CommandLineErrors) {
  TempDir dir("minisim_e2e");
  {
    ChildProcess p({kMinisim, "server::no_such_param=1"}, dir.path() / "out.txt", dir.path());
    EXPECT_EQ(p.wait_for(std::chrono::seconds(10)), 2);
  }
  EXPECT_NE(ka::test::read_lines(dir.path() / "out.txt").at(0).find("no_such_param"), std::string::npos);
  {
    ChildProcess p({kMinisim, "server::visible_angle=abc"}, dir.path() / "out.txt", dir.path());
    EXPECT_EQ(p.wait_for(std::chrono::seconds(10)), 2);
  }
  {
    ChildProcess p({kMinisim, "--help"}, dir.path() / "out.txt", dir.path());
    EXPECT_EQ(p.wait_for(std::chrono::seconds(10)), 0);
  }
  // a port in use: start one server, then another on the same ports
  Minisim first;
  ChildProcess second(
      {kMinisim, "server::port=" + std::to_string(first.port), "server::coach_port=" + std::to_string(first.port + 1),
       "server::olcoach_port=" + std::to_string(first.port + 2)},
      dir.path() / "second.txt", dir.path());
  EXPECT_EQ(second.wait_for(std::chrono::seconds(10)), 1);
  bool named = false;
  for (auto& l : ka::test::read_lines(dir.path() / "second.txt"))
    named = named || l.find(std::to_string(first.port)) != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(Minisim, GameLogDirectoryThatCannotBeCreatedExitsWith1) {
  TempDir dir("minisim_e2e");
  std::ofstream(dir.path() / "file") << "not a directory";
  const std::string bad = (dir.path() / "file" / "logs").string();
  const int port = ka::test::free_port_triple();
  ChildProcess p({kMinisim, "server::game_logging=true", "server::game_log_dir=" + bad,
                  "server::keepaway_logging=false", "server::port=" + std::to_string(port),
                  "server::coach_port=" + std::to_string(port + 1), "server::olcoach_port=" + std::to_string(port + 2)},
                 dir.path() / "out.txt", dir.path());
  EXPECT_EQ(p.wait_for(std::chrono::seconds(10)), 1);
  const std::string out = ka::test::slurp(dir.path() / "out.txt");
  EXPECT_NE(out.find(bad), std::string::npos) << out;
  EXPECT_NE(out.find("server::game_log_dir"), std::string::npos) << out;
}

TEST(Minisim, CleanExitOnSigterm) {
  Minisim server;
  server.process->signal(SIGTERM);
  EXPECT_EQ(server.process->wait_for(std::chrono::seconds(5)), 0);
}

}  // namespace
