// Physics numbers checked against rcssserver 15's formulas: ball decay, dash, speed/accel caps, kick power, turn.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "minisim/core/physics.hpp"
#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

using test::make_params;

class PhysicsTest : public ::testing::Test {
 protected:
  void play_on(Simulation& sim) { ASSERT_TRUE(sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn})); }
  StepEvents step(Simulation& sim, PlayerId id, PlayerCommand c) {
    std::vector<PlayerCommands> cmds{{id, {std::move(c)}}};
    return sim.step(cmds);
  }
  static PlayerState& player(Simulation& sim, PlayerId id, WorldState& w) {
    w = sim.state();
    return w.players[id];
  }
};

TEST_F(PhysicsTest, BallDecaysBy094PerCycleWithoutNoise) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 7);
  play_on(sim);
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{0.0, 0.0}, Vec2{2.0, 0.0}}));
  double expected_x = 0.0, v = 2.0;
  for (int i = 0; i < 10; ++i) {
    sim.step({});
    expected_x += v;
    v *= 0.94;
    EXPECT_NEAR(sim.state().ball.pos.x, expected_x, 1e-9) << "cycle " << i;
    EXPECT_NEAR(sim.state().ball.vel.x, v, 1e-9);
  }
  EXPECT_EQ(sim.state().time, 10);
}

TEST_F(PhysicsTest, BallNoiseIsBoundedByBallRandTimesSpeed) {
  const MatchParams mp = make_params(false);
  Simulation sim(mp, 11);
  play_on(sim);
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{0.0, 0.0}, Vec2{2.0, 0.0}}));
  sim.step({});
  // vel += a vector of length U(0, 0.05*2), then pos += vel.
  EXPECT_NEAR(sim.state().ball.pos.x, 2.0, 0.1 + 1e-12);
  EXPECT_NEAR(sim.state().ball.pos.y, 0.0, 0.1 + 1e-12);
  EXPECT_NE(sim.state().ball.pos.y, 0.0);
}

// rcssserver 15's MPObject::noise is polar: length U(0, rand |v|), direction U(-pi, pi). So |noise| never exceeds
// rand |v| and averages half of it; the per-axis U(-r, r) square (commented out in rcssserver) reaches sqrt(2) r and
// averages 0.77 r. The per-step replay of rcssserver (physics_replay_test) measures 0.50 and at most 1.00.
TEST_F(PhysicsTest, MoveNoiseIsAVectorOfUniformLengthUpToRandTimesSpeed) {
  std::mt19937_64 rng(5);
  double sum = 0.0, worst = 0.0;
  int diagonal = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    Vec2 pos, vel{2.0, 0.0}, accel;
    physics::move_object(pos, vel, accel, 2.7, 3.0, 0.05, 0.94, rng);
    const Vec2 noise = pos - Vec2{2.0, 0.0};
    const double r = noise.norm() / 0.1;
    sum += r;
    worst = std::max(worst, r);
    if (std::fabs(noise.x) > 0.08 && std::fabs(noise.y) > 0.08) ++diagonal;
  }
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_NEAR(sum / kN, 0.5, 0.01);
  EXPECT_EQ(diagonal, 0);  // a square would put 4 % of the draws there
}

TEST_F(PhysicsTest, DashAcceleratesByPowerTimesDashPowerRateAndCostsStamina) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 10.0};
  w.players[id].body_deg = 0.0;
  sim.set_state(w);
  step(sim, id, cmd::Dash{100.0, 0.0});
  const PlayerState& p = sim.state().players[id];
  EXPECT_NEAR(p.pos.x, 0.6, 1e-9);        // 100 * 0.006 * effort 1
  EXPECT_NEAR(p.vel.x, 0.6 * 0.4, 1e-9);  // player_decay 0.4
  EXPECT_NEAR(p.stamina, 8000.0 - 100.0 + 45.0, 1e-9);
  EXPECT_EQ(sim.body_sensation(id).dash_count, 1);
}

