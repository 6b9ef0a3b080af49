// Field-by-field checks of decoded server messages, taken from the real rcssserver 15.0.1 / 19.0.0 transcripts.
#include "rcss_client/protocol/decoder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rcss_client/protocol/landmarks.hpp"

namespace rcss::protocol {
namespace {

std::string line_of(const std::string& rel, int n) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/" + rel);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) {
  }
  return line;
}

template <typename T>
const T& decode_as(MessageDecoder& d, std::string_view text, Message& msg) {
  const auto err = d.decode(text, msg);
  EXPECT_FALSE(err.has_value()) << (err ? err->to_string() : "");
  EXPECT_TRUE(std::holds_alternative<T>(msg)) << "got " << message_name(msg);
  static const T empty{};
  return std::holds_alternative<T>(msg) ? std::get<T>(msg) : empty;
}

TEST(Decoder, SenseBodyV15) {
  MessageDecoder d;
  Message m;
  const auto& sb = decode_as<SenseBody>(
      d,
      "(sense_body 30 (view_mode high normal) (stamina 8000 1 130600) (speed 0 24) (head_angle 0) (kick 0) (dash 25) "
      "(turn 9) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) (target 0 0) "
      "(count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul  (charged 0) "
      "(card none)))",
      m);
  EXPECT_EQ(sb.time, 30);
  EXPECT_EQ(sb.view_quality, ViewQuality::kHigh);
  EXPECT_EQ(sb.view_width, ViewWidth::kNormal);
  EXPECT_DOUBLE_EQ(sb.stamina, 8000);
  EXPECT_DOUBLE_EQ(sb.effort, 1);
  ASSERT_TRUE(sb.stamina_capacity.has_value());
  EXPECT_DOUBLE_EQ(*sb.stamina_capacity, 130600);
  EXPECT_DOUBLE_EQ(sb.speed_amount, 0);
  EXPECT_DOUBLE_EQ(sb.speed_dir_deg, 24);
  EXPECT_EQ(sb.dash_count, 25);
  EXPECT_EQ(sb.turn_count, 9);
  EXPECT_EQ(sb.kick_count, 0);
  ASSERT_TRUE(sb.foul.has_value());
  EXPECT_EQ(sb.foul->charged, 0);
  EXPECT_EQ(sb.foul->card, "none");
  EXPECT_FALSE(sb.collided_ball || sb.collided_player || sb.collided_post);
  EXPECT_EQ(sb.focus.side, Side::kNeutral);
  EXPECT_FALSE(sb.change_focus_count.has_value());
  EXPECT_FALSE(sb.focus_point.has_value());
}

TEST(Decoder, SenseBodyV12HasNoCapacityNorFoul) {
  MessageDecoder d;
  Message m;
  const auto& sb = decode_as<SenseBody>(
      d,
      "(sense_body 30 (view_mode high normal) (stamina 8000 1) (speed 0 75) (head_angle 0) (kick 0) (dash 7) (turn 28) "
      "(say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
      "(focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none))",
      m);
  EXPECT_EQ(sb.time, 30);
  EXPECT_FALSE(sb.stamina_capacity.has_value());
  EXPECT_FALSE(sb.foul.has_value());
  EXPECT_DOUBLE_EQ(sb.speed_dir_deg, 75);
  EXPECT_EQ(sb.dash_count, 7);
  EXPECT_EQ(sb.turn_count, 28);
}

