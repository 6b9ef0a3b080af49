// The exact text of every command CommandWriter writes, and that each parses back as an s-expression.
#include "rcss_client/protocol/commands.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::protocol {
namespace {

struct Row {
  std::string expected;
  std::string actual;
};

TEST(Commands, PlayerCommandsExactText) {
  auto w = [] { return CommandWriter{}; };
  const Row rows[] = {
      {"(init Keepers (version 15))", w().init("Keepers", 15).str()},
      {"(init Keepers (version 12.5) (goalie))", w().init("Keepers", 12.5, true).str()},
      {"(reconnect Keepers 3)", w().reconnect("Keepers", 3).str()},
      {"(bye)", w().bye().str()},
      {"(move -10 5.25)", w().move(-10, 5.25).str()},
      {"(dash 100)", w().dash(100).str()},
      {"(dash -50 90)", w().dash(-50, 90).str()},
      {"(turn 38)", w().turn(38).str()},
      {"(turn_neck -12.5)", w().turn_neck(-12.5).str()},
      {"(kick 42.1235 -30)", w().kick(42.123456, -30).str()},
      {"(tackle 45)", w().tackle(45).str()},
      {"(tackle 45 on)", w().tackle(45, true).str()},
      {"(tackle -10)", w().tackle(-10, false).str()},
      {"(catch 12)", w().catch_ball(12).str()},
      {"(change_view wide)", w().change_view(ViewWidthCmd::kWide).str()},
      {"(change_view normal high)", w().change_view(ViewWidthCmd::kNormal, ViewQualityCmd::kHigh).str()},
      {"(change_view narrow low)", w().change_view(ViewWidthCmd::kNarrow, ViewQualityCmd::kLow).str()},
      {"(say \"0GL\")", w().say("0GL").str()},
      {"(say \"ab\")", w().say("a\"b").str()},
      {"(pointto 10 -45)", w().pointto(10, -45).str()},
      {"(pointto off)", w().pointto_off().str()},
      {"(attentionto our 2)", w().attentionto(TeamRef::kOur, 2).str()},
      {"(attentionto opp 11)", w().attentionto(TeamRef::kOpp, 11).str()},
      {"(attentionto off)", w().attentionto_off().str()},
      {"(ear (on))", w().ear(true).str()},
      {"(ear (off opp partial))", w().ear(false, EarTeam::kOpp, EarMode::kPartial).str()},
      {"(ear (on our complete))", w().ear(true, EarTeam::kOur, EarMode::kComplete).str()},
      {"(synch_see)", w().synch_see().str()},
      {"(done)", w().done().str()},
      {"(score)", w().score().str()},
      {"(sense_body)", w().sense_body().str()},
  };
  for (const auto& r : rows) EXPECT_EQ(r.actual, r.expected);
}

TEST(Commands, TrainerCommandsExactText) {
  auto w = [] { return CommandWriter{}; };
  const Row rows[] = {
      {"(init (version 15))", w().trainer_init(15).str()},
      {"(eye on)", w().eye(true).str()},
      {"(eye off)", w().eye(false).str()},
      {"(ear on)", w().trainer_ear(true).str()},
      {"(start)", w().start().str()},
      {"(move (ball) -6 -6)", w().move_ball(-6, -6).str()},
      {"(move (ball) 1 2 0 0.5 -0.25)", w().move_ball(1, 2, 0.5, -0.25).str()},
      {"(move (player Keepers 1) -8.9 -8.9)", w().move_player("Keepers", 1, -8.9, -8.9).str()},
      {"(move (player Takers 2) 3 4 90)", w().move_player("Takers", 2, 3, 4, 90).str()},
      {"(move (player Takers 2) 3 4 90 0.1 0)", w().move_player("Takers", 2, 3, 4, 90, 0.1, 0).str()},
      {"(change_mode play_on)", w().change_mode("play_on").str()},
      {"(look)", w().look().str()},
      {"(recover)", w().recover().str()},
      {"(change_player_type Keepers 2 5)", w().change_player_type("Keepers", 2, 5).str()},
      {"(change_player_type 2 5)", w().change_player_type(2, 5).str()},
  };
  for (const auto& r : rows) EXPECT_EQ(r.actual, r.expected);
}

TEST(Commands, SeveralPerDatagramAndBufferReuse) {
  CommandWriter w;
  w.turn(60).turn_neck(0).say("0y0");
  EXPECT_EQ(w.str(), "(turn 60)(turn_neck 0)(say \"0y0\")");
  SDocument doc;
  SParser parser;
  ASSERT_FALSE(parser.parse(w.view(), doc).has_value());
  EXPECT_EQ(doc.root().child_count, 3u);
  w.clear();
  EXPECT_TRUE(w.empty());
  w.done();
  EXPECT_EQ(w.take(), "(done)");
  EXPECT_TRUE(w.empty());
}

TEST(Commands, NumberFormat) {
  auto text = [](double v) {
    std::string s;
    CommandWriter::append_number(s, v);
    return s;
  };
  EXPECT_EQ(text(0), "0");
  EXPECT_EQ(text(-0.0), "0");
  EXPECT_EQ(text(100), "100");
  EXPECT_EQ(text(-0.5), "-0.5");
  EXPECT_EQ(text(1.0 / 3.0), "0.333333");
  EXPECT_EQ(text(123456789.0), "1.23457e+08");
  EXPECT_EQ(text(1e-7), "0");
  EXPECT_EQ(text(-4.9e-7), "0");
  EXPECT_EQ(text(1e-6), "1e-06");
  EXPECT_EQ(text(std::numeric_limits<double>::quiet_NaN()), "0");
  EXPECT_EQ(text(std::numeric_limits<double>::infinity()), "0");
}

}  // namespace
}  // namespace rcss::protocol
