// Localisation and world-model updates on constructed sees with known answers, and on a real see line.
#include <gtest/gtest.h>

#include <cmath>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/world/localisation.hpp"
#include "rcss_client/world/world_model.hpp"
#include "tests/rcss_client/world/world_test_support.hpp"

namespace rcss::client {
namespace {

using protocol::normalize_deg;
using protocol::See;
using protocol::SeenLine;
using protocol::Vec2;

/// The landmarks around `pos` (see world_test_support.hpp).
See make_see(Vec2 pos, double head_deg, double range = 60.0) { return test::landmarks_seen_from(pos, head_deg, range); }

TEST(ClientLocalisation, LineGivesTheHeadDirection) {
  // Facing the bottom line (y = +34) squarely reads as a 90-degree line: head = +90.
  SeenLine l;
  l.which = SeenLine::Which::kBottom;
  l.dir_deg = -90.0;
  EXPECT_NEAR(head_from_line(l), 90.0, 1e-9);
  // Turned 30 degrees to the left of that (head 60), the line appears at -60.
  l.dir_deg = -60.0;
  EXPECT_NEAR(head_from_line(l), 60.0, 1e-9);
  // The right line (x = 52.5) read at 70: its normal (0 deg) lies 20 degrees to the left of the view, head 20.
  l.which = SeenLine::Which::kRight;
  l.dir_deg = 70.0;
  EXPECT_NEAR(head_from_line(l), 20.0, 1e-9);
}

TEST(ClientLocalisation, FlagsGiveThePositionWithinCentimetres) {
  const Vec2 truth{7.3, -4.1};
  const double head = 37.0;
  const See see = make_see(truth, head);
  const auto loc = localise(see, head + 0.8);  // a slightly wrong hint: the flags correct it
  ASSERT_TRUE(loc);
  EXPECT_FALSE(loc->head_from_line);
  EXPECT_GE(loc->landmarks_used, 20);
  EXPECT_LT(loc->pos.dist(truth), 0.1);
  EXPECT_LT(protocol::angle_diff_deg(loc->head_deg, head), 0.3);
}

TEST(ClientLocalisation, NoLandmarksNoAnswer) {
  See see;
  EXPECT_FALSE(localise(see, 0.0));
  protocol::SeenLandmark behind;  // (F): no identity
  behind.dist = 1.0;
  see.landmarks.push_back(behind);
  EXPECT_FALSE(localise(see, 0.0));
}

TEST(ClientLocalisation, RealSeeMatchesTheTrainer) {
  // Keeper 1's see of cycle 10 in the v15 ground-truth game; the trainer's see_global 10 puts it at
  // (5.52761, 4.28433) with body -133 and neck 0 (gt_v15_keeper1.txt, gt_v15_trainer.txt).
  protocol::MessageDecoder dec;
  protocol::Message msg;
  const std::string line =
      "(see 10 ((f c) 7 -9 -0.42 -0.4) ((f c t) 38.9 35) ((f l t) 69.4 -13) ((g l) 58 -42) ((f g l t) 59.1 -36) "
      "((f p l c) 41.7 -41) ((f p l t) 48.4 -16) ((f t 0) 43.8 36) ((f t l 10) 46.1 24) ((f t l 20) 50.4 13) "
      "((f t l 30) 56.3 4) ((f t l 40) 62.8 -3) ((f t l 50) 70.1 -9) ((f l 0) 63.4 -43) ((f l t 10) 64.7 -34) "
      "((f l t 20) 67.4 -26) ((f l t 30) 71.5 -18) ((b) 14.9 -5 -0.298 -0.1) ((p \"Keepers\" 2) 14.9 -6 -0.298 -0.1 -8 "
      "-8) "
      "((l t) 52.5 -47))";
  ASSERT_FALSE(dec.decode(line, msg));
  const auto loc = localise(std::get<See>(msg), std::nullopt);
  ASSERT_TRUE(loc);
  EXPECT_TRUE(loc->head_from_line);
  EXPECT_EQ(loc->landmarks_used, 17);
  EXPECT_LT(loc->pos.dist({5.52761, 4.28433}), 0.25);
  EXPECT_LT(protocol::angle_diff_deg(loc->head_deg, -133.0), 1.0);
  // Flipping the line's reading (a broken head estimate) would put the player metres away.
  protocol::See flipped = std::get<See>(msg);
  flipped.lines.front().dir_deg = 47.0;
  const auto bad = localise(flipped, std::nullopt);
  ASSERT_TRUE(bad);
  EXPECT_GT(std::fabs(protocol::normalize_deg(bad->head_deg + 133.0)), 5.0);
}

TEST(ClientWorldModel, TracksBallAndPlayersFromASee) {
  WorldModel wm = test::keeper_model();
  protocol::SenseBody sb;
  wm.on_sense_body(sb);
  const Vec2 me{-5.0, 3.0};
  See see = make_see(me, 0.0);
  protocol::SeenBall ball;
  ball.dist = 5.0;
  ball.dir_deg = 90.0;  // straight "down" (y+) in the field frame
  ball.dist_chg = -0.5;
  ball.dir_chg_deg = 0.0;
  see.ball = ball;
  protocol::SeenPlayer mate;
  mate.team = "Keepers";
  mate.unum = 2;
  mate.dist = 10.0;
  mate.dir_deg = 0.0;
  mate.body_dir_deg = 180.0;
  mate.head_dir_deg = 180.0;
  see.players.push_back(mate);
  protocol::SeenPlayer opp;
  opp.team = "Takers";
  opp.unum = 1;
  opp.dist = 3.0;
  opp.dir_deg = -90.0;
  see.players.push_back(opp);
  wm.on_see(see);
  EXPECT_LT(wm.self().pos.dist(me), 0.1);
  EXPECT_LT(wm.ball().pos.dist({-5.0, 8.0}), 0.15);
  EXPECT_NEAR(wm.ball().vel.y, -0.5, 0.02);  // approaching: distance shrinks
  EXPECT_LT(wm.teammate(2).pos.dist({5.0, 3.0}), 0.15);
  EXPECT_NEAR(std::fabs(wm.teammate(2).body_deg), 180.0, 1.0);
  EXPECT_LT(wm.opponent(1).pos.dist({-5.0, 0.0}), 0.15);
  EXPECT_EQ(wm.opponent_team_name(), "Takers");
  EXPECT_EQ(wm.teammates().size(), 1u);
  EXPECT_EQ(wm.opponents().size(), 1u);

  // An anonymous sighting near the tracked opponent updates it rather than creating a new one.
  See later = make_see(me, 0.0);
  protocol::SeenPlayer far;
  far.dist = 3.5;
  far.dir_deg = -90.0;
  later.players.push_back(far);
  wm.on_sense_body(sb);
  wm.on_see(later);
  EXPECT_LT(wm.opponent(1).pos.dist({-5.0, -0.5}), 0.2);
  EXPECT_TRUE(wm.anonymous_players().empty());

  // Unseen, confidence decays and the ball rolls on.
  const double conf = wm.ball().pos_conf;
  const Vec2 ball_pos = wm.ball().pos;
  wm.on_sense_body(sb);
  EXPECT_LT(wm.ball().pos_conf, conf);
  EXPECT_NE(wm.ball().pos, ball_pos);
}

TEST(ClientWorldModel, PredictsOwnDashAndTurn) {
  WorldModel wm = test::keeper_model();
  protocol::SenseBody sb;
  wm.on_sense_body(sb);
  SelfState s = wm.self();
  s.pos = {0.0, 0.0};
  s.body_deg = 0.0;
  wm.set_self(s);
  wm.on_turn(90.0);  // at rest: the full 90 degrees
  sb.turn_count = 1;
  wm.on_sense_body(sb);
  EXPECT_NEAR(wm.self().body_deg, 90.0, 1e-9);
  wm.on_dash(100.0);
  sb.dash_count = 1;
  sb.speed_amount = 0.24;  // 100 * 0.006 * 0.4 decay, relative to the head (90 deg)
  sb.speed_dir_deg = 0.0;
  wm.on_sense_body(sb);
  EXPECT_NEAR(wm.self().pos.y, 0.6, 1e-6);
  EXPECT_NEAR(wm.self().vel.y, 0.24, 1e-6);
  // A dropped command (counter unchanged) is not predicted.
  wm.on_turn(-90.0);
  sb.speed_amount = 0.096;
  wm.on_sense_body(sb);
  EXPECT_NEAR(wm.self().body_deg, 90.0, 1e-9);
}

TEST(ClientWorldModel, KeepawayResetMovesTheBallToItsStart) {
  WorldModel wm("Keepers");
  protocol::ServerParams sp;
  sp.keepaway = true;
  wm.on_server_params(sp);
  protocol::SenseBody sb;
  wm.on_sense_body(sb);
  BallState b;
  b.pos = {3.0, 3.0};
  b.vel = {1.0, 0.0};
  b.pos_conf = 1.0;
  b.last_seen_time = 0;
  wm.set_ball(b);
  protocol::Hear h;
  h.sender = protocol::HearSender::kReferee;
  h.message = "training Keepaway 1";
  wm.on_hear(h);
  sb.time = 1;
  wm.on_sense_body(sb);
  EXPECT_TRUE(wm.reset_this_cycle());
  EXPECT_EQ(wm.episode_resets(), 1);
  EXPECT_EQ(wm.ball().pos, (Vec2{-6.0, -6.0}));
  EXPECT_EQ(wm.ball().vel, (Vec2{0.0, 0.0}));
  EXPECT_EQ(wm.self().pos_conf, 0.0);
  h.message = "play_on";
  wm.on_hear(h);
  EXPECT_EQ(wm.play_mode(), "play_on");
}

TEST(ClientWorldModel, BallPredictionUsesDecay) {
  WorldModel wm;
  BallState b;
  b.pos = {0.0, 0.0};
  b.vel = {1.0, 0.0};
  b.last_seen_time = 0;
  b.pos_conf = 1.0;
  wm.set_ball(b);
  EXPECT_NEAR(wm.ball_pos_after(1).x, 1.0, 1e-12);
  EXPECT_NEAR(wm.ball_pos_after(2).x, 1.94, 1e-12);
  EXPECT_NEAR(wm.ball_vel_after(2).x, 0.94 * 0.94, 1e-12);
  EXPECT_NEAR(wm.kickable_distance(), 1.085, 1e-12);
}

}  // namespace
}  // namespace rcss::client
