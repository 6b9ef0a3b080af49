// Keepaway referee: start rules, reset slots, 'o' and 't' endings with the non-consecutive counter, the .kwy layout.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "minisim/core/episode_log.hpp"
#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

using test::add_keepaway_players;
using test::make_params;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct KeepawayFixture : ::testing::Test {
  MatchParams mp = make_params(true, true);
  Simulation sim{mp, 42};
  std::ostringstream log_text;
  void SetUp() override {
    sim.set_episode_log(std::make_shared<EpisodeLog>(log_text));
    add_keepaway_players(sim);
  }
  void start() { ASSERT_TRUE(sim.apply_trainer(trainer_cmd::Start{})); }
  void move_player(const char* team, int unum, Vec2 pos) {
    ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MovePlayer{team, unum, pos, {}, Vec2{}}));
  }
  void park_everyone_far() {
    for (int u = 1; u <= 3; ++u) move_player("Keepers", u, {5.0 + u, 5.0});
    for (int u = 1; u <= 2; ++u) move_player("Takers", u, {-5.0 - u, 5.0});
  }
};

TEST(KeepawayStart, RefusesToStartWithoutKeepersOrTakers) {
  const MatchParams mp = make_params(true, true);
  Simulation sim(mp, 1);
  EXPECT_EQ(sim.can_start(), StartStatus::kNoKeepers);
  EXPECT_FALSE(sim.apply_trainer(trainer_cmd::Start{}));
  EXPECT_EQ(sim.state().play_mode, PlayMode::kBeforeKickOff);
  sim.add_player(Side::kLeft, "K");
  EXPECT_EQ(sim.can_start(), StartStatus::kNoTakers);
  EXPECT_FALSE(sim.apply_trainer(trainer_cmd::ChangeMode{PlayMode::kPlayOn}));
  sim.add_player(Side::kRight, "T");
  EXPECT_EQ(sim.can_start(), StartStatus::kReady);
  EXPECT_TRUE(sim.apply_trainer(trainer_cmd::Start{}));
  EXPECT_EQ(sim.state().play_mode, PlayMode::kPlayOn);
}

TEST_F(KeepawayFixture, StartCountsPlayersWritesTheHeaderAndResetsTheField) {
  start();
  const WorldState& w = sim.state();
  EXPECT_EQ(w.keepaway.keepers, 3);
  EXPECT_EQ(w.keepaway.takers, 2);
  EXPECT_EQ(w.ball.pos, (Vec2{-6.0, -6.0}));
  EXPECT_EQ(w.ball.vel, (Vec2{}));
  // Keepers take the three corners (in turn from a random slot), each within 3 m inward; takers the fourth corner.
  int corners[3] = {0, 0, 0};
  for (const auto& p : w.players) {
    EXPECT_EQ(p.vel, (Vec2{}));
    EXPECT_DOUBLE_EQ(p.stamina, 8000.0);
    if (p.side == Side::kRight) {
      EXPECT_GE(p.pos.x, -10.0);
      EXPECT_LE(p.pos.x, -7.0);
      EXPECT_LE(p.pos.y, 10.0);
      EXPECT_GE(p.pos.y, 7.0);
      continue;
    }
    const bool right = p.pos.x > 0, bottom = p.pos.y > 0;
    EXPECT_GE(std::abs(p.pos.x), 7.0);
    EXPECT_LE(std::abs(p.pos.x), 10.0);
    EXPECT_GE(std::abs(p.pos.y), 7.0);
    EXPECT_LE(std::abs(p.pos.y), 10.0);
    ASSERT_FALSE(!right && bottom) << "no keeper in the takers' corner";
    ++corners[!right ? 0 : (bottom ? 2 : 1)];
  }
  EXPECT_EQ(corners[0], 1);
  EXPECT_EQ(corners[1], 1);
  EXPECT_EQ(corners[2], 1);
  EXPECT_EQ(log_text.str().rfind("# Keepers: 3\n# Takers:  2\n# Region:  20 x 20\n", 0), 0u);
  ASSERT_FALSE(sim.aural_sensations(0).empty());
  EXPECT_EQ(sim.aural_sensations(0).back().message, "play_on");
}

TEST_F(KeepawayFixture, BallLeavingTheRegionEndsTheEpisodeWithO) {
  start();
  park_everyone_far();
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{9.5, 0.0}, Vec2{1.0, 0.0}}));
  const StepEvents e1 = sim.step({});
  ASSERT_TRUE(e1.episode_end);
  EXPECT_EQ(e1.episode_end->reason, 'o');
  EXPECT_EQ(e1.episode_end->episode, 1);
  EXPECT_EQ(e1.episode_end->start, 0);
  EXPECT_EQ(e1.episode_end->end, 1);
  EXPECT_TRUE(e1.keepaway_reset);
  EXPECT_EQ(sim.state().ball.pos, (Vec2{-6.0, -6.0}));
  bool heard = false;
  for (const auto& h : sim.aural_sensations(0)) heard |= h.message == "training Keepaway 1";
  EXPECT_TRUE(heard);
  EXPECT_EQ(sim.state().play_mode, PlayMode::kPlayOn);
  EXPECT_NE(log_text.str().find("\n1\t0\t1\t1\to\n"), std::string::npos);
  // The region test is strict: exactly on the boundary is out.
  park_everyone_far();
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{0.0, -10.0}, Vec2{}}));
  const StepEvents e2 = sim.step({});
  ASSERT_TRUE(e2.episode_end);
  EXPECT_EQ(e2.episode_end->start, 1);
  EXPECT_EQ(e2.episode_end->end, 2);
  EXPECT_EQ(sim.episodes_ended(), 2);
}

