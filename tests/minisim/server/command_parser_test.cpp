// Tests of the command parser: every command form, several per datagram, and tables of malformed input.
#include "minisim/server/command_parser.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using minisim::server::ClientKind;
using minisim::server::CommandParser;
using minisim::server::ParsedCommands;
namespace cmd = minisim::server::cmd;

ParsedCommands parse(ClientKind kind, std::string text, bool nul = true) {
  if (nul) text.push_back('\0');
  CommandParser p;
  ParsedCommands out;
  p.parse(kind, text, out);
  return out;
}

TEST(CommandParser, SeveralPlayerCommandsInOneDatagram) {
  auto r = parse(ClientKind::kPlayer, "(dash 80 45)(turn_neck -30)(say \"k1 b 3\")(kick 100 -30.5)(done)");
  ASSERT_EQ(r.commands.size(), 5u);
  EXPECT_TRUE(r.replies.empty());
  auto& d = std::get<cmd::Dash>(r.commands[0]);
  EXPECT_DOUBLE_EQ(d.power, 80);
  EXPECT_DOUBLE_EQ(d.dir_deg, 45);
  EXPECT_DOUBLE_EQ(std::get<cmd::TurnNeck>(r.commands[1]).moment_deg, -30);
  EXPECT_EQ(std::get<cmd::Say>(r.commands[2]).message, "k1 b 3");
  EXPECT_DOUBLE_EQ(std::get<cmd::Kick>(r.commands[3]).dir_deg, -30.5);
  EXPECT_TRUE(std::holds_alternative<cmd::Done>(r.commands[4]));
}

TEST(CommandParser, EveryPlayerCommand) {
  const char* ok[] = {"(dash 100)",
                      "(turn 30)",
                      "(turn_neck 10)",
                      "(kick 50 0)",
                      "(catch 45)",
                      "(move -10 5)",
                      "(tackle 50)",
                      "(tackle 50 on)",
                      "(say hello)",
                      "(pointto 10 30)",
                      "(pointto off)",
                      "(attentionto our 2)",
                      "(attentionto opp 3)",
                      "(attentionto off)",
                      "(change_view wide high)",
                      "(change_view narrow)",
                      "(change_focus 5 10)",
                      "(sense_body)",
                      "(score)",
                      "(compression 0)",
                      "(clang (ver 7 8))",
                      "(ear (on our partial))",
                      "(ear (off))",
                      "(synch_see)",
                      "(done)",
                      "(bye)"};
  for (const char* text : ok) {
    auto r = parse(ClientKind::kPlayer, text);
    EXPECT_EQ(r.commands.size(), 1u) << text;
    EXPECT_EQ(r.faults, 0) << text;
  }
  auto v = parse(ClientKind::kPlayer, "(change_view narrow low)");
  EXPECT_EQ(std::get<cmd::ChangeView>(v.commands[0]).width, rcss::protocol::ViewWidth::kNarrow);
  EXPECT_EQ(std::get<cmd::ChangeView>(v.commands[0]).quality, rcss::protocol::ViewQuality::kLow);
  auto m = parse(ClientKind::kPlayer, "(move -10 5)");
  EXPECT_DOUBLE_EQ(std::get<cmd::Move>(m.commands[0]).pos.x, -10);
}

TEST(CommandParser, MalformedCommandsGetIllegalCommandForm) {
  const char* bad[] = {"(dash)",
                       "(dash x)",
                       "(dash 1 2 3)",
                       "(turn nan)",
                       "(turn inf)",
                       "(kick 10)",
                       "(move 1)",
                       "(change_view huge)",
                       "(change_view wide medium)",
                       "(pointto 3)",
                       "(attentionto our 12)",
                       "(say)",
                       "(tackle 1 maybe)",
                       "(turn 1e999)",
                       "(dash (1))",
                       "(compression 10)"};
  for (const char* text : bad) {
    auto r = parse(ClientKind::kPlayer, text);
    EXPECT_TRUE(r.commands.empty()) << text;
    ASSERT_EQ(r.replies.size(), 1u) << text;
    EXPECT_EQ(r.replies[0], "(error illegal_command_form)") << text;
  }
}

TEST(CommandParser, UnknownAndUnbalanced) {
  auto u = parse(ClientKind::kPlayer, "(fly 3)");
  ASSERT_EQ(u.replies.size(), 1u);
  EXPECT_EQ(u.replies[0], "(error unknown_command)");
  auto t = parse(ClientKind::kPlayer, "(start)");  // a trainer command from a player
  EXPECT_EQ(t.replies.at(0), "(error unknown_command)");
  for (const char* text : {"(dash 10", "dash 10)", ")(", "\"x", "", "   "}) {
    auto r = parse(ClientKind::kPlayer, text);
    EXPECT_TRUE(r.commands.empty()) << text;
    EXPECT_EQ(r.faults, 1) << text;
  }
  // a good command after a bad one still runs
  auto mixed = parse(ClientKind::kPlayer, "(dash x)(turn 5)");
  EXPECT_EQ(mixed.commands.size(), 1u);
  EXPECT_EQ(mixed.faults, 1);
}