TEST(Decoder, SenseBodyV19FocusAndOddFields) {
  MessageDecoder d;
  Message m;
  const auto& sb = decode_as<SenseBody>(
      d,
      "(sense_body 7 (view_mode low wide) (stamina 7000.5 0.9 120000) (speed 0.31 -12) (head_angle 45) (kick 1) "
      "(dash 2) (turn 3) (say 4) (turn_neck 5) (catch 6) (move 7) (change_view 8) (change_focus 9) (arm (movable 2) "
      "(expires 3) (target 4.5 -30) (count 1)) (focus (target r 7) (count 2)) (tackle (expires 4) (count 5)) "
      "(collision (ball) (post)) (foul (charged 3) (card yellow)) (focus_point 12.5 -20) (future_field 1 2))",
      m);
  EXPECT_EQ(sb.view_quality, ViewQuality::kLow);
  EXPECT_EQ(sb.view_width, ViewWidth::kWide);
  EXPECT_DOUBLE_EQ(sb.head_angle_deg, 45);
  EXPECT_EQ(sb.say_count, 4);
  EXPECT_EQ(sb.change_view_count, 8);
  ASSERT_TRUE(sb.change_focus_count.has_value());
  EXPECT_EQ(*sb.change_focus_count, 9);
  EXPECT_EQ(sb.arm.movable, 2);
  EXPECT_DOUBLE_EQ(sb.arm.target_dir_deg, -30);
  EXPECT_EQ(sb.focus.side, Side::kRight);
  EXPECT_EQ(sb.focus.unum, 7);
  EXPECT_EQ(sb.tackle.count, 5);
  EXPECT_TRUE(sb.collided_ball);
  EXPECT_FALSE(sb.collided_player);
  EXPECT_TRUE(sb.collided_post);
  EXPECT_EQ(sb.foul->card, "yellow");
  ASSERT_TRUE(sb.focus_point.has_value());
  EXPECT_DOUBLE_EQ(sb.focus_point->dist, 12.5);
  EXPECT_DOUBLE_EQ(sb.focus_point->dir_deg, -20);
}

TEST(Decoder, SeeWithClosePlayersAndAllRoundVision) {
  MessageDecoder d;
  Message m;
  const auto& see = decode_as<See>(
      d,
      "(see 5 ((f c) 12.9 6 -0.258 0.1) ((f c t) 44.7 37) ((g r) 44.7 126) ((f b r 10) 29.4 -135 0 -0.3) "
      "((b) 22.2 5 -0.444 0) ((p \"keepers\" 2) 22.2 3 -0.444 0.2 170 160) ((p \"takers\" 1) 16.4 -25 -0 0.8 48 53) "
      "((p \"takers\") 40 10) ((p) 60.5 -2) ((P) 3 180) ((l t) 65.4 -42) ((p \"keepers\" 3 goalie) 5 6 0 0 1 2 30 k))",
      m);
  EXPECT_EQ(see.time, 5);
  ASSERT_EQ(see.landmarks.size(), 4u);
  EXPECT_EQ(see.landmarks[0].id, find_landmark("f c"));
  ASSERT_TRUE(see.landmarks[0].dist_chg.has_value());
  EXPECT_DOUBLE_EQ(*see.landmarks[0].dist_chg, -0.258);
  EXPECT_DOUBLE_EQ(*see.landmarks[0].dir_chg_deg, 0.1);
  EXPECT_DOUBLE_EQ(see.landmarks[1].dist, 44.7);
  EXPECT_DOUBLE_EQ(see.landmarks[1].dir_deg, 37);
  EXPECT_FALSE(see.landmarks[1].dist_chg.has_value());
  EXPECT_EQ(see.landmarks[2].id, kGoalRight);
  EXPECT_TRUE(see.landmarks[2].is_goal);
  EXPECT_EQ(landmark(*see.landmarks[3].id).name, "f b r 10");
  ASSERT_TRUE(see.ball.has_value());
  EXPECT_FALSE(see.ball->behind);
  EXPECT_DOUBLE_EQ(see.ball->dist, 22.2);
  EXPECT_DOUBLE_EQ(see.ball->dir_deg, 5);
  EXPECT_DOUBLE_EQ(*see.ball->dist_chg, -0.444);
  ASSERT_EQ(see.players.size(), 6u);
  const SeenPlayer& k2 = see.players[0];
  EXPECT_EQ(k2.team, "keepers");
  EXPECT_EQ(k2.unum, 2);
  EXPECT_FALSE(k2.goalie);
  EXPECT_DOUBLE_EQ(k2.dist, 22.2);
  EXPECT_DOUBLE_EQ(k2.dir_deg, 3);
  EXPECT_DOUBLE_EQ(*k2.dist_chg, -0.444);
  EXPECT_DOUBLE_EQ(*k2.dir_chg_deg, 0.2);
  EXPECT_DOUBLE_EQ(*k2.body_dir_deg, 170);
  EXPECT_DOUBLE_EQ(*k2.head_dir_deg, 160);
  EXPECT_FALSE(k2.point_dir_deg.has_value());
  EXPECT_FALSE(k2.kicking || k2.tackling);
  EXPECT_EQ(see.players[1].team, "takers");
  EXPECT_DOUBLE_EQ(*see.players[1].body_dir_deg, 48);
  EXPECT_EQ(see.players[2].team, "takers");
  EXPECT_EQ(see.players[2].unum, 0);
  EXPECT_FALSE(see.players[2].dist_chg.has_value());
  EXPECT_TRUE(see.players[3].team.empty());
  EXPECT_DOUBLE_EQ(see.players[3].dist, 60.5);
  EXPECT_TRUE(see.players[4].behind);
  EXPECT_DOUBLE_EQ(see.players[4].dir_deg, 180);
  const SeenPlayer& g = see.players[5];
  EXPECT_TRUE(g.goalie);
  EXPECT_TRUE(g.kicking);
  ASSERT_TRUE(g.point_dir_deg.has_value());
  EXPECT_DOUBLE_EQ(*g.point_dir_deg, 30);
  ASSERT_EQ(see.lines.size(), 1u);
  EXPECT_EQ(see.lines[0].which, SeenLine::Which::kTop);
  EXPECT_DOUBLE_EQ(see.lines[0].dist, 65.4);
}

