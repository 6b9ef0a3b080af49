// Skill numbers: the kick power model, kick_to_point, hold_ball's side rules, turn_to_point with inertia, go_to_point
// (arriving, backing up), the interception counts, intercept, intercept_close, charge_at, neck_toward, commands.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "rcss_client/skills/skills.hpp"
#include "rcss_client/world/physics.hpp"

namespace rcss::client {
namespace {

using protocol::Vec2;
using skills::BodyCommand;

WorldModel make_world(Vec2 me, double body_deg, Vec2 ball, Vec2 ball_vel = {}) {
  WorldModel wm("Keepers");
  protocol::InitReply init;
  init.side = protocol::Side::kLeft;
  init.unum = 1;
  wm.on_init(init);
  SelfState s = wm.self();
  s.pos = me;
  s.body_deg = body_deg;
  s.pos_conf = 1.0;
  wm.set_self(s);
  BallState b;
  b.pos = ball;
  b.vel = ball_vel;
  b.pos_conf = 1.0;
  b.last_seen_time = 0;
  wm.set_ball(b);
  return wm;
}

/// Applies a body command with rcssserver's rules (no noise) and steps self and the ball one cycle.
void apply(WorldModel& wm, const BodyCommand& c) {
  const auto& sp = wm.server_params();
  const auto& t = wm.self_type();
  SelfState s = wm.self();
  BallState b = wm.ball();
  Vec2 self_accel, ball_accel;
  if (c.kind == BodyCommand::Kind::kKick) {
    ball_accel = physics::kick_accel(sp, t, s.pos, s.body_deg, b.pos, c.power, c.dir_deg);
  } else if (c.kind == BodyCommand::Kind::kTurn) {
    s.body_deg = protocol::normalize_deg(s.body_deg + physics::turn_actual_deg(sp, t, c.dir_deg, s.vel.norm()));
  } else if (c.kind == BodyCommand::Kind::kDash) {
    self_accel = physics::dash_accel(sp, t, c.power, 0.0, s.body_deg, s.effort);
  }
  physics::step_object(b.pos, b.vel, ball_accel, sp.ball_accel_max, sp.ball_speed_max, sp.ball_decay);
  physics::step_object(s.pos, s.vel, self_accel, sp.player_accel_max, t.player_speed_max, t.player_decay);
  wm.set_ball(b);
  wm.set_self(s);
}

TEST(ClientKickPower, PenaltiesFollowRcssserver) {
  const protocol::ServerParams sp;
  const protocol::PlayerType t;
  const double touching = t.player_size + sp.ball_size;
  EXPECT_NEAR(physics::kick_power_factor(sp, t, touching, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(physics::kick_power_factor(sp, t, touching, 180.0), 0.75, 1e-12);
  EXPECT_NEAR(physics::kick_power_factor(sp, t, touching + t.kickable_margin, 0.0), 0.75, 1e-12);
  EXPECT_NEAR(physics::kick_power_factor(sp, t, touching + t.kickable_margin, -180.0), 0.5, 1e-12);
  // 0.027 * (1 - 0.25 * 90/180 - 0.25 * 0.35/0.7) = 0.027 * 0.75
  EXPECT_NEAR(physics::kick_effective_rate(sp, t, touching + 0.35, 90.0), 0.02025, 1e-12);
  // A full kick of a touching ball straight ahead: 100 * 0.027 = 2.7 m/cycle^2 (= ball_accel_max).
  const Vec2 a = physics::kick_accel(sp, t, {0, 0}, 0.0, {touching, 0.0}, 100.0, 0.0);
  EXPECT_NEAR(a.x, 2.7, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  EXPECT_EQ(physics::kick_accel(sp, t, {0, 0}, 0.0, {1.2, 0.0}, 100.0, 0.0), (Vec2{0, 0}));  // not kickable
}

TEST(ClientKickToPoint, OneKickWhenItCan) {
  WorldModel wm = make_world({0, 0}, 0.0, {0.5, 0.0});
  bool reached = false;
  const BodyCommand c = skills::kick_to_point(wm, {10.0, 0.0}, 1.2, &reached);
  EXPECT_TRUE(reached);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kKick);
  apply(wm, c);
  // First speed for the 9.5 m from the ball ending at 1.2: 1.2 + 9.5 * 0.06 = 1.77 m/cycle.
  EXPECT_NEAR(wm.ball().vel.norm() / 0.94, 1.77, 1e-6);
  EXPECT_NEAR(wm.ball().vel.dir_deg(), 0.0, 1e-6);
}

TEST(ClientKickToPoint, BallBehindTakesAFullKickAndSaysItFellShort) {
  // Ball behind at the edge of the kickable area: one kick gives about 1.4 m/cycle, the pass needs about 2.4.
  WorldModel wm = make_world({0, 0}, 0.0, {-0.95, 0.2});
  bool reached = true;
  const BodyCommand c = skills::kick_to_point(wm, {25.0, 5.0}, 1.2, &reached);
  EXPECT_FALSE(reached);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kKick);
  EXPECT_DOUBLE_EQ(c.power, 100.0);
  apply(wm, c);
  // The kick still heads toward the target: its direction from the ball (about 10.8 deg).
  EXPECT_NEAR(wm.ball().vel.dir_deg(), (Vec2{25.0, 5.0} - Vec2{-0.95, 0.2}).dir_deg(), 1e-6);
  EXPECT_LT(wm.ball().vel.norm() / 0.94, 2.0);
}

TEST(ClientKickToVelocity, StopsARollingBall) {
  WorldModel wm = make_world({0, 0}, 0.0, {0.6, 0.0}, {0.5, 0.3});
  bool reached = false;
  const BodyCommand c = skills::kick_to_velocity(wm, {0.0, 0.0}, &reached);
  EXPECT_TRUE(reached);
  apply(wm, c);
  EXPECT_NEAR(wm.ball().vel.norm(), 0.0, 1e-9);
  EXPECT_NEAR(wm.ball().pos.dist({0.6, 0.0}), 0.0, 1e-9);
}

/// A keeper at the origin facing `body_deg` with a resting ball 0.7 m ahead and an opponent 2 m behind it (-x).
WorldModel holding(double body_deg, std::optional<double> taker_body_deg) {
  WorldModel wm = make_world({0.0, 0.0}, body_deg, {0.7, 0.0});
  PlayerState t;
  t.side = protocol::Side::kRight;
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
  const Vec2 a = physics::kick_accel(wm.server_params(), wm.self_type(), wm.self().pos, wm.self().body_deg,
                                     wm.ball().pos, c.power, c.dir_deg);
  return wm.ball().pos + a;
}

TEST(ClientHoldBall, BallGoesToTheSideTheOpponentIsNotHeadingFor) {
  const std::vector<Vec2> takers{{-2.0, 0.0}};
  // Away from the opponent is +x (0 deg). An opponent heading toward +y (90 deg) gets the ball put at -45 deg (y < 0).
  {
    const WorldModel wm = holding(0.0, 90.0);
    const Vec2 b = ball_after(wm, skills::hold_ball(wm, takers));
    EXPECT_NEAR(b.dist({0.0, 0.0}), 0.875, 0.05);
    EXPECT_LT(b.y, -0.5);
  }
  // Heading toward -y: the ball goes to +45 deg.
  {
    const WorldModel wm = holding(0.0, -90.0);
    const Vec2 b = ball_after(wm, skills::hold_ball(wm, takers));
    EXPECT_GT(b.y, 0.5);
  }
  // Body unseen: the side the own body faces (body at +30 deg -> +45 deg).
  {
    const WorldModel wm = holding(30.0, std::nullopt);
    const Vec2 b = ball_after(wm, skills::hold_ball(wm, takers));
    EXPECT_GT(b.y, 0.5);
  }
}

TEST(ClientHoldBall, OpponentFurtherThanFiveMetresFromTheBallIsIgnored) {
  const WorldModel wm = holding(0.0, 90.0);
  const std::vector<Vec2> far{{-4.5, 0.0}};  // 4.5 m from the keeper but 5.2 m from the ball
  const BodyCommand c = skills::hold_ball(wm, far);
  // No opponent counts: the ball stays ahead of the body (kept where it is or put straight ahead).
  ASSERT_EQ(c.kind, BodyCommand::Kind::kKick);
  EXPECT_NEAR(ball_after(wm, c).y, 0.0, 0.05);
}

TEST(ClientSelfIntercept, CountsTheCyclesSpentAccelerating) {
  // At rest facing a resting ball 2.5 m ahead: 1.52 m to cover beyond the reach; full dashes from rest cover
  // 0.6, 1.44, 2.38 m (accelerate 0.6, move, decay 0.4), so three cycles, not the two a 1 m/cycle run would give.
  WorldModel wm = holding(0.0, std::nullopt);
  BallState b = wm.ball();
  b.pos = {2.5, 0.0};
  wm.set_ball(b);
  int cycles = -1;
  const Vec2 p = skills::self_intercept_point(wm, &cycles);
  EXPECT_EQ(cycles, 3);
  EXPECT_LT(p.dist({2.5, 0.0}), 1e-9);
}

TEST(ClientHoldBall, AvoidsHoldPointsNearTheBoxEdge) {
  const std::vector<Vec2> takers{{-2.0, 0.0}};
  const WorldModel wm = holding(0.0, 90.0);
  // The preferred point (0.62, -0.62) is 2.38 m inside a box of half width 3 m: kept.
  EXPECT_LT(ball_after(wm, skills::hold_ball(wm, takers, {10.0, 3.0})).y, -0.5);
  // Half width 1.5 m: both 45-degree points are 0.88 m from the edge, straight away (0.875, 0) is 1.5 m: taken.
  const Vec2 b = ball_after(wm, skills::hold_ball(wm, takers, {10.0, 1.5}));
  EXPECT_NEAR(b.y, 0.0, 0.05);
  EXPECT_NEAR(b.x, 0.875, 0.05);
}

TEST(ClientCyclesToBall, LagThenSpeedAndTheHorizonCap) {
  const WorldModel wm = make_world({0, 0}, 0.0, {5.0, 0.0});
  // 5 m less the reach 0.9 x 1.085 leaves 4.02 m: at 1 m/cycle after one cycle of lag, 6 cycles.
  EXPECT_EQ(skills::cycles_to_ball(wm, {0.0, 0.0}, 1.0, 1), 6);
  EXPECT_EQ(skills::cycles_to_ball(wm, {0.0, 0.0}, 1.0, 0), 5);
  EXPECT_EQ(skills::cycles_to_ball(wm, {4.5, 0.0}, 1.0, 1), 0);  // already in reach
  EXPECT_EQ(skills::cycles_to_ball(wm, {-40.0, 0.0}, 1.0, 1, 10), 10);
}

/// Where self is one step after a dash of `power` along the body (no noise), m.
Vec2 self_after_dash(const WorldModel& wm, double power) {
  Vec2 pos = wm.self().pos, vel = wm.self().vel;
  physics::step_object(
      pos, vel, physics::dash_accel(wm.server_params(), wm.self_type(), power, 0.0, wm.self().body_deg, 1.0),
      wm.server_params().player_accel_max, wm.self_type().player_speed_max, wm.self_type().player_decay);
  return pos;
}

TEST(ClientChargeAt, DashesWhileTheTargetIsInTheLaneAndTurnsOtherwise) {
  const WorldModel wm = holding(0.0, std::nullopt);
  // 3 m ahead, 0.4 m off the body line (inside half the kickable distance): a full dash, no turn.
  const BodyCommand run = skills::charge_at(wm, {3.0, 0.4});
  ASSERT_EQ(run.kind, BodyCommand::Kind::kDash);
  EXPECT_DOUBLE_EQ(run.power, 100.0);
  // 3 m ahead but 1.5 m to the side: turn toward it (26.6 deg at rest).
  const BodyCommand turn = skills::charge_at(wm, {3.0, 1.5});
  ASSERT_EQ(turn.kind, BodyCommand::Kind::kTurn);
  EXPECT_NEAR(turn.dir_deg, 26.57, 0.05);
  // Behind: turn, never a backward dash.
  EXPECT_EQ(skills::charge_at(wm, {-3.0, 0.0}).kind, BodyCommand::Kind::kTurn);
}

TEST(ClientInterceptClose, OneDashPutsANearBallInReachAndAFarOneIsLeftToTheInterceptor) {
  WorldModel wm = holding(0.0, std::nullopt);
  BallState b = wm.ball();
  b.pos = {1.6, 0.1};  // just out of reach ahead
  wm.set_ball(b);
  const BodyCommand c = skills::intercept_close(wm);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kDash);
  const double d = self_after_dash(wm, c.power).dist(b.pos);
  EXPECT_LT(d, 0.95 * wm.kickable_distance());
  EXPECT_GT(d, wm.self_type().player_size + wm.server_params().ball_size);  // stops in front, not on the ball
  b.pos = {4.0, 0.0};                                                       // two dashes away: not a close interception
  wm.set_ball(b);
  EXPECT_EQ(skills::intercept_close(wm).kind, BodyCommand::Kind::kNone);
}

TEST(ClientTurnTo, AccountsForInertiaAtSpeed) {
  WorldModel wm = make_world({0, 0}, 0.0, {5, 5});
  EXPECT_NEAR(skills::turn_to_point(wm, Vec2::polar_deg(5.0, 30.0)).dir_deg, 30.0, 1e-9);
  EXPECT_EQ(skills::turn_to_point(wm, Vec2::polar_deg(5.0, 0.3)).kind, BodyCommand::Kind::kNone);  // within 0.5 deg
  EXPECT_EQ(skills::turn_to_point(wm, Vec2::polar_deg(5.0, 3.0), 5.0).kind, BodyCommand::Kind::kNone);
  SelfState s = wm.self();
  s.vel = {0.2, 0.0};
  wm.set_self(s);
  const Vec2 next{0.2, 0.0};  // seen from where the drift puts self
  const BodyCommand t = skills::turn_to_point(wm, next + Vec2::polar_deg(5.0, 30.0));
  ASSERT_EQ(t.kind, BodyCommand::Kind::kTurn);
  EXPECT_NEAR(t.dir_deg, 30.0 * (1.0 + 5.0 * 0.2), 1e-9);
  EXPECT_NEAR(skills::turn_to_point(wm, next + Vec2::polar_deg(5.0, 120.0)).dir_deg, 180.0, 1e-9);  // maxmoment
}

TEST(ClientGoToPoint, ArrivesAndStopsWithinTolerance) {
  WorldModel wm = make_world({0, 0}, 90.0, {30, 30});
  const Vec2 target{8.0, 3.0};
  int steps = 0;
  for (BodyCommand c; (c = skills::go_to_point(wm, target, 0.5)).kind != BodyCommand::Kind::kNone;) {
    apply(wm, c);
    ASSERT_LT(++steps, 40);
  }
  EXPECT_LE(wm.self().pos.dist(target), 0.5);
  EXPECT_GE(steps, 8);  // 8.5 m at about 1 m/cycle plus a turn
}

TEST(ClientGoToPoint, BacksUpToPointsCloseBehind) {
  const WorldModel wm = make_world({0, 0}, 0.0, {30, 30});
  ASSERT_LT(wm.server_params().min_dash_power, 0.0);
  const BodyCommand back = skills::go_to_point(wm, {-2.0, 0.0}, 0.3, 7.0, 6.0);
  ASSERT_EQ(back.kind, BodyCommand::Kind::kDash);
  EXPECT_LT(back.power, 0.0);
  // Without backing up it turns round first.
  EXPECT_EQ(skills::go_to_point(wm, {-2.0, 0.0}, 0.3).kind, BodyCommand::Kind::kTurn);
}

TEST(ClientIntercept, ReachesAMovingBallAboutWhenPlanned) {
  WorldModel wm = make_world({0, 0}, 0.0, {10.0, 5.0}, {-0.6, 0.4});
  int planned = -1;
  skills::self_intercept_point(wm, &planned);
  EXPECT_GT(planned, 3);
  EXPECT_LT(planned, 60);
  int steps = 0;
  while (!wm.ball_kickable() && steps < 60) {
    apply(wm, skills::intercept(wm));
    ++steps;
  }
  EXPECT_TRUE(wm.ball_kickable());
  EXPECT_LE(steps, planned + 3);
}

TEST(ClientNeckToward, RelativeMomentWithinTheNeckRange) {
  WorldModel wm = make_world({0, 0}, 0.0, {5, 5});
  EXPECT_NEAR(skills::neck_toward(wm, Vec2::polar_deg(5.0, 120.0)), 90.0, 1e-9);  // maxneckang
  SelfState s = wm.self();
  s.neck_deg = 30.0;
  wm.set_self(s);
  EXPECT_NEAR(skills::neck_toward(wm, Vec2::polar_deg(5.0, 45.0)), 15.0, 1e-9);
  EXPECT_NEAR(skills::neck_toward(wm, Vec2::polar_deg(5.0, -120.0)), -120.0, 1e-9);  // to minneckang -90
}

TEST(ClientBodyCommand, ToThePlayerClientsCommand) {
  EXPECT_FALSE(skills::to_command(BodyCommand::none()));
  EXPECT_EQ(commands_text({*skills::to_command(BodyCommand::dash(-40.5))}), "(dash -40.5)");
  EXPECT_EQ(commands_text({*skills::to_command(BodyCommand::turn(30.0))}), "(turn 30)");
  EXPECT_EQ(commands_text({*skills::to_command(BodyCommand::kick(80.0, -30.25))}), "(kick 80 -30.25)");
}

TEST(ClientCommand, TextAsRcssserverParsesIt) {
  EXPECT_EQ(commands_text({cmd::Dash{100, 0}, cmd::TurnNeck{-45}}), "(dash 100)(turn_neck -45)");
  EXPECT_EQ(commands_text({cmd::Dash{-50.5, 90}}), "(dash -50.5 90)");
  EXPECT_EQ(commands_text({cmd::Kick{80, -30.25}}), "(kick 80 -30.25)");
  EXPECT_EQ(commands_text({cmd::Move{{-10, 5}}}), "(move -10 5)");
  EXPECT_EQ(commands_text({cmd::Say{"ab"}, cmd::Done{}}), "(say \"ab\")(done)");
  EXPECT_EQ(commands_text(
                {cmd::ChangeView{protocol::ViewWidthCmd::kWide, protocol::ViewQualityCmd::kHigh}, cmd::PointTo{true}}),
            "(change_view wide high)(pointto off)");
  EXPECT_EQ(commands_text({cmd::AttentionTo{false, true, 3}, cmd::Bye{}}), "(attentionto our 3)(bye)");
  EXPECT_TRUE(is_body_command(cmd::Kick{}));
  EXPECT_FALSE(is_body_command(cmd::TurnNeck{}));
}

}  // namespace
}  // namespace rcss::client
