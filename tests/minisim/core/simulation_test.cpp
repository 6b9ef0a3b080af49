// Simulation behaviour: command rules per cycle, player order, move, hearing, body sensation, snapshots.
#include <gtest/gtest.h>

#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

using test::make_params;

TEST(Simulation, OnlyTheFirstBodyCommandOfACycleIsExecuted) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  std::vector<PlayerCommands> cmds{
      {id, {cmd::Turn{30.0}, cmd::Turn{60.0}, cmd::Dash{100.0, 0.0}, cmd::TurnNeck{10.0}}}};
  sim.step(cmds);
  const BodySensation b = sim.body_sensation(id);
  EXPECT_EQ(b.turn_count, 1);
  EXPECT_EQ(b.dash_count, 0);
  EXPECT_EQ(b.turn_neck_count, 1);
  EXPECT_DOUBLE_EQ(sim.state().players[id].body_deg, 30.0);
}

TEST(Simulation, MoveBeforeKickOffIsMirroredForTheRightSide) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId l = sim.add_player(Side::kLeft, "A");
  const PlayerId r = sim.add_player(Side::kRight, "B");
  std::vector<PlayerCommands> cmds{{r, {cmd::Move{{-10.0, 5.0}}}}, {l, {cmd::Move{{-20.0, -3.0}}}}};
  sim.step(cmds);
  EXPECT_EQ(sim.state().players[l].pos, (Vec2{-20.0, -3.0}));
  EXPECT_EQ(sim.state().players[r].pos, (Vec2{10.0, -5.0}));
  EXPECT_EQ(sim.body_sensation(r).move_count, 1);
  EXPECT_EQ(sim.state().time, 0);  // before_kick_off: the clock does not run
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn}));
  sim.step(cmds);
  EXPECT_EQ(sim.body_sensation(r).move_count, 1);  // no move during play_on
  EXPECT_EQ(sim.state().time, 1);
}

TEST(Simulation, CommandsApplyInPlayerOrderNotArrivalOrder) {
  // Two players kick the same ball with noise: the result depends only on player order.
  const MatchParams mp = make_params(false);
  auto run = [&](bool reversed) {
    Simulation sim(mp, 9);
    const PlayerId a = sim.add_player(Side::kLeft, "A");
    const PlayerId b = sim.add_player(Side::kRight, "B");
    sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn});
    WorldState w = sim.state();
    w.players[a].pos = {-0.5, 0.0};
    w.players[b].pos = {0.5, 0.0};
    w.players[b].body_deg = 180.0;
    w.ball.pos = {0.0, 0.0};
    sim.set_state(w);
    std::vector<PlayerCommands> cmds{{a, {cmd::Kick{80.0, 10.0}}}, {b, {cmd::Kick{50.0, -20.0}}}};
    if (reversed) std::swap(cmds[0], cmds[1]);
    sim.step(cmds);
    return sim.state_hash();
  };
  EXPECT_EQ(run(false), run(true));
}

TEST(Simulation, SayIsHeardNextCycleBySelfAndPlayersWithinAudioCutDist) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  const PlayerId b = sim.add_player(Side::kLeft, "A");
  const PlayerId far = sim.add_player(Side::kRight, "B");
  const PlayerId opp = sim.add_player(Side::kRight, "B");
  WorldState w = sim.state();
  w.players[a].pos = {0, 0};
  w.players[b].pos = {10, 0};
  w.players[far].pos = {51, 0};
  w.players[opp].pos = {0, 20};
  sim.set_state(w);
  std::vector<PlayerCommands> cmds{{a, {cmd::Say{"hello"}}}, {opp, {cmd::Say{"01234567890"}}}};  // 11 > say_msg_size
  sim.step(cmds);
  auto heard_a = sim.aural_sensations(a);
  ASSERT_EQ(heard_a.size(), 1u);
  EXPECT_EQ(heard_a[0].sender, AuralSensation::Sender::kSelf);
  EXPECT_EQ(heard_a[0].message, "hello");
  auto heard_b = sim.aural_sensations(b);
  ASSERT_EQ(heard_b.size(), 1u);
  EXPECT_EQ(heard_b[0].sender, AuralSensation::Sender::kTeammate);
  EXPECT_EQ(heard_b[0].unum, 1);
  EXPECT_DOUBLE_EQ(heard_b[0].dir_deg, 180.0);
  EXPECT_TRUE(sim.aural_sensations(far).empty());
  ASSERT_EQ(sim.aural_sensations(opp).size(), 1u);
  EXPECT_EQ(sim.aural_sensations(opp)[0].sender, AuralSensation::Sender::kOpponent);
  EXPECT_EQ(sim.body_sensation(a).say_count, 1);
  EXPECT_EQ(sim.body_sensation(opp).say_count, 0);
}

