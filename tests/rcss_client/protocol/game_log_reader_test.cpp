// Tests of GameLogReader: a real rcssserver 15.0.1 game log of our agents, and a table of malformed input.
#include "rcss_client/protocol/game_log_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace rcss::protocol {
namespace {

const std::string kLog = std::string(KA_TEST_DATA_DIR) + "/rcssserver15/our_agents/offset80.rcg";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GameLogReader, ReadsARealRcssserverLog) {
  GameLogReader reader;
  GameLog log;
  const auto err = reader.read_file(kLog, log);
  ASSERT_FALSE(err) << err->to_string();
  EXPECT_EQ(log.version, 5);
  ASSERT_TRUE(log.server_params);
  EXPECT_EQ(log.server_params->synch_offset, 80);
  EXPECT_TRUE(log.server_params->keepaway);
  ASSERT_TRUE(log.player_params);
  EXPECT_EQ(log.player_types.size(), 18u);
  ASSERT_EQ(log.play_modes.size(), 1u);
  EXPECT_EQ(log.play_modes[0].time, 0);
  EXPECT_EQ(log.play_modes[0].mode, "play_on");
  ASSERT_EQ(log.teams.size(), 1u);
  EXPECT_EQ(log.teams[0].left, "keepers");
  EXPECT_EQ(log.teams[0].right, "takers");
  ASSERT_EQ(log.msgs.size(), 1u);
  EXPECT_EQ(log.msgs[0].time, 187);  // written on exit, after the shows kept
  EXPECT_EQ(log.msgs[0].board, 1);
  EXPECT_EQ(log.msgs[0].text.rfind("(result ", 0), 0u);
  EXPECT_EQ(log.ignored_lines, 0);
  // one show per cycle 0-150 (the recording is cut there), each with all 22 slots
  ASSERT_EQ(log.shows.size(), 151u);
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    EXPECT_EQ(log.shows[i].time, static_cast<int>(i));
    EXPECT_EQ(log.shows[i].players.size(), 22u);
  }
  // (show 100 ((b) 4.8721 -7.6585 1.1752 -0.9607) ((l 1) 0 0x1 -6.5775 2.1865 -0.0068 0.3933 95.338 -90 (v h 360)
  //  (s 8000 1 1 129300) (c 14 50 23 0 0 121 0 120 0 0 0)) ... ((l 4) 0 0 -12 -37 0 0 ...
  const GameLogShow* s = log.show_at(100);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->time, 100);
  EXPECT_DOUBLE_EQ(s->ball_pos.x, 4.8721);
  EXPECT_DOUBLE_EQ(s->ball_pos.y, -7.6585);
  EXPECT_DOUBLE_EQ(s->ball_vel.x, 1.1752);
  EXPECT_DOUBLE_EQ(s->ball_vel.y, -0.9607);
  const GameLogPlayer* k1 = s->player(Side::kLeft, 1);
  ASSERT_NE(k1, nullptr);
  EXPECT_TRUE(k1->enabled());
  EXPECT_EQ(k1->type, 0);
  EXPECT_EQ(k1->state, 0x1u);
  EXPECT_DOUBLE_EQ(k1->pos.x, -6.5775);
  EXPECT_DOUBLE_EQ(k1->pos.y, 2.1865);
  EXPECT_DOUBLE_EQ(k1->vel.x, -0.0068);
  EXPECT_DOUBLE_EQ(k1->vel.y, 0.3933);
  EXPECT_DOUBLE_EQ(k1->body_deg, 95.338);
  EXPECT_DOUBLE_EQ(k1->neck_deg, -90);
  EXPECT_TRUE(k1->view_high);
  EXPECT_DOUBLE_EQ(k1->view_width_deg, 360);
  EXPECT_DOUBLE_EQ(k1->stamina, 8000);
  ASSERT_TRUE(k1->stamina_capacity);
  EXPECT_DOUBLE_EQ(*k1->stamina_capacity, 129300);
  EXPECT_EQ(k1->counts, (std::vector<int>{14, 50, 23, 0, 0, 121, 0, 120, 0, 0, 0}));
  const GameLogPlayer* l4 = s->player(Side::kLeft, 4);
  ASSERT_NE(l4, nullptr);
  EXPECT_FALSE(l4->enabled());
  EXPECT_DOUBLE_EQ(l4->pos.x, -12);
  const GameLogPlayer* t1 = s->player(Side::kRight, 1);
  ASSERT_NE(t1, nullptr);
  EXPECT_TRUE(t1->enabled());
  EXPECT_EQ(s->player(Side::kRight, 12), nullptr);
  EXPECT_EQ(log.show_at(151), nullptr);
  EXPECT_EQ(log.shows[100].line, s->line);
}