TEST(Decoder, SeeBehindFormsAndLowQuality) {
  MessageDecoder d;
  Message m;
  const auto& see = decode_as<See>(
      d, "(see 9 ((F) 2.5 170) ((G) 1.2 -175) ((B) 0.5 179) ((f c) 10) ((l r) -30) ((p \"K\" 1) 3 4 12))", m);
  ASSERT_EQ(see.landmarks.size(), 3u);
  EXPECT_FALSE(see.landmarks[0].id.has_value());
  EXPECT_FALSE(see.landmarks[0].is_goal);
  EXPECT_TRUE(see.landmarks[1].is_goal);
  EXPECT_TRUE(see.landmarks[2].dir_only);
  EXPECT_DOUBLE_EQ(see.landmarks[2].dir_deg, 10);
  ASSERT_TRUE(see.ball.has_value());
  EXPECT_TRUE(see.ball->behind);
  EXPECT_TRUE(see.lines[0].dir_only);
  EXPECT_EQ(see.lines[0].which, SeenLine::Which::kRight);
  ASSERT_EQ(see.players.size(), 1u);
  EXPECT_DOUBLE_EQ(*see.players[0].point_dir_deg, 12);
}

TEST(Decoder, SeeGlobal) {
  MessageDecoder d;
  Message m;
  const auto& sg = decode_as<SeeGlobal>(
      d,
      "(see_global 100 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -6.00476 -5.92801 -0 -0) ((p \"Keepers\" 1) 7.44034 "
      "7.59153 0 0 90 0) ((p \"Takers\" 1) -5.98702 -6.3126 0.000501234 -0.00159859 -25 0) ((p \"Takers\" 2) 1 2 3 4 "
      "5 6 k))",
      m);
  EXPECT_EQ(sg.time, 100);
  ASSERT_TRUE(sg.ball.has_value());
  EXPECT_DOUBLE_EQ(sg.ball->pos.x, -6.00476);
  EXPECT_DOUBLE_EQ(sg.ball->pos.y, -5.92801);
  ASSERT_EQ(sg.players.size(), 3u);
  EXPECT_EQ(sg.players[0].team, "Keepers");
  EXPECT_EQ(sg.players[0].unum, 1);
  EXPECT_DOUBLE_EQ(sg.players[0].pos.x, 7.44034);
  EXPECT_DOUBLE_EQ(sg.players[0].body_deg, 90);
  EXPECT_DOUBLE_EQ(sg.players[1].vel.x, 0.000501234);
  EXPECT_DOUBLE_EQ(sg.players[1].vel.y, -0.00159859);
  EXPECT_DOUBLE_EQ(sg.players[1].body_deg, -25);
  EXPECT_TRUE(sg.players[2].kicking);
}