TEST_F(KeepawayFixture, FourTakerCyclesEndTheEpisodeWithTEvenWhenNotConsecutive) {
  start();
  park_everyone_far();
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{0.0, 0.0}, Vec2{}}));
  move_player("Takers", 1, {0.9, 0.0});  // within 1.085 of the ball
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(sim.step({}).episode_end);
  EXPECT_EQ(sim.state().keepaway.takeover_count, 2);
  move_player("Takers", 1, {3.0, 0.0});  // nobody in range: the counter stays
  EXPECT_FALSE(sim.step({}).episode_end);
  EXPECT_EQ(sim.state().keepaway.takeover_count, 2);
  move_player("Takers", 1, {0.9, 0.0});
  move_player("Keepers", 1, {-0.9, 0.0});  // a keeper in range too: takers still count
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(sim.step({}).episode_end);
  EXPECT_EQ(sim.state().keepaway.takeover_count, 4);
  const StepEvents e = sim.step({});
  ASSERT_TRUE(e.episode_end);
  EXPECT_EQ(e.episode_end->reason, 't');
  EXPECT_EQ(e.episode_end->end, 6);
  EXPECT_EQ(sim.state().keepaway.takeover_count, 0);
}

TEST_F(KeepawayFixture, AKeeperAloneInRangeResetsTheCounter) {
  start();
  park_everyone_far();
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{0.0, 0.0}, Vec2{}}));
  move_player("Takers", 1, {0.9, 0.0});
  for (int i = 0; i < 3; ++i) sim.step({});
  EXPECT_EQ(sim.state().keepaway.takeover_count, 3);
  move_player("Takers", 1, {3.0, 0.0});
  move_player("Keepers", 2, {0.0, 0.9});
  sim.step({});
  EXPECT_EQ(sim.state().keepaway.takeover_count, 0);
}

TEST(EpisodeLog, LayoutIsByteIdenticalToRcssserver) {
  const std::string path = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/gt_v15.kwy";
  const std::string expected = read_file(path);
  ASSERT_FALSE(expected.empty()) << path;
  std::ostringstream out;
  EpisodeLog log(out);
  log.write_header(3, 2, 20.0, 20.0);
  std::istringstream in(expected);
  std::string line;
  int episodes = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int ep = 0, start = 0, end = 0, dur = 0;
    char reason = 0;
    ASSERT_TRUE(fields >> ep >> start >> end >> dur >> reason) << line;
    EXPECT_EQ(dur, end - start);
    log.write_episode(ep, start, end, reason);
    ++episodes;
  }
  EXPECT_GT(episodes, 10);
  EXPECT_EQ(out.str(), expected);
}

TEST(EpisodeLog, FileNameFollowsTheKeepawayLogParameters) {
  ServerParams sp;
  sp.keepaway_log_dir = "/tmp/logs";
  sp.keepaway_log_fixed = true;
  sp.keepaway_log_fixed_name = "kwy";
  EXPECT_EQ(keepaway_log_path(sp, "202601010000-"), "/tmp/logs/kwy.kwy");
  sp.keepaway_log_fixed = false;
  EXPECT_EQ(keepaway_log_path(sp, "202601010000-"), "/tmp/logs/202601010000-incomplete.kwy");
  sp.keepaway_log_dated = false;
  EXPECT_EQ(keepaway_log_path(sp, "202601010000-"), "/tmp/logs/incomplete.kwy");
}

}  // namespace
}  // namespace minisim

namespace minisim {
namespace {

/// Positions of every player after the episode-2 reset of a fresh keepaway match with base reseed `base` (none: off),
/// having first drawn `burn` numbers from the physics and referee streams (as a different episode 1 would).
std::vector<Vec2> positions_after_second_reset(std::optional<std::uint64_t> base, int burn) {
  const MatchParams mp = test::make_params(true, true);
  Simulation sim(mp, 42);
  sim.set_episode_reseed(base);
  test::add_keepaway_players(sim);
  EXPECT_TRUE(sim.apply_trainer(trainer_cmd::Start{}));
  for (int i = 0; i < burn; ++i) {
    sim.streams().physics();
    sim.streams().referee();
  }
  EXPECT_TRUE(sim.apply_trainer(trainer_cmd::MoveBall{{9.5, 0.0}, Vec2{1.0, 0.0}}));
  EXPECT_TRUE(sim.step({}).episode_end);
  std::vector<Vec2> out;
  for (const auto& p : sim.state().players) out.push_back(p.pos);
  return out;
}

TEST(KeepawayPairedEpisodes, AResetReseedsSoEpisodeKStartsTheSameWhateverCameBefore) {
  EXPECT_EQ(positions_after_second_reset(7, 0), positions_after_second_reset(7, 13));
  EXPECT_NE(positions_after_second_reset(7, 0), positions_after_second_reset(8, 0));
  // Off (rcssserver's behaviour): what came before changes the draw.
  EXPECT_NE(positions_after_second_reset(std::nullopt, 0), positions_after_second_reset(std::nullopt, 13));
}

}  // namespace
}  // namespace minisim
