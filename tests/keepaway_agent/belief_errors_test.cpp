// Tests of the belief-error library: belief lines (good and malformed), matching to shows, frames, and the figures
// of a real rcssserver 15.0.1 recording of our agents.
#include "keepaway_agent/belief_errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace keepaway {
namespace {

namespace proto = rcss::protocol;

const std::string kDir = std::string(KA_TEST_DATA_DIR) + "/rcssserver15/our_agents/";

BeliefLine parse_ok(const std::string& line) {
  std::optional<BeliefLine> b;
  const auto err = parse_belief_line(line, b);
  EXPECT_FALSE(err) << *err;
  EXPECT_TRUE(b) << line;
  return b.value_or(BeliefLine{});
}

TEST(BeliefLine, ParsesTheAgentsDebugLine) {
  const auto b = parse_ok(
      "[08:28:52.205] [keepaway] [debug] belief 100 l 1 self 6.78 7.65 -133 ball -3.38 -6.69 1.00 players "
      "l2:-5.75:-5.54 r1:-7.66:-3.42 cmd (turn 7.19854)(say \"ugpMNuytI0\")");
  EXPECT_EQ(b.time, 100);
  EXPECT_EQ(b.side, Side::kLeft);
  EXPECT_EQ(b.unum, 1);
  EXPECT_DOUBLE_EQ(b.self_pos.x, 6.78);
  EXPECT_DOUBLE_EQ(b.self_pos.y, 7.65);
  EXPECT_DOUBLE_EQ(b.self_body_deg, -133);
  EXPECT_DOUBLE_EQ(b.ball_pos.x, -3.38);
  EXPECT_DOUBLE_EQ(b.ball_conf, 1.0);
  ASSERT_EQ(b.players.size(), 2u);
  EXPECT_EQ(b.players[1].side, Side::kRight);
  EXPECT_EQ(b.players[1].unum, 1);
  EXPECT_DOUBLE_EQ(b.players[1].pos.y, -3.42);
  EXPECT_EQ(b.commands, "(turn 7.19854)(say \"ugpMNuytI0\")");
}

TEST(BeliefLine, NoPlayersNoCommandsAndOtherLines) {
  const auto b = parse_ok("belief 0 r 1 self 0.00 0.00 0 ball 0.00 0.00 0.00 players cmd ");
  EXPECT_EQ(b.side, Side::kRight);
  EXPECT_TRUE(b.players.empty());
  EXPECT_TRUE(b.commands.empty());
  for (const char* other :
       {"", "[08:28:52.205] [keepaway] [info] connected as keepers 1 (left side), play mode x",
        "[08:28:52.205] [keepaway] [trace] recv (sense_body 0 (view_mode high normal))", "beliefs are not beliefs"}) {
    std::optional<BeliefLine> out;
    EXPECT_FALSE(parse_belief_line(other, out)) << other;
    EXPECT_FALSE(out) << other;
  }
}

TEST(BeliefLine, MalformedBeliefsAreErrors) {
  for (const char* bad : {
           "belief x l 1 self 1 2 3 ball 4 5 1 players cmd ",
           "belief 1 q 1 self 1 2 3 ball 4 5 1 players cmd ",
           "belief 1 l 0 self 1 2 3 ball 4 5 1 players cmd ",
           "belief 1 l 12 self 1 2 3 ball 4 5 1 players cmd ",
           "belief 1 l 1 self 1 2",
           "belief 1 l 1 me 1 2 3 ball 4 5 1 players cmd ",
           "belief 1 l 1 self 1 nan 3 ball 4 5 1 players cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 players cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 1 players l2:1 cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 1 players x2:1:2 cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 1 players l2:a:2 cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 1 players l0:1:2 cmd ",
           "belief 1 l 1 self 1 2 3 ball 4 5 1 players l2:1:2",
           "[x] [keepaway] [debug] belief 1 l 1",
       }) {
    std::optional<BeliefLine> out;
    const auto err = parse_belief_line(bad, out);
    ASSERT_TRUE(err) << bad;
    EXPECT_NE(err->find("malformed belief"), std::string::npos);
    EXPECT_FALSE(out);
  }
}

TEST(BeliefLog, NamesTheFileAndLineOfAMalformedBelief) {
  std::istringstream in(
      "[a] [keepaway] [info] hello\nbelief 1 l 1 self 1 2 3 ball 4 5 1 players cmd \nbelief 2 l 1 self\n");
  try {
    read_belief_log(in, "keeper1.log");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("keeper1.log:3:"), std::string::npos) << e.what();
  }
  std::istringstream ok(
      "belief 1 l 1 self 1 2 3 ball 4 5 1 players cmd \nother\nbelief 2 l 1 self 1 2 3 ball 4 5 1 players cmd \n");
  EXPECT_EQ(read_belief_log(ok, "x").size(), 2u);
}

proto::GameLog small_log() {
  const std::string text =
      "ULG5\n"
      "(show 1 ((b) 10 0 0 0) ((l 1) 0 0x1 1 1 0 0 0 0) ((l 4) 0 0 -12 -37 0 0 0 0) ((r 1) 0 0x1 5 5 0 0 0 0))\n"
      "(show 2 ((b) 10 0 0 0) ((l 1) 0 0x1 2 2 0 0 0 0) ((l 4) 0 0 -12 -37 0 0 0 0) ((r 1) 0 0x1 6 6 0 0 0 0))\n";
  proto::GameLogReader reader;
  proto::GameLog log;
  const auto err = reader.read(text, log);
  EXPECT_FALSE(err) << err->to_string();
  return log;
}