TEST_F(PhysicsTest, DashPowerIsClampedAndBackDashCostsDouble) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 10.0};
  sim.set_state(w);
  step(sim, id, cmd::Dash{-150.0, 0.0});  // clamped to min_dash_power -100
  const PlayerState& p = sim.state().players[id];
  EXPECT_NEAR(p.pos.x, -0.6, 1e-9);
  EXPECT_NEAR(p.stamina, 8000.0 - 200.0 + 45.0, 1e-9);
}

TEST_F(PhysicsTest, DashDirectionRoundsToDashAngleStepWithSideAndBackRates) {
  const ServerParams sp;
  EXPECT_DOUBLE_EQ(physics::dash_direction_deg(sp, 30.0), 45.0);
  EXPECT_DOUBLE_EQ(physics::dash_direction_deg(sp, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(physics::dash_direction_deg(sp, -100.0), -90.0);
  EXPECT_DOUBLE_EQ(physics::dash_dir_rate(sp, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(physics::dash_dir_rate(sp, 90.0), 0.4);
  EXPECT_DOUBLE_EQ(physics::dash_dir_rate(sp, 180.0), 0.6);
  EXPECT_NEAR(physics::dash_dir_rate(sp, 45.0), 0.7, 1e-12);
  EXPECT_NEAR(physics::dash_dir_rate(sp, 135.0), 0.5, 1e-12);

  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 10.0};
  sim.set_state(w);
  step(sim, id, cmd::Dash{100.0, 80.0});  // rounds to 90: side dash 0.4
  EXPECT_NEAR(sim.state().players[id].pos.x, 10.0 * 0 + 0.0, 1e-9);
  EXPECT_NEAR(sim.state().players[id].pos.y, 10.0 + 0.24, 1e-9);
}

TEST_F(PhysicsTest, SpeedAndAccelerationAreCapped) {
  ServerParams sp;
  sp.player_rand = 0.0;
  sp.player_speed_max = 0.5;
  const MatchParams slow = MatchParams::build(sp, PlayerParams{}, 1);
  Simulation sim(slow, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 10.0};
  sim.set_state(w);
  step(sim, id, cmd::Dash{100.0, 0.0});
  EXPECT_NEAR(sim.state().players[id].pos.x, 0.5, 1e-9);

  ServerParams sp2;
  sp2.player_rand = 0.0;
  sp2.dash_power_rate = 0.02;  // 2 m/cycle^2 asked, player_accel_max 1
  const MatchParams strong = MatchParams::build(sp2, PlayerParams{}, 1);
  Simulation sim2(strong, 1);
  const PlayerId id2 = sim2.add_player(Side::kLeft, "A");
  play_on(sim2);
  w = sim2.state();
  w.players[id2].pos = {0.0, 10.0};
  sim2.set_state(w);
  step(sim2, id2, cmd::Dash{100.0, 0.0});
  EXPECT_NEAR(sim2.state().players[id2].pos.x, 1.0, 1e-9);
}

TEST_F(PhysicsTest, KickEffectivePowerFollowsDirectionAndDistancePenalties) {
  const MatchParams mp = make_params(true);
  const ServerParams& sp = mp.server;
  const PlayerType& t = mp.types[0];
  PlayerState p;
  p.pos = {0.0, 0.0};
  p.body_deg = 0.0;
  BallState b;
  b.pos = {0.5, 0.0};
  const double dist_ball = 0.5 - 0.3 - 0.085;
  EXPECT_NEAR(physics::kick_effective_rate(p, t, sp, b), 0.027 * (1.0 - 0.25 * dist_ball / 0.7), 1e-12);
  b.pos = {0.0, 0.5};
  EXPECT_NEAR(physics::kick_effective_rate(p, t, sp, b), 0.027 * (1.0 - 0.125 - 0.25 * dist_ball / 0.7), 1e-12);

  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 0.0};
  w.players[id].body_deg = 0.0;
  w.ball.pos = {0.5, 0.0};
  sim.set_state(w);
  step(sim, id, cmd::Kick{100.0, 0.0});
  const double a = 100.0 * 0.027 * (1.0 - 0.25 * dist_ball / 0.7);
  EXPECT_NEAR(sim.state().ball.pos.x, 0.5 + a, 1e-9);
  EXPECT_NEAR(sim.state().ball.vel.x, a * 0.94, 1e-9);
  EXPECT_EQ(sim.body_sensation(id).kick_count, 1);
}

TEST_F(PhysicsTest, KickOutOfReachDoesNothingAndIsNotCounted) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 0.0};
  w.ball.pos = {1.2, 0.0};  // beyond 1.085
  sim.set_state(w);
  step(sim, id, cmd::Kick{100.0, 0.0});
  EXPECT_DOUBLE_EQ(sim.state().ball.pos.x, 1.2);
  EXPECT_EQ(sim.body_sensation(id).kick_count, 0);
}