TEST(Decoder, HearForms) {
  MessageDecoder d;
  Message m;
  const auto& r = decode_as<Hear>(d, "(hear 13 referee training Keepaway 1)", m);
  EXPECT_EQ(r.time, 13);
  EXPECT_EQ(r.sender, HearSender::kReferee);
  EXPECT_EQ(r.message, "training Keepaway 1");

  const auto& t = decode_as<Hear>(d, "(hear referee 13 training Keepaway 1)", m);
  EXPECT_EQ(t.time, 13);
  EXPECT_EQ(t.sender, HearSender::kReferee);
  EXPECT_EQ(t.message, "training Keepaway 1");

  const auto& our = decode_as<Hear>(d, "(hear 29 56 our 1 \"hello\")", m);
  EXPECT_EQ(our.sender, HearSender::kTeammate);
  EXPECT_EQ(our.unum, 1);
  EXPECT_DOUBLE_EQ(*our.dir_deg, 56);
  EXPECT_EQ(our.message, "hello");

  const auto& opp = decode_as<Hear>(d, "(hear 2 113 opp \"1EHAA10Fs\")", m);
  EXPECT_EQ(opp.sender, HearSender::kOpponent);
  EXPECT_EQ(opp.unum, 0);
  EXPECT_DOUBLE_EQ(*opp.dir_deg, 113);
  EXPECT_EQ(opp.message, "1EHAA10Fs");

  const auto& self = decode_as<Hear>(d, "(hear 2 self \"0y0\")", m);
  EXPECT_EQ(self.sender, HearSender::kSelf);
  EXPECT_FALSE(self.dir_deg.has_value());
  EXPECT_EQ(self.message, "0y0");

  const auto& coach = decode_as<Hear>(d, "(hear 50 online_coach_left (info (true) \"x\"))", m);
  EXPECT_EQ(coach.sender, HearSender::kOnlineCoachLeft);
  EXPECT_EQ(coach.message, "(info (true) \"x\")");

  const auto& trainer = decode_as<Hear>(d, "(hear 51 coach \"go\")", m);
  EXPECT_EQ(trainer.sender, HearSender::kCoach);
  EXPECT_EQ(trainer.message, "go");

  const auto& heard = decode_as<Hear>(d, "(hear 0 (p \"Keepers\" 1) \"hello\")", m);
  EXPECT_EQ(heard.sender, HearSender::kPlayer);
  EXPECT_EQ(heard.team, "Keepers");
  EXPECT_EQ(heard.unum, 1);
  EXPECT_EQ(heard.message, "hello");
}