TEST(BeliefErrors, MatchesEachDecisionToTheShowOfItsTime) {
  std::vector<BeliefLine> beliefs{
      parse_ok("belief 1 l 1 self 1.3 1.4 0 ball 0 0 0 players r1:6:5 l4:0:0 cmd "),  // self 0.5, no ball, r1 1.0
      parse_ok("belief 2 l 1 self 9 9 0 ball 9 9 1 players cmd "),                    // the clock stood: not compared
      parse_ok("belief 2 l 1 self 2 2 0 ball 10 2 1 players cmd "),                   // self 0, ball 2
      parse_ok("belief 5 l 1 self 2 2 0 ball 10 2 1 players cmd "),                   // no show of 5
  };
  BeliefErrors e;
  e.add(small_log(), beliefs);
  ASSERT_EQ(e.players().size(), 1u);
  const auto& p = e.players().begin()->second;
  EXPECT_EQ(p.decisions, 4);
  EXPECT_EQ(p.compared, 2);
  EXPECT_EQ(p.clock_stood, 1);
  EXPECT_EQ(p.no_show, 1);
  EXPECT_EQ(p.ball_unknown, 1);
  EXPECT_EQ(p.others_absent, 1);  // l4 is a disabled slot
  ASSERT_EQ(p.self_m.size(), 2u);
  EXPECT_NEAR(p.self_m[0], 0.5, 1e-12);
  EXPECT_NEAR(p.self_m[1], 0.0, 1e-12);
  ASSERT_EQ(p.ball_m.size(), 1u);
  EXPECT_NEAR(p.ball_m[0], 2.0, 1e-12);
  ASSERT_EQ(p.others_m.size(), 1u);
  EXPECT_NEAR(p.others_m[0], 1.0, 1e-12);
  EXPECT_EQ(e.samples().size(), 4u);
  const auto all = summarize(e.overall("self"));
  EXPECT_EQ(all.count, 2u);
  const std::string text = e.format_text();
  EXPECT_NE(text.find("l1"), std::string::npos);
  EXPECT_NE(text.find("all"), std::string::npos);
  std::ostringstream csv, samples;
  e.write_csv(csv);
  e.write_samples_csv(samples);
  EXPECT_EQ(csv.str().rfind("player,kind,count,median_m,p90_m\nl1,self,2,", 0), 0u) << csv.str();
  EXPECT_NE(samples.str().find("l,1,1,player,r1,1.0000"), std::string::npos) << samples.str();
}

TEST(BeliefErrors, RightSideFrames) {
  const auto log = small_log();
  const std::vector<BeliefLine> field{parse_ok("belief 1 r 1 self 5 5 0 ball 10 0 1 players l1:1:1 cmd ")};
  const std::vector<BeliefLine> mirrored{parse_ok("belief 1 r 1 self -5 -5 0 ball -10 0 1 players l1:-1:-1 cmd ")};
  BeliefErrors a(RightFrame::kField), b(RightFrame::kMirrored);
  a.add(log, field);
  b.add(log, mirrored);
  for (const auto* e : {&a, &b}) {
    EXPECT_NEAR(summarize(e->overall("self")).median, 0.0, 1e-12);
    EXPECT_NEAR(summarize(e->overall("ball")).median, 0.0, 1e-12);
    EXPECT_NEAR(summarize(e->overall("others")).median, 0.0, 1e-12);
    const auto r = e->right_self_medians();
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->first, 0.0, 1e-12);
    EXPECT_NEAR(r->second, std::hypot(10.0, 10.0), 1e-9);
  }
}

TEST(BeliefErrors, Quantiles) {
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2);
  std::vector<double> v;
  for (int i = 1; i <= 10; ++i) v.push_back(i);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 9);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 10);
}

std::vector<BeliefLine> fixture_beliefs(const std::string& name) {
  std::ifstream in(kDir + name);
  EXPECT_TRUE(in) << name;
  return read_belief_log(in, name);
}

// The beliefs our agents logged while playing on rcssserver 15.0.1 (offset 80): the takers' beliefs are in the field
// frame (no mirroring), and the figures are what scripts/dev/record_our_agents.sh measured.
TEST(BeliefErrors, RecordedRcssserverMatch) {
  proto::GameLogReader reader;
  proto::GameLog log;
  const auto err = reader.read_file(kDir + "offset80.rcg", log);
  ASSERT_FALSE(err) << err->to_string();
  BeliefErrors e;
  e.add(log, fixture_beliefs("offset80_keeper1_beliefs.txt"));
  e.add(log, fixture_beliefs("offset80_taker1_beliefs.txt"));
  const auto& k1 = e.players().at({0, 1});
  const auto& t1 = e.players().at({1, 1});
  EXPECT_EQ(k1.decisions, 172);
  EXPECT_EQ(k1.compared, 151);    // game times 0-150
  EXPECT_EQ(k1.clock_stood, 21);  // decisions before kick-off, all at time 0
  EXPECT_EQ(t1.decisions, 166);
  EXPECT_EQ(t1.compared, 151);
  EXPECT_EQ(t1.others_absent, 0);
  const auto self = summarize(e.overall("self"));
  const auto ball = summarize(e.overall("ball"));
  const auto others = summarize(e.overall("others"));
  EXPECT_NEAR(self.median, 0.021, 0.002);
  EXPECT_NEAR(self.p90, 0.050, 0.002);
  EXPECT_NEAR(ball.median, 0.088, 0.002);
  EXPECT_NEAR(ball.p90, 0.350, 0.002);
  EXPECT_NEAR(others.median, 0.284, 0.002);
  EXPECT_NEAR(others.p90, 0.672, 0.002);
  const auto r = e.right_self_medians();
  ASSERT_TRUE(r);
  EXPECT_LT(r->first, 0.05);
  EXPECT_GT(r->second, 5.0);  // read as mirrored, the taker would be metres off
}

}  // namespace
}  // namespace keepaway