TEST_F(PhysicsTest, BallSpeedIsCappedAtBallSpeedMax) {
  ServerParams sp;
  sp.ball_rand = 0.0;
  sp.kick_rand = 0.0;
  sp.kick_power_rate = 0.1;  // 10 m/cycle^2 asked: accel cap 2.7, speed cap 3
  const MatchParams mp = MatchParams::build(sp, PlayerParams{}, 1);
  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  play_on(sim);
  WorldState w = sim.state();
  w.players[id].pos = {0.0, 0.0};
  w.ball.pos = {0.4, 0.0};
  w.ball.vel = {1.0, 0.0};
  sim.set_state(w);
  step(sim, id, cmd::Kick{100.0, 0.0});
  EXPECT_NEAR(sim.state().ball.pos.x, 0.4 + 3.0, 1e-9);
}

TEST_F(PhysicsTest, TurnIsReducedBySpeedTimesInertiaMoment) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  WorldState w = sim.state();
  w.players[id].vel = {0.5, 0.0};
  w.players[id].body_deg = 0.0;
  sim.set_state(w);
  step(sim, id, cmd::Turn{90.0});  // before_kick_off: nothing moves
  EXPECT_NEAR(sim.state().players[id].body_deg, 90.0 / (1.0 + 5.0 * 0.5), 1e-9);
  step(sim, id, cmd::Turn{400.0});  // clamped to maxmoment 180
  EXPECT_NEAR(sim.state().players[id].body_deg, rcss::protocol::normalize_deg(90.0 / 3.5 + 180.0 / 3.5), 1e-9);
}

TEST_F(PhysicsTest, TurnNoiseIsWithinPlayerRand) {
  const MatchParams mp = make_params(false);
  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  step(sim, id, cmd::Turn{60.0});
  const double body = sim.state().players[id].body_deg;
  EXPECT_GE(body, 60.0 * 0.9);
  EXPECT_LE(body, 60.0 * 1.1);
  EXPECT_NE(body, 60.0);
}

TEST_F(PhysicsTest, TurnNeckIsClampedToNeckAngles) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 3);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  step(sim, id, cmd::TurnNeck{60.0});
  EXPECT_DOUBLE_EQ(sim.state().players[id].neck_deg, 60.0);
  step(sim, id, cmd::TurnNeck{60.0});
  EXPECT_DOUBLE_EQ(sim.state().players[id].neck_deg, 90.0);
  step(sim, id, cmd::TurnNeck{-500.0});  // moment clamped to -180, angle to -90
  EXPECT_DOUBLE_EQ(sim.state().players[id].neck_deg, -90.0);
  EXPECT_EQ(sim.body_sensation(id).turn_neck_count, 3);
  EXPECT_DOUBLE_EQ(sim.body_sensation(id).head_angle_deg, -90.0);
}

