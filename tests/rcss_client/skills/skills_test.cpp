// Skill numbers: kick power model, one and multi-kick passes reaching the wanted velocity, hold, turn, go-to, intercept.
#include <gtest/gtest.h>

#include <cmath>

#include "rcss_client/skills/skills.hpp"
#include "rcss_client/world/physics.hpp"

namespace rcss::client {
namespace {

using protocol::Vec2;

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

/// Applies a kick to the model's ball with rcssserver's rules (no noise) and steps the ball and self one cycle.
void apply_kick(WorldModel& wm, const cmd::Kick& k) {
  const auto& sp = wm.server_params();
  BallState b = wm.ball();
  const Vec2 accel = physics::kick_accel(sp, wm.self_type(), wm.self().pos, wm.self().body_deg, b.pos, k.power, k.dir_deg);
  physics::step_object(b.pos, b.vel, accel, sp.ball_accel_max, sp.ball_speed_max, sp.ball_decay);
  wm.set_ball(b);
  SelfState s = wm.self();
  physics::step_object(s.pos, s.vel, {}, sp.player_accel_max, wm.self_type().player_speed_max, wm.self_type().player_decay);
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
  const Vec2 target{10.0, 0.0};
  const auto plan = skills::plan_kick_to_point(wm, target, 1.2);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->kicks, 1);
  apply_kick(wm, plan->kick);
  // First speed for the 9.5 m from the ball ending at 1.2: 1.2 + 9.5 * 0.06 = 1.77 m/cycle.
  EXPECT_NEAR(wm.ball().vel.norm() / 0.94, 1.77, 1e-6);
  EXPECT_NEAR(wm.ball().vel.dir_deg(), 0.0, 1e-6);
}

TEST(ClientKickToPoint, MultiKickReachesTheWantedVelocity) {
  // Ball behind the player at the edge of the kickable area: one kick gives at most 2.7 * 0.5ish, far from 2.4.
  WorldModel wm = make_world({0, 0}, 0.0, {-0.95, 0.2});
  const Vec2 target{25.0, 5.0};
  const double end_speed = 1.2;
  EXPECT_LT(skills::max_kick_accel(wm), 1.6);  // the pass needs about 2.7
  int kicks = 0;
  std::optional<skills::KickPlan> plan;
  while ((plan = skills::plan_kick_to_point(wm, target, end_speed)) && kicks < 4) {
    ++kicks;
    const bool last = plan->kicks == 1;
    const Vec2 want = plan->velocity;
    apply_kick(wm, plan->kick);
    if (last) {
      EXPECT_LT((wm.ball().vel / 0.94 - want).norm(), 0.02);
      break;
    }
    ASSERT_TRUE(wm.ball_kickable()) << "kick " << kicks << " lost the ball";
  }
  EXPECT_GE(kicks, 2);
  EXPECT_LE(kicks, 3);
  // The ball now heads at the target with about the speed that makes it arrive at end_speed.
  const Vec2 to = target - wm.ball().pos;
  EXPECT_LT(protocol::angle_diff_deg(wm.ball().vel.dir_deg(), to.dir_deg()), 2.0);
  const double need = end_speed + to.norm() * (1.0 - 0.94);
  EXPECT_NEAR(wm.ball().vel.norm(), need, 0.1);
}

TEST(ClientHoldBall, KeepsTheBallAwayFromTheTaker) {
  WorldModel wm = make_world({0, 0}, 0.0, {0.6, 0.3}, {0.1, 0.0});
  PlayerState taker;
  taker.side = protocol::Side::kRight;
  taker.unum = 1;
  taker.pos = {2.0, 0.0};
  taker.conf = 1.0;
  wm.set_player(taker);
  for (int i = 0; i < 5; ++i) {
    const auto c = skills::hold_ball(wm);
    ASSERT_TRUE(c);
    apply_kick(wm, std::get<cmd::Kick>(*c));
    ASSERT_TRUE(wm.ball_kickable());
  }
  EXPECT_NEAR(wm.ball().pos.dist(wm.self().pos), skills::hold_distance(wm), 0.15);
  EXPECT_LT(wm.ball().pos.x, -0.5);  // on the far side from the taker at +x
}

TEST(ClientTurnTo, AccountsForInertiaAtSpeed) {
  WorldModel wm = make_world({0, 0}, 0.0, {5, 5});
  EXPECT_NEAR(skills::turn_to_angle(wm, 30.0).moment_deg, 30.0, 1e-9);
  SelfState s = wm.self();
  s.vel = {0.2, 0.0};
  wm.set_self(s);
  EXPECT_NEAR(skills::turn_to_angle(wm, 30.0).moment_deg, 30.0 * (1.0 + 5.0 * 0.2), 1e-9);
  EXPECT_NEAR(skills::turn_to_angle(wm, 120.0).moment_deg, 180.0, 1e-9);  // clamped to maxmoment
  EXPECT_NEAR(skills::turn_to_angle(wm, -190.0).moment_deg, 180.0, 1e-9);  // -190 is +170 the short way
}

/// Steps self with rcssserver's dash and turn rules (no noise).
void apply_move(WorldModel& wm, const Command& c) {
  const auto& sp = wm.server_params();
  const auto& t = wm.self_type();
  SelfState s = wm.self();
  Vec2 accel;
  if (const auto* turn = std::get_if<cmd::Turn>(&c)) s.body_deg = protocol::normalize_deg(s.body_deg + physics::turn_actual_deg(sp, t, turn->moment_deg, s.vel.norm()));
  if (const auto* d = std::get_if<cmd::Dash>(&c)) accel = physics::dash_accel(sp, t, d->power, d->dir_deg, s.body_deg, s.effort);
  physics::step_object(s.pos, s.vel, accel, sp.player_accel_max, t.player_speed_max, t.player_decay);
  wm.set_self(s);
  BallState b = wm.ball();
  physics::step_object(b.pos, b.vel, {}, sp.ball_accel_max, sp.ball_speed_max, sp.ball_decay);
  wm.set_ball(b);
}

TEST(ClientGoToPoint, ArrivesAndStopsWithinTolerance) {
  WorldModel wm = make_world({0, 0}, 90.0, {30, 30});
  const Vec2 target{8.0, 3.0};
  int steps = 0;
  while (auto c = skills::go_to_point(wm, target)) {
    apply_move(wm, *c);
    ASSERT_LT(++steps, 40);
  }
  EXPECT_LE(wm.self().pos.dist(target), 0.5);
  EXPECT_GE(steps, 8);  // 8.5 m at about 1 m/cycle plus a turn
}

TEST(ClientIntercept, ReachesAMovingBallAboutWhenPlanned) {
  WorldModel wm = make_world({0, 0}, 0.0, {10.0, 5.0}, {-0.6, 0.4});
  const auto plan = skills::plan_intercept(wm);
  ASSERT_TRUE(plan.reachable);
  EXPECT_GT(plan.cycles, 3);
  int steps = 0;
  while (!wm.ball_kickable() && steps < 60) {
    const auto c = skills::intercept(wm);
    ASSERT_TRUE(c);
    apply_move(wm, *c);
    ++steps;
  }
  EXPECT_TRUE(wm.ball_kickable());
  EXPECT_LE(steps, plan.cycles + 3);
}

TEST(ClientCommand, TextAsRcssserverParsesIt) {
  EXPECT_EQ(commands_text({cmd::Dash{100, 0}, cmd::TurnNeck{-45}}), "(dash 100)(turn_neck -45)");
  EXPECT_EQ(commands_text({cmd::Dash{-50.5, 90}}), "(dash -50.5 90)");
  EXPECT_EQ(commands_text({cmd::Kick{80, -30.25}}), "(kick 80 -30.25)");
  EXPECT_EQ(commands_text({cmd::Move{{-10, 5}}}), "(move -10 5)");
  EXPECT_EQ(commands_text({cmd::Say{"ab"}, cmd::Done{}}), "(say \"ab\")(done)");
  EXPECT_EQ(commands_text({cmd::ChangeView{protocol::ViewWidthCmd::kWide, protocol::ViewQualityCmd::kHigh}, cmd::PointTo{true}}),
            "(change_view wide high)(pointto off)");
  EXPECT_EQ(commands_text({cmd::AttentionTo{false, true, 3}, cmd::Bye{}}), "(attentionto our 3)(bye)");
  EXPECT_TRUE(is_body_command(cmd::Kick{}));
  EXPECT_FALSE(is_body_command(cmd::TurnNeck{}));
}

}  // namespace
}  // namespace rcss::client
