// Keeper skills on constructed world states: hold_ball puts the ball 45 degrees off the line away from the closest
// taker, to the side the taker is not heading for (the classic players' hold); self_intercept_point counts the
// cycles a player needs to accelerate.
#include <gtest/gtest.h>

#include "keepaway_agent/body_skills.hpp"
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

}  // namespace
}  // namespace keepaway
