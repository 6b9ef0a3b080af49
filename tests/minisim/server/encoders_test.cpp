// Tests of the encoders: sense_body per version and see / hear / see_global forms, against transcript lines.
#include "minisim/server/encoders.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

using namespace minisim;
using minisim::server::encode_see;
using minisim::server::encode_sense_body;

std::string line_at(const std::string& file, int n) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/" + file);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) {
  }
  return line;
}

BodySensation first_body() {
  BodySensation b;
  b.stamina = 8000;
  b.effort = 1;
  b.capacity = 130600;
  return b;
}

TEST(Encoders, SenseBodyPerVersion) {
  std::string out;
  encode_sense_body(first_body(), 15, out);
  EXPECT_EQ(out, line_at("rcssserver15/v15_player.txt", 22));
  out.clear();
  encode_sense_body(first_body(), 12, out);
  EXPECT_EQ(out, line_at("rcssserver15/v12_player.txt", 22));
  out.clear();
  encode_sense_body(first_body(), 19, out);
  EXPECT_EQ(out, line_at("rcssserver19/v19_player.txt", 23));
}

TEST(Encoders, SenseBodyCountersAndFocus) {
  BodySensation b = first_body();
  b.time = 127;
  b.stamina = 7945;
  b.capacity = 130555;
  b.speed_amount = 0.24;
  b.speed_dir_deg = -2;
  b.kick_count = 1;
  b.focus.side = Side::kRight;
  b.focus.unum = 2;
  b.collided_ball = true;
  std::string out;
  encode_sense_body(b, 15, out);
  EXPECT_NE(out.find("(sense_body 127 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 -2)"),
            std::string::npos);
  EXPECT_NE(out.find("(kick 1)"), std::string::npos);
  EXPECT_NE(out.find("(focus (target r 2) (count 0))"), std::string::npos);
  EXPECT_NE(out.find("(collision (ball))"), std::string::npos);
}

TEST(Encoders, SeeObjectForms) {
  VisualSensation s;
  s.time = 202;
  VisualLandmark c;
  c.id = *rcss::protocol::find_landmark("f c");
  c.dist = 11.1;
  c.dir_deg = 41;
  c.dist_chg = 0;
  c.dir_chg_deg = 0;
  s.landmarks.push_back(c);
  VisualLandmark behind;
  behind.id = *rcss::protocol::find_landmark("f r t");
  behind.behind = true;
  behind.dist = 0.6;
  behind.dir_deg = 139;
  s.landmarks.push_back(behind);
  s.ball = VisualBall{false, 2.7, 39, 0.0, 0.0};
  VisualPlayer p;
  p.team = "Keepers";
  p.unum = 2;
  p.dist = 16.4;
  p.dir_deg = -9;
  p.dist_chg = -0.328;
  p.dir_chg_deg = 0.5;
  p.body_dir_deg = 135;
  p.head_dir_deg = 135;
  s.players.push_back(p);
  VisualPlayer far;
  far.team = "Takers";
  far.dist = 40.4;
  far.dir_deg = -0.0;
  s.players.push_back(far);
  VisualPlayer anon;
  anon.dist = 60;
  anon.dir_deg = 3;
  anon.kicking = true;
  s.players.push_back(anon);
  VisualPlayer back;
  back.behind = true;
  back.dist = 3;
  back.dir_deg = 180;
  s.players.push_back(back);
  s.lines.push_back(VisualLine{1, 60.3, 87});
  std::string out;
  encode_see(s, 15, out);
  EXPECT_EQ(
      out,
      "(see 202 ((f c) 11.1 41 0 0) ((F) 0.6 139) ((b) 2.7 39 0 0) ((p \"Keepers\" 2) 16.4 -9 -0.328 0.5 135 135) "
      "((p \"Takers\") 40.4 -0) ((p) 60 3 k) ((P) 3 180) ((l r) 60.3 87))");
  out.clear();
  encode_see(s, 12, out);
  EXPECT_EQ(out.find(" k)"), std::string::npos);  // v12 has no kick mark
}

TEST(Encoders, HearForms) {
  std::string out;
  AuralSensation a;
  a.time = 126;
  a.message = "training Keepaway 1";
  server::encode_player_hear(a, out);
  EXPECT_EQ(out, "(hear 126 referee training Keepaway 1)");
  out.clear();
  a.sender = AuralSensation::Sender::kTeammate;
  a.dir_deg = -41;
  a.unum = 3;
  a.message = "1wuAA10Fs";
  server::encode_player_hear(a, out);
  EXPECT_EQ(out, "(hear 126 -41 our 3 \"1wuAA10Fs\")");
  out.clear();
  a.sender = AuralSensation::Sender::kOpponent;
  server::encode_player_hear(a, out);
  EXPECT_EQ(out, "(hear 126 -41 opp \"1wuAA10Fs\")");
  out.clear();
  a.sender = AuralSensation::Sender::kSelf;
  server::encode_player_hear(a, out);
  EXPECT_EQ(out, "(hear 126 self \"1wuAA10Fs\")");
  out.clear();
  server::encode_trainer_referee_hear(13, "training Keepaway 1", out);
  EXPECT_EQ(out, "(hear referee 13 training Keepaway 1)");
  out.clear();
  server::encode_coach_hear_say(0, "Keepers", 1, "hello", out);
  EXPECT_EQ(out, "(hear 0 (p \"Keepers\" 1) \"hello\")");
}

TEST(Encoders, SeeGlobalAsTheTranscript) {
  GlobalSensation g;
  g.time = 1;
  g.ball_pos = {-6, -6};
  auto add = [&](std::string_view team, int unum, double x, double y, double body) {
    GlobalSensation::Player p;
    p.team = team;
    p.unum = unum;
    p.pos = {x, y};
    p.body_deg = body;
    g.players.push_back(p);
  };
  add("Keepers", 1, 9.83195, -7.82718, 0);
  add("Keepers", 2, 9.78983, 7.17634, 0);
  add("Keepers", 3, -8.33929, -8.37221, 0);
  add("Takers", 1, -9.83362, 7.14016, 94);
  add("Takers", 2, -8.97237, 8.32277, 100);
  std::string out;
  server::encode_see_global(g, 15, out);
  EXPECT_EQ(out, line_at("rcssserver15/v15_trainer.txt", 26));
}

}  // namespace
