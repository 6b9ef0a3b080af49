// Tests of InProcessMatch: episodes end and are logged as .kwy lines; a seed repeats exactly; seeds differ.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "trainer/classic_setup.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace trainer::inprocess {
namespace {

MatchOptions options(std::uint64_t seed) {
  MatchOptions o;
  o.setup.seed = seed;
  return o;
}

TEST(InProcessMatch, PlaysTheRequestedEpisodesWithConsistentRecords) {
  InProcessMatch m(options(3));
  const auto& eps = m.run(5);
  ASSERT_EQ(eps.size(), 5u);
  int prev_end = -1;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    EXPECT_EQ(eps[i].episode, static_cast<int>(i) + 1);
    EXPECT_EQ(eps[i].duration, eps[i].end - eps[i].start);
    EXPECT_GT(eps[i].duration, 0);
    EXPECT_TRUE(eps[i].reason == 'o' || eps[i].reason == 't');
    if (prev_end >= 0) {
      EXPECT_EQ(eps[i].start, prev_end);
    }
    prev_end = eps[i].end;
  }
  EXPECT_EQ(m.server().player_count(), 5);
  // Every agent took part: all acted in (almost) every cycle.
  for (int i = 0; i < m.player_count(); ++i) {
    const auto& client = m.player(i).client;
    EXPECT_TRUE(client.synchronous());
    EXPECT_EQ(client.stats().decode_errors, 0);
    EXPECT_EQ(client.stats().server_errors, 0);
    EXPECT_GT(client.stats().decisions, eps.back().end - 5);
  }
  EXPECT_EQ(m.server().stats().bad_commands, 0);
  EXPECT_EQ(m.server().stats().missed_cycles, 0);
  EXPECT_NE(m.kwy_text().find("# Keepers: 3"), std::string::npos);
  EXPECT_EQ(parse_kwy_text(m.kwy_text()), eps);
}

TEST(InProcessMatch, SameSeedSameLogAndState) {
  InProcessMatch a(options(11)), b(options(11));
  EXPECT_EQ(a.run(4), b.run(4));
  EXPECT_EQ(a.kwy_text(), b.kwy_text());
  EXPECT_EQ(a.server().simulation().state_hash(), b.server().simulation().state_hash());
}

TEST(InProcessMatch, DifferentSeedsDiffer) {
  InProcessMatch a(options(1)), b(options(2));
  EXPECT_NE(a.run(4), b.run(4));
}

// Why the golden test holds the UDP server's clock until everybody has joined: cycles before kick-off (players
// turning, vision phases) change the whole match.
TEST(InProcessMatch, CyclesBeforeKickOffChangeTheMatch) {
  MatchOptions a = options(1), b = options(1);
  b.join_cycles = 2;
  InProcessMatch ma(std::move(a)), mb(std::move(b));
  EXPECT_NE(ma.run(4), mb.run(4));
}

TEST(InProcessMatch, WritesTheKwyFileWhenAsked) {
  const auto path = std::filesystem::temp_directory_path() / ("ka_inproc_" + std::to_string(::getpid()) + ".kwy");
  MatchOptions o = options(5);
  o.kwy_path = path.string();
  std::string text;
  {
    InProcessMatch m(std::move(o));
    m.run(3);
    text = m.kwy_text();
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), text);
  std::filesystem::remove(path);
}

TEST(InProcessMatch, PolicyFactoryIsUsedPerKeeper) {
  MatchOptions o = options(7);
  std::vector<int> unums;
  o.keeper_policy = [&](int unum) {
    unums.push_back(unum);
    return std::unique_ptr<keepaway::Policy>(std::make_unique<keepaway::HoldPolicy>());
  };
  InProcessMatch m(std::move(o));
  const auto& eps = m.run(3);
  EXPECT_EQ(unums, (std::vector<int>{1, 2, 3}));
  ASSERT_NE(m.player(0).agent.keeper(), nullptr);
  EXPECT_EQ(m.player(0).agent.keeper()->policy().name(), "hold");
  // Always-hold episodes are short (the benchmark: about 3 s).
  double mean = 0;
  for (const auto& e : eps) mean += e.duration;
  EXPECT_LT(mean / 3.0, 150.0);
}

TEST(InProcessMatch, BadOverridesAreRefused) {
  MatchOptions o = options(1);
  o.setup.server_args = {"server::no_such_param=1"};
  EXPECT_THROW(InProcessMatch{std::move(o)}, std::invalid_argument);
  MatchOptions p = options(1);
  p.setup.keepers = 1;
  EXPECT_THROW(InProcessMatch{std::move(p)}, std::invalid_argument);
}

TEST(CycleSeconds, FromTheLastSimulatorStepElseRcssserversDefault) {
  EXPECT_DOUBLE_EQ(cycle_seconds({}), 0.1);
  EXPECT_DOUBLE_EQ(cycle_seconds(classic_keepaway_tokens()), 0.1);
  EXPECT_DOUBLE_EQ(cycle_seconds({"server::simulator_step=200", "server::synch_offset=60"}), 0.2);
  EXPECT_DOUBLE_EQ(cycle_seconds({"server::simulator_step=200", "server::simulator_step=50"}), 0.05);
  for (const char* bad : {"server::simulator_step=0", "server::simulator_step=-5", "server::simulator_step=fast",
                          "server::simulator_step=", "server::simulator_step=200000"}) {
    EXPECT_THROW((void)cycle_seconds({bad}), std::invalid_argument) << bad;
  }
}

TEST(PlayEpisodeDurations, CountSecondsAtTheMatchsSimulatorStep) {
  for (const int step_ms : {100, 200}) {
    MatchOptions o = options(5);
    if (step_ms != 100) o.setup.server_args = {"server::simulator_step=" + std::to_string(step_ms)};
    InProcessMatch m(o);
    const auto& eps = m.run(3);
    const std::vector<double> seconds = play_episode_durations_s(o, 3);
    ASSERT_EQ(seconds.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(seconds[i], eps[i].duration * step_ms / 1000.0) << step_ms;
  }
}

TEST(ParseKwyText, RejectsMalformedLines) {
  EXPECT_THROW(parse_kwy_text("1\t2\n"), std::invalid_argument);
  EXPECT_EQ(parse_kwy_text("# x\n1\t0\t30\t30\tt\n").size(), 1u);
}

}  // namespace
}  // namespace trainer::inprocess