TEST(GameLogReader, StreamAndTextAgree) {
  const std::string text = slurp(kLog);
  GameLogReader reader;
  GameLog a, b;
  ASSERT_FALSE(reader.read(text, a));
  std::istringstream in(text);
  ASSERT_FALSE(reader.read(in, b));
  ASSERT_EQ(a.shows.size(), b.shows.size());
  EXPECT_DOUBLE_EQ(a.shows.back().ball_pos.x, b.shows.back().ball_pos.x);
}

TEST(GameLogReader, ToleratesBlankLinesCrLfOtherLinesAndRepeatedTimes) {
  const std::string text =
      "ULG5\r\n\r\n"
      "(show 3 ((b) 1 2 0 0) ((l 1) 0 0x9 1 2 0.5 0 90 0 (v l 180) (s 7000 0.9 1) (f r 2) (c 1 2)))\r\n"
      "(draw 3 (circle 0 0 1))\n"
      "(show 3 (pm 2) (tm keepers takers 0 0) ((b) 5 6 0 0) ((r 2) 1 0x3 -1 -2 0 0 0 0 4.5 6.5 (v h 90) (s 1 1 1 "
      "2)))\n";
  GameLogReader reader;
  GameLog log;
  const auto err = reader.read(text, log);
  ASSERT_FALSE(err) << err->to_string();
  ASSERT_EQ(log.shows.size(), 2u);
  EXPECT_EQ(log.ignored_lines, 1);
  const auto& p = log.shows[0].players.at(0);
  EXPECT_EQ(p.state, 0x9u);
  EXPECT_FALSE(p.view_high);
  EXPECT_DOUBLE_EQ(p.view_width_deg, 180);
  EXPECT_FALSE(p.stamina_capacity);
  ASSERT_TRUE(p.focus);
  EXPECT_EQ(p.focus->first, Side::kRight);
  EXPECT_EQ(p.focus->second, 2);
  const GameLogShow* last = log.show_at(3);  // the clock stood: the last show of the time
  ASSERT_NE(last, nullptr);
  EXPECT_DOUBLE_EQ(last->ball_pos.x, 5);
  EXPECT_EQ(last->play_mode_id, 2);
  ASSERT_TRUE(last->players.at(0).arm_target);
  EXPECT_DOUBLE_EQ(last->players[0].arm_target->y, 6.5);
}

struct Malformed {
  const char* name;
  std::string text;
  std::size_t line;     // expected line of the error (0: the file as a whole)
  const char* snippet;  // expected part of the snippet ("" to skip)
};

class GameLogMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(GameLogMalformed, IsAnErrorWithLineAndSnippet) {
  const Malformed& m = GetParam();
  GameLogReader reader;
  GameLog log;
  const auto err = reader.read(m.text, log);
  ASSERT_TRUE(err) << m.name;
  EXPECT_EQ(err->line, m.line) << err->to_string();
  EXPECT_FALSE(err->detail.empty());
  EXPECT_NE(err->snippet.find(m.snippet), std::string::npos) << err->to_string();
  EXPECT_NE(err->to_string().find(err->detail), std::string::npos);
}

const std::string kOk =
    "(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0)))\n";