TEST(Decoder, ServerParamV15Has188KeysAndDefaults) {
  MessageDecoder d;
  Message m;
  const std::string line = line_of("rcssserver15/v15_player.txt", 2);
  const auto& sp = decode_as<ServerParamMsg>(d, line, m);
  EXPECT_EQ(sp.key_count, 188);
  EXPECT_TRUE(sp.params.unknown.empty()) << sp.params.unknown.begin()->first;
  EXPECT_DOUBLE_EQ(sp.params.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(sp.params.back_dash_rate, 0.6);
  EXPECT_DOUBLE_EQ(sp.params.dash_angle_step, 45);
  EXPECT_DOUBLE_EQ(sp.params.visible_angle, 90);
  EXPECT_TRUE(sp.params.keepaway);
  EXPECT_TRUE(sp.params.synch_mode);
}

TEST(Decoder, ServerParamV19KeepsUnknownKeys) {
  MessageDecoder d;
  Message m;
  const auto& sp = decode_as<ServerParamMsg>(d, line_of("rcssserver19/v19_player.txt", 2), m);
  EXPECT_EQ(sp.key_count, 200);
  EXPECT_FALSE(sp.params.unknown.empty());
  EXPECT_DOUBLE_EQ(sp.params.back_dash_rate, 0.7);
  EXPECT_DOUBLE_EQ(sp.params.min_dash_power, 0);
}

TEST(Decoder, PlayerParamAndPlayerType17) {
  MessageDecoder d;
  Message m;
  const auto& pp = decode_as<PlayerParamMsg>(d, line_of("rcssserver15/v15_player.txt", 3), m);
  EXPECT_EQ(pp.key_count, 29);
  EXPECT_EQ(pp.params.player_types, 18);
  const auto& pt = decode_as<PlayerTypeMsg>(d, line_of("rcssserver15/v15_player.txt", 21), m);
  EXPECT_EQ(pt.type.id, 17);
  EXPECT_DOUBLE_EQ(pt.type.stamina_inc_max, 43.6011);
  EXPECT_DOUBLE_EQ(pt.type.player_decay, 0.390862);
  EXPECT_DOUBLE_EQ(pt.type.inertia_moment, 4.77156);
  EXPECT_DOUBLE_EQ(pt.type.dash_power_rate, 0.00623315);
  EXPECT_DOUBLE_EQ(pt.type.kickable_margin, 0.790743);
  EXPECT_DOUBLE_EQ(pt.type.kick_rand, 0.190743);
  EXPECT_DOUBLE_EQ(pt.type.extra_stamina, 65.7186);
  EXPECT_DOUBLE_EQ(pt.type.effort_max, 0.937125);
  EXPECT_DOUBLE_EQ(pt.type.catchable_area_l_stretch, 1.11439);
  EXPECT_TRUE(pt.type.unknown.empty());
}

TEST(Decoder, ShortReplies) {
  MessageDecoder d;
  Message m;
  const auto& init = decode_as<InitReply>(d, "(init l 1 before_kick_off)", m);
  EXPECT_EQ(init.side, Side::kLeft);
  EXPECT_EQ(init.unum, 1);
  EXPECT_EQ(init.play_mode, "before_kick_off");
  EXPECT_FALSE(init.reconnect);
  const auto& rec = decode_as<InitReply>(d, "(reconnect r 3 play_on)", m);
  EXPECT_TRUE(rec.reconnect);
  EXPECT_EQ(rec.side, Side::kRight);
  EXPECT_EQ(decode_as<CoachInitOk>(d, "(init ok)", m).side, Side::kNeutral);
  EXPECT_EQ(decode_as<CoachInitOk>(d, "(init l ok)", m).side, Side::kLeft);
  decode_as<Think>(d, "(think)", m);
  const auto& ok = decode_as<Ok>(d, "(ok eye on)", m);
  EXPECT_EQ(ok.what, "eye");
  EXPECT_EQ(ok.rest, "on");
  EXPECT_EQ(decode_as<Ok>(d, "(ok synch_see)", m).rest, "");
  EXPECT_EQ(decode_as<Error>(d, "(error illegal_command_form)", m).what, "illegal_command_form");
  EXPECT_EQ(decode_as<Warning>(d, "(warning message_not_null_terminated)", m).what, "message_not_null_terminated");
  const auto& cpt = decode_as<ChangePlayerType>(d, "(change_player_type 3 5)", m);
  EXPECT_EQ(cpt.unum, 3);
  EXPECT_EQ(cpt.type, 5);
  EXPECT_FALSE(decode_as<ChangePlayerType>(d, "(change_player_type 4)", m).type.has_value());
  const auto& score = decode_as<Score>(d, "(score 3000 2 1)", m);
  EXPECT_EQ(score.time, 3000);
  EXPECT_EQ(score.ours, 2);
  EXPECT_EQ(score.theirs, 1);
}

TEST(Decoder, TrailingNulAndWhitespaceAreIgnored) {
  MessageDecoder d;
  Message m;
  const std::string with_nul("(think)\0garbage", 15);
  EXPECT_FALSE(d.decode(with_nul, m).has_value());
  EXPECT_TRUE(std::holds_alternative<Think>(m));
  EXPECT_FALSE(d.decode("  (think)\n", m).has_value());
}

TEST(Decoder, ReusesSeeBuffersAcrossMessageKinds) {
  MessageDecoder d;
  Message m;
  const std::string see = "(see 1 ((f c) 1 2) ((f c t) 3 4) ((b) 1 2 0 0) ((p \"A\" 1) 2 3 0 0 1 2))";
  ASSERT_FALSE(d.decode(see, m).has_value());
  const auto* landmarks_before = std::get<See>(m).landmarks.data();
  ASSERT_FALSE(d.decode("(think)", m).has_value());
  ASSERT_FALSE(d.decode(see, m).has_value());
  EXPECT_EQ(std::get<See>(m).landmarks.data(), landmarks_before);  // the same buffer came back
  EXPECT_EQ(std::get<See>(m).landmarks.size(), 2u);
  EXPECT_EQ(std::get<See>(m).players.size(), 1u);
}

}  // namespace
}  // namespace rcss::protocol
