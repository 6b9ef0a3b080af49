// Keeper and taker skills on constructed world states: hold_ball puts the ball 45 degrees off the line away from the
// closest taker, to the side the taker is not heading for (the classic players' hold); self_intercept_point counts
// the cycles a player needs to accelerate; charge_at and intercept_close; a taker's first command after a reset.
#include <gtest/gtest.h>

#include "keepaway_agent/body_skills.hpp"
#include "keepaway_agent/taker.hpp"
#include "rcss_client/world/physics.hpp"

namespace keepaway {
namespace {

using rcss::client::BallState;
using rcss::client::PlayerState;
using rcss::client::SelfState;

/// A keeper at the origin facing `body_deg` with a resting ball 0.7 m ahead-right and a taker 2 m to its left (-x).
WorldModel holding(double body_deg, std::optional<double> taker_body_deg) {
  WorldModel wm("keepers");
  rcss::protocol::InitReply init;
  init.side = rcss::protocol::Side::kLeft;
  init.unum = 1;
  wm.on_init(init);
  SelfState s = wm.self();
  s.pos = {0.0, 0.0};
  s.body_deg = body_deg;
  wm.set_self(s);
  BallState b;
  b.pos = {0.7, 0.0};
  b.pos_conf = 1.0;
  b.last_seen_time = 0;
  wm.set_ball(b);
  PlayerState t;
  t.side = rcss::protocol::Side::kRight;
  t.unum = 1;
  t.pos = {-2.0, 0.0};
  t.conf = 1.0;
  t.body_known = taker_body_deg.has_value();
  t.body_deg = taker_body_deg.value_or(0.0);
  wm.set_player(t);
  return wm;
}

/// Where the ball is one step after the command (no noise), m.
Vec2 ball_after(const WorldModel& wm, const BodyCommand& c) {
  EXPECT_EQ(c.kind, BodyCommand::Kind::kKick);
  const Vec2 a = rcss::client::physics::kick_accel(wm.server_params(), wm.self_type(), wm.self().pos, wm.self().body_deg,
                                                   wm.ball().pos, c.power, c.dir_deg);
  return wm.ball().pos + a;
}

TEST(KeepawayHoldBall, BallGoesToTheSideTheTakerIsNotHeadingFor) {
  const std::vector<Vec2> takers{{-2.0, 0.0}};
  // Away from the taker is +x (0 deg). A taker heading toward +y (90 deg) gets the ball put at -45 deg (y < 0).
  {
    const WorldModel wm = holding(0.0, 90.0);
    const Vec2 b = ball_after(wm, hold_ball(wm, takers));
    EXPECT_NEAR(b.dist({0.0, 0.0}), 0.875, 0.05);
    EXPECT_LT(b.y, -0.5);
  }
  // Heading toward -y: the ball goes to +45 deg.
  {
    const WorldModel wm = holding(0.0, -90.0);
    const Vec2 b = ball_after(wm, hold_ball(wm, takers));
    EXPECT_GT(b.y, 0.5);
  }
  // Body unseen: the side the own body faces (body at +30 deg -> +45 deg).
  {
    const WorldModel wm = holding(30.0, std::nullopt);
    const Vec2 b = ball_after(wm, hold_ball(wm, takers));
    EXPECT_GT(b.y, 0.5);
  }
}

TEST(KeepawayHoldBall, TakerFurtherThanFiveMetresFromTheBallIsIgnored) {
  const WorldModel wm = holding(0.0, 90.0);
  const std::vector<Vec2> far{{-4.5, 0.0}};  // 4.5 m from the keeper but 5.2 m from the ball
  const BodyCommand c = hold_ball(wm, far);
  // No taker counts: the ball stays ahead of the body (kept where it is or put straight ahead).
  ASSERT_EQ(c.kind, BodyCommand::Kind::kKick);
  EXPECT_NEAR(ball_after(wm, c).y, 0.0, 0.05);
}

TEST(KeepawaySelfIntercept, CountsTheCyclesSpentAccelerating) {
  // At rest facing a resting ball 2.5 m ahead: 1.52 m to cover beyond the reach; full dashes from rest cover
  // 0.6, 1.44, 2.38 m (accelerate 0.6, move, decay 0.4), so three cycles, not the two a 1 m/cycle run would give.
  WorldModel wm = holding(0.0, std::nullopt);
  BallState b = wm.ball();
  b.pos = {2.5, 0.0};
  wm.set_ball(b);
  int cycles = -1;
  const Vec2 p = self_intercept_point(wm, &cycles);
  EXPECT_EQ(cycles, 3);
  EXPECT_LT(p.dist({2.5, 0.0}), 1e-9);
}

/// Where self is one step after a dash of `power` along the body (no noise), m.
Vec2 self_after_dash(const WorldModel& wm, double power) {
  Vec2 pos = wm.self().pos, vel = wm.self().vel;
  rcss::client::physics::step_object(
      pos, vel, rcss::client::physics::dash_accel(wm.server_params(), wm.self_type(), power, 0.0, wm.self().body_deg, 1.0),
      wm.server_params().player_accel_max, wm.self_type().player_speed_max, wm.self_type().player_decay);
  return pos;
}

TEST(KeepawayChargeAt, DashesWhileTheTargetIsInTheLaneAndTurnsOtherwise) {
  const WorldModel wm = holding(0.0, std::nullopt);
  // 3 m ahead, 0.4 m off the body line (inside half the kickable distance): a full dash, no turn.
  const BodyCommand run = charge_at(wm, {3.0, 0.4});
  ASSERT_EQ(run.kind, BodyCommand::Kind::kDash);
  EXPECT_DOUBLE_EQ(run.power, 100.0);
  // 3 m ahead but 1.5 m to the side: turn toward it (26.6 deg at rest).
  const BodyCommand turn = charge_at(wm, {3.0, 1.5});
  ASSERT_EQ(turn.kind, BodyCommand::Kind::kTurn);
  EXPECT_NEAR(turn.dir_deg, 26.57, 0.05);
  // Behind: turn, never a backward dash.
  EXPECT_EQ(charge_at(wm, {-3.0, 0.0}).kind, BodyCommand::Kind::kTurn);
}

TEST(KeepawayInterceptClose, OneDashPutsANearBallInReachAndAFarOneIsLeftToTheInterceptor) {
  WorldModel wm = holding(0.0, std::nullopt);
  BallState b = wm.ball();
  b.pos = {1.6, 0.1};  // just out of reach ahead
  wm.set_ball(b);
  const BodyCommand c = intercept_close(wm);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kDash);
  const double d = self_after_dash(wm, c.power).dist(b.pos);
  EXPECT_LT(d, 0.95 * wm.kickable_distance());
  EXPECT_GT(d, wm.self_type().player_size + wm.server_params().ball_size);  // stops in front, not on the ball
  b.pos = {4.0, 0.0};  // two dashes away: not a close interception
  wm.set_ball(b);
  EXPECT_EQ(intercept_close(wm).kind, BodyCommand::Kind::kNone);
}

TEST(KeepawayTaker, AfterAResetWithoutASeeFacesTheBallFromTheTakersCorner) {
  WorldModel wm("takers");
  rcss::protocol::InitReply init;
  init.side = rcss::protocol::Side::kRight;
  init.unum = 1;
  wm.on_init(init);
  rcss::protocol::ServerParams sp;
  sp.keepaway = true;
  wm.on_server_params(sp);
  rcss::protocol::SenseBody sb;
  sb.time = 10;
  wm.on_sense_body(sb);
  SelfState s = wm.self();
  s.pos = {5.0, 5.0};  // where the last episode left him
  s.body_deg = 30.0;
  s.pos_conf = 1.0;
  wm.set_self(s);
  BallState b;
  b.pos = {3.0, 4.0};
  b.pos_conf = 1.0;
  b.last_seen_time = 10;
  wm.set_ball(b);
  rcss::protocol::Hear reset;
  reset.message = "training Keepaway 1";
  wm.on_hear(reset);
  sb.time = 11;
  wm.on_sense_body(sb);
  ASSERT_TRUE(wm.reset_this_cycle());
  const CycleCommands c = Taker().act(wm);
  // From the corner estimate (-8.5, 8.5) the ball at (-6, -6) lies at -80.2 deg: turn by that minus the body.
  ASSERT_EQ(c.body.kind, BodyCommand::Kind::kTurn);
  EXPECT_NEAR(c.body.dir_deg, -80.22 - 30.0, 0.05);
}

}  // namespace
}  // namespace keepaway