INSTANTIATE_TEST_SUITE_P(
    Table, GameLogMalformed,
    ::testing::Values(
        Malformed{"empty", "", 0, ""}, Malformed{"only_blank", "\n\n", 0, ""},
        Malformed{"old_version", "ULG3\n" + kOk, 1, "ULG3"},
        Malformed{"binary_header", std::string("ULG\x01\n", 5), 1, "\\x01"}, Malformed{"no_header", kOk, 1, "(show 1"},
        Malformed{"unbalanced", "ULG5\n" + kOk + "(show 2 ((b) 0 0 0 0)\n", 3, "(show 2"},
        Malformed{"unexpected_close", "ULG5\n(show 2 ((b) 0 0 0 0)))\n", 2, ""},
        Malformed{"two_expressions", "ULG5\n(show 2 ((b) 0 0 0 0)) (x)\n", 2, ""},
        Malformed{"bare_atom", "ULG5\nhello\n", 2, "hello"}, Malformed{"headless_list", "ULG5\n((b) 1 2)\n", 2, "((b)"},
        Malformed{"too_long", "ULG5\n(show 1 " + std::string(40000, ' ') + ")\n", 2, ""},
        Malformed{"too_deep", "ULG5\n" + std::string(100, '(') + std::string(100, ')') + "\n", 2, ""},
        Malformed{"bad_time", "ULG5\n(show x ((b) 0 0 0 0))\n", 2, "x ((b)"},
        Malformed{"no_ball", "ULG5\n(show 1 ((l 1) 0 0x1 1 2 0 0 0 0))\n", 2, "(show 1"},
        Malformed{"short_ball", "ULG5\n(show 1 ((b) 0 0 0))\n", 2, "((b) 0 0 0)"},
        Malformed{"long_ball", "ULG5\n(show 1 ((b) 0 0 0 0 0))\n", 2, ""},
        Malformed{"nan_ball", "ULG5\n(show 1 ((b) nan 0 0 0))\n", 2, "nan"},
        Malformed{"inf_player", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 inf 2 0 0 0 0))\n", 2, "inf"},
        Malformed{"unknown_object", "ULG5\n(show 1 ((b) 0 0 0 0) ((g l) 1 2))\n", 2, "((g l)"},
        Malformed{"atom_in_show", "ULG5\n(show 1 ((b) 0 0 0 0) 7)\n", 2, "7"},
        Malformed{"unum_12", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 12) 0 0x1 1 2 0 0 0 0))\n", 2, "(l 12)"},
        Malformed{"side_x", "ULG5\n(show 1 ((b) 0 0 0 0) ((x 1) 0 0x1 1 2 0 0 0 0))\n", 2, "((x 1)"},
        Malformed{"no_type", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1)))\n", 2, "((l 1)"},
        Malformed{"bad_state", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0xZZ 1 2 0 0 0 0))\n", 2, "0xZZ"},
        Malformed{"no_neck", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 (v h 90)))\n", 2, "(v h 90)"},
        Malformed{"one_arm", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 5 (v h 90)))\n", 2, ""},
        Malformed{"view_quality", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (v x 90)))\n", 2, "(v x 90)"},
        Malformed{"short_stamina", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (s 8000)))\n", 2, "(s 8000)"},
        Malformed{"long_stamina", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (s 1 2 3 4 5)))\n", 2,
                  "(s 1 2"},
        Malformed{"focus", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (f l)))\n", 2, "(f l)"},
        Malformed{"counts", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (c 1 a)))\n", 2, "a)"},
        Malformed{"atom_after_blocks", "ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (v h 90) 3))\n", 2, "3)"},
        Malformed{"playmode", "ULG5\n(playmode 1)\n", 2, "(playmode 1)"},
        Malformed{"playmode_list", "ULG5\n(playmode 1 (play_on))\n", 2, ""},
        Malformed{"team", "ULG5\n(team 1 keepers)\n", 2, "(team 1"},
        Malformed{"team_score", "ULG5\n(team 1 keepers takers x 0)\n", 2, ""},
        Malformed{"msg", "ULG5\n(msg 1 x \"hi\")\n", 2, "(msg 1"},
        Malformed{"msg_quote", "ULG5\n(msg 1 1 \"hi)\n", 2, ""},
        Malformed{"server_param", "ULG5\n(server_param (ball_decay x))\n", 2, ""},
        Malformed{"player_type", "ULG5\n(player_type (id))\n", 2, ""},
        Malformed{"later_line", "ULG5\n" + kOk + kOk + kOk + "(show 4 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 zz))\n", 5,
                  "zz"}),
    [](const ::testing::TestParamInfo<Malformed>& info) { return std::string(info.param.name); });

TEST(GameLogReader, MissingFileIsAnErrorAtLineZero) {
  GameLogReader reader;
  GameLog log;
  const auto err = reader.read_file("/nonexistent/dir/x.rcg", log);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->line, 0u);
  EXPECT_NE(err->detail.find("/nonexistent/dir/x.rcg"), std::string::npos);
}

// Truncations and byte flips of the real log: either a clean read or an error with a line, never a crash.
TEST(GameLogReader, DamagedCopiesOfTheRealLogFailCleanly) {
  const std::string text = slurp(kLog);
  ASSERT_GT(text.size(), 10000u);
  std::mt19937_64 rng(7);
  GameLogReader reader;
  GameLog log;
  int errors = 0;
  for (int i = 0; i < 200; ++i) {
    std::string damaged = text;
    std::uniform_int_distribution<std::size_t> pos(0, damaged.size() - 1);
    if (i % 2 == 0) {
      damaged.resize(pos(rng));
    } else {
      for (int k = 0; k < 3; ++k) damaged[pos(rng)] = "()\"x \n\x01-0"[rng() % 10];
    }
    if (const auto err = reader.read(damaged, log)) {
      ++errors;
      EXPECT_FALSE(err->detail.empty());
    }
  }
  EXPECT_GT(errors, 50);
}

}  // namespace
}  // namespace rcss::protocol