TEST_F(PhysicsTest, StaminaEffortRecoveryAndCapacity) {
  const ServerParams sp;
  const PlayerType t = default_player_type(sp);
  PlayerState p;
  p.stamina = 2000.0;  // below recover_dec_thr and effort_dec_thr (0.3 * 8000)
  p.capacity = 1000.0;
  physics::update_stamina(p, t, sp);
  EXPECT_NEAR(p.recovery, 1.0 - 0.002, 1e-12);
  EXPECT_NEAR(p.effort, 1.0 - 0.005, 1e-12);
  EXPECT_NEAR(p.stamina, 2000.0 + 0.998 * 45.0, 1e-9);
  EXPECT_NEAR(p.capacity, 1000.0 - 0.998 * 45.0, 1e-9);
  p.capacity = 10.0;
  physics::update_stamina(p, t, sp);
  EXPECT_NEAR(p.capacity, 0.0, 1e-12);
  const double s = p.stamina;
  physics::update_stamina(p, t, sp);
  EXPECT_DOUBLE_EQ(p.stamina, s);  // capacity exhausted: no more recovery
  p.stamina = 6000.0;              // above effort_inc_thr 0.6 * 8000
  p.effort = 0.9;
  physics::update_stamina(p, t, sp);
  EXPECT_NEAR(p.effort, 0.91, 1e-12);
}

// Stadium::collisions finds every overlapping pair at the pass's starting positions and moves each object to the mean
// of the positions its pairs send it to. A player squeezed between two others therefore stays in the middle; resolving
// the pairs one after the other (A-B, then B-C from B's new position) would push it off-centre. The replay of
// rcssserver found keeper-taker-taker scrums 10-35x outside the noise before minisim averaged.
TEST_F(PhysicsTest, APlayerBetweenTwoOthersIsMovedToTheMeanOfItsPairsPositions) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 3);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  const PlayerId b = sim.add_player(Side::kLeft, "A");
  const PlayerId c = sim.add_player(Side::kRight, "B");
  play_on(sim);
  WorldState w = sim.state();
  w.players[a].pos = {0.0, 0.0};
  w.players[b].pos = {0.5, 0.0};
  w.players[c].pos = {1.0, 0.0};
  w.ball.pos = {20.0, 20.0};
  std::mt19937_64 rng(1);
  // Pass 1: A-B sends A to -0.05 and B to 0.55, B-C sends B to 0.45 and C to 1.05; B goes to the mean, 0.5. Each
  // further pass halves the overlap left (0.6 - d); after rcssserver's 10 passes 0.1 mm remains.
  physics::collisions(w, mp, rng);
  EXPECT_NEAR(w.players[b].pos.x, 0.5, 1e-9);
  EXPECT_NEAR(w.players[a].pos.x + w.players[c].pos.x, 1.0, 1e-9);
  EXPECT_NEAR(w.players[b].pos.x - w.players[a].pos.x, 0.6 - 0.1 / 1024.0, 1e-6);
  EXPECT_TRUE(w.players[a].collided_player && w.players[b].collided_player && w.players[c].collided_player);
}

TEST_F(PhysicsTest, OverlappingPlayersAreSeparatedAndBounceBack) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 3);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  const PlayerId b = sim.add_player(Side::kRight, "B");
  play_on(sim);
  WorldState w = sim.state();
  w.players[a].pos = {0.0, 0.0};
  w.players[a].vel = {0.5, 0.0};
  w.players[b].pos = {0.6, 0.0};
  w.ball.pos = {20.0, 20.0};
  sim.set_state(w);
  sim.step({});
  const auto& pa = sim.state().players[a];
  const auto& pb = sim.state().players[b];
  EXPECT_GE(pa.pos.dist(pb.pos), 0.6);
  EXPECT_LT(pa.vel.x, 0.0);  // v *= -0.1 after the collision
  EXPECT_TRUE(sim.body_sensation(a).collided_player);
}

}  // namespace
}  // namespace minisim