TEST(Simulation, HearCapacityIsOneMessagePerTeamPerCycle) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId l = sim.add_player(Side::kLeft, "A");
  std::vector<PlayerCommands> cmds;
  for (int i = 0; i < 3; ++i) cmds.push_back({sim.add_player(Side::kLeft, "A"), {cmd::Say{"x"}}});
  for (int i = 0; i < 2; ++i) cmds.push_back({sim.add_player(Side::kRight, "B"), {cmd::Say{"y"}}});
  sim.step(cmds);
  int our = 0, their = 0;
  for (const auto& h : sim.aural_sensations(l)) {
    our += h.sender == AuralSensation::Sender::kTeammate;
    their += h.sender == AuralSensation::Sender::kOpponent;
  }
  EXPECT_EQ(our, 1);
  EXPECT_EQ(their, 1);
}

TEST(Simulation, RefereeSaysPlayModeChanges) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn}));
  ASSERT_EQ(sim.aural_sensations(a).size(), 1u);
  EXPECT_EQ(sim.aural_sensations(a)[0].sender, AuralSensation::Sender::kReferee);
  EXPECT_EQ(sim.aural_sensations(a)[0].message, "play_on");
  ASSERT_EQ(sim.trainer_aural().size(), 1u);
  EXPECT_FALSE(sim.apply_trainer(trainer_cmd::MovePlayer{"Nobody", 1, {0, 0}, {}, {}}));
}

TEST(Simulation, AddPlayerRefusesFullTeamsAndTakenNumbers) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  sim.add_player(Side::kLeft, "A", 3);
  EXPECT_THROW(sim.add_player(Side::kLeft, "A", 3), std::invalid_argument);
  EXPECT_THROW(sim.add_player(Side::kLeft, "Other"), std::invalid_argument);
  EXPECT_THROW(sim.add_player(Side::kLeft, "A", 0, false, 99), std::invalid_argument);
  for (int i = 0; i < 10; ++i) sim.add_player(Side::kLeft, "A");
  EXPECT_THROW(sim.add_player(Side::kLeft, "A"), std::invalid_argument);
  EXPECT_EQ(sim.team_side("A"), Side::kLeft);
}

TEST(Simulation, SnapshotRestoresTheState) {
  const MatchParams mp = make_params(false);
  Simulation sim(mp, 4);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn});
  const WorldState snap = sim.state();
  const auto h0 = sim.state_hash();
  std::vector<PlayerCommands> cmds{{a, {cmd::Dash{100.0, 0.0}}}};
  sim.step(cmds);
  EXPECT_NE(sim.state_hash(), h0);
  sim.set_state(snap);
  EXPECT_EQ(sim.state_hash(), h0);
}

TEST(Simulation, BodySensationReportsSpeedRelativeToTheHead) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 4);
  const PlayerId a = sim.add_player(Side::kLeft, "A");
  WorldState w = sim.state();
  w.players[a].vel = {0.0, 0.456};
  w.players[a].body_deg = 30.0;
  w.players[a].neck_deg = 20.0;
  sim.set_state(w);
  const BodySensation b = sim.body_sensation(a);
  EXPECT_NEAR(b.speed_amount, 0.46, 1e-12);
  EXPECT_DOUBLE_EQ(b.speed_dir_deg, 40.0);
  EXPECT_DOUBLE_EQ(b.head_angle_deg, 20.0);
  EXPECT_DOUBLE_EQ(b.stamina, 8000.0);
  EXPECT_DOUBLE_EQ(b.capacity, 130600.0);
}

}  // namespace
}  // namespace minisim