TEST(CommandParser, MissingNulIsWarnedButExecuted) {
  auto r = parse(ClientKind::kPlayer, "(turn 5)", false);
  EXPECT_TRUE(r.missing_nul);
  ASSERT_EQ(r.replies.size(), 1u);
  EXPECT_EQ(r.replies[0], "(warning message_not_null_terminated)");
  EXPECT_EQ(r.commands.size(), 1u);
}

TEST(CommandParser, TrainerCommands) {
  auto r = parse(ClientKind::kTrainer,
                 "(eye on)(ear off)(start)(recover)(look)(team_names)(check_ball)(change_mode play_on)"
                 "(move (ball) 1 2)(move (ball) 1 2 0.5 0)(move (player Keepers 1) -5 3)"
                 "(move (player \"Takers\" 2) -5 3 90 0 0)(change_player_type Keepers 2 3)(say \"hi\")(done)");
  EXPECT_EQ(r.faults, 0) << (r.replies.empty() ? "" : r.replies[0]);
  ASSERT_EQ(r.commands.size(), 15u);
  EXPECT_TRUE(std::get<cmd::Eye>(r.commands[0]).on);
  EXPECT_EQ(std::get<cmd::ChangeMode>(r.commands[7]).mode, minisim::PlayMode::kPlayOn);
  EXPECT_DOUBLE_EQ(std::get<cmd::MoveBall>(r.commands[9]).vel->x, 0.5);
  auto& mp = std::get<cmd::MovePlayer>(r.commands[11]);
  EXPECT_EQ(mp.team, "Takers");
  EXPECT_EQ(mp.unum, 2);
  EXPECT_DOUBLE_EQ(*mp.body_deg, 90);
  auto bad = parse(ClientKind::kTrainer, "(change_mode flying)(move (ball) 1)(move (goal) 1 2)(eye maybe)(dash 10)");
  EXPECT_TRUE(bad.commands.empty());
  EXPECT_EQ(bad.faults, 5);
}

TEST(CommandParser, OnlineCoachCommands) {
  auto r = parse(ClientKind::kOnlineCoach, "(say (freeform \"go\"))(change_player_type 2 3)(eye off)(team_names)");
  EXPECT_EQ(r.faults, 0);
  ASSERT_EQ(r.commands.size(), 4u);
  EXPECT_EQ(std::get<cmd::CoachSay>(r.commands[0]).message, "go");
  EXPECT_EQ(parse(ClientKind::kOnlineCoach, "(start)").replies.at(0), "(error unknown_command)");
}

TEST(CommandParser, InitRequests) {
  CommandParser p;
  auto i = p.parse_init(ClientKind::kPlayer, std::string("(init Keepers (version 15))\0", 28));
  ASSERT_TRUE(i);
  EXPECT_EQ(i->team, "Keepers");
  EXPECT_EQ(i->version, 15);
  auto g = p.parse_init(ClientKind::kPlayer, "(init Takers (version 12.0) (goalie))");
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->goalie);
  EXPECT_EQ(g->version, 12);
  auto t = p.parse_init(ClientKind::kTrainer, "(init (version 15))");
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->team.empty());
  auto r = p.parse_init(ClientKind::kPlayer, "(reconnect Keepers 2)");
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->reconnect);
  EXPECT_EQ(r->unum, 2);
  for (const char* bad : {"(init)", "(init (version 15))", "(init Keepers (version x))", "(dash 10)",
                          "(init Keepers (colour red))", "(init Kee\"pers)", "(init ThisTeamNameIsTooLong)"})
    EXPECT_FALSE(p.parse_init(ClientKind::kPlayer, bad)) << bad;
}

}  // namespace

namespace {

TEST(CommandParser, EmptyNestedListsAreRefused) {
  // found by fuzz_minisim_commands: (move () ...) dereferenced the head of an empty list
  for (const char* text : {"(move () 1 2)", "(move (()) 1 2)", "(ear ())", "(clang ())", "(move ((ball)) 1 2)"}) {
    for (auto kind : {ClientKind::kPlayer, ClientKind::kTrainer, ClientKind::kOnlineCoach}) {
      auto r = parse(kind, text);
      EXPECT_TRUE(r.commands.empty()) << text;
      EXPECT_EQ(r.faults, 1) << text;
    }
  }
  EXPECT_EQ(parse(ClientKind::kPlayer, "(say ())").faults, 1);
}

}  // namespace
