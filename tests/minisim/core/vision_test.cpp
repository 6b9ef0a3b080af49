// Visual sensation checked against rcssserver's rules: quantisation, view cone, visible_distance, far rules, periods.
#include <cmath>

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "minisim/core/fast_angle.hpp"
#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

using test::make_params;

/// The manual's formula: d' = Quantize(exp(Quantize(ln(d), q)), 0.1).
double manual_quant(double d, double q) { return std::rint(std::exp(std::rint(std::log(d) / q) * q) / 0.1) * 0.1; }

struct VisionFixture : ::testing::Test {
  MatchParams mp = make_params(true);
  Simulation sim{mp, 5};
  PlayerId self = sim.add_player(Side::kLeft, "Keepers");
  PlayerId other = sim.add_player(Side::kRight, "Takers");

  void place(Vec2 self_pos, double body, Vec2 other_pos, Vec2 ball) {
    WorldState w = sim.state();
    w.players[self].pos = self_pos;
    w.players[self].body_deg = body;
    w.players[self].neck_deg = 0.0;
    w.players[other].pos = other_pos;
    w.players[other].body_deg = 90.0;
    w.ball.pos = ball;
    sim.set_state(w);
  }
  VisualSensation see() {
    VisualSensation v;
    sim.visual_sensation(self, v);
    return v;
  }
};

TEST_F(VisionFixture, BallDistanceIsQuantisedLogarithmically) {
  place({0, 0}, 0.0, {0, 30}, {25.3, 0});
  const auto v = see();
  ASSERT_TRUE(v.ball);
  EXPECT_FALSE(v.ball->behind);
  EXPECT_NEAR(v.ball->dist, 24.5, 1e-9);  // exp(3.2) = 24.53 -> 24.5
  EXPECT_NEAR(v.ball->dist, manual_quant(25.3, 0.1), 1e-9);
  EXPECT_DOUBLE_EQ(v.ball->dir_deg, 0.0);
}

TEST_F(VisionFixture, LandmarkDistancesUseQuantizeStepL) {
  place({-10.0, 0.0}, 0.0, {0, 30}, {0, 20});
  const auto v = see();
  const auto fc = rcss::protocol::find_landmark("f c");
  ASSERT_TRUE(fc);
  bool found = false;
  for (const auto& l : v.landmarks) {
    if (l.id != *fc) continue;
    found = true;
    EXPECT_FALSE(l.behind);
    EXPECT_NEAR(l.dist, manual_quant(10.0, 0.01), 1e-9);
    EXPECT_DOUBLE_EQ(l.dir_deg, 0.0);
    ASSERT_TRUE(l.dist_chg);  // within unum_far_length 20: changes are always given
    EXPECT_DOUBLE_EQ(*l.dist_chg, 0.0);
  }
  EXPECT_TRUE(found);
}

TEST_F(VisionFixture, DirectionsAreRoundedToDegreesRelativeToTheHead) {
  place({0, 0}, 30.0, {0, 30}, {10.0 * std::cos(40.4 * M_PI / 180), 10.0 * std::sin(40.4 * M_PI / 180)});
  const auto v = see();
  ASSERT_TRUE(v.ball);
  EXPECT_DOUBLE_EQ(v.ball->dir_deg, 10.0);  // 40.4 - 30 = 10.4 -> 10
}

TEST_F(VisionFixture, ObjectsOutsideTheConeAreSeenOnlyWithinVisibleDistance) {
  // visible_angle 90 at normal width: the cone is +-45 degrees.
  place({0, 0}, 0.0, {-2.5, 0.0}, {-2.0, 0.5});
  auto v = see();
  ASSERT_TRUE(v.ball);
  EXPECT_TRUE(v.ball->behind);
  ASSERT_EQ(v.players.size(), 1u);
  EXPECT_TRUE(v.players[0].behind);
  EXPECT_TRUE(v.players[0].team.empty());
  EXPECT_EQ(v.players[0].unum, 0);

  place({0, 0}, 0.0, {-5.0, 0.0}, {0.0, -5.0});
  v = see();
  EXPECT_FALSE(v.ball);
  EXPECT_TRUE(v.players.empty());

  place({0, 0}, 0.0, {10.0, 9.6}, {10.0, -10.5});  // 43.8 deg inside, -46.4 deg outside
  v = see();
  EXPECT_FALSE(v.ball);
  ASSERT_EQ(v.players.size(), 1u);
  EXPECT_FALSE(v.players[0].behind);
}

TEST_F(VisionFixture, WideViewDoublesTheCone) {
  place({0, 0}, 0.0, {0, 30}, {10.0, -10.5});
  std::vector<PlayerCommands> cmds{{self, {cmd::ChangeView{ViewWidth::kWide, ViewQuality::kHigh}}}};
  sim.step(cmds);
  const auto v = see();
  EXPECT_TRUE(v.ball);
  EXPECT_EQ(sim.body_sensation(self).change_view_count, 1);
}

TEST_F(VisionFixture, ClosePlayersShowTeamNumberChangesBodyAndHead) {
  place({0, 0}, 0.0, {10.0, 0.0}, {0, 20});
  const auto v = see();
  ASSERT_EQ(v.players.size(), 1u);
  const auto& p = v.players[0];
  EXPECT_EQ(p.team, "Takers");
  EXPECT_EQ(p.unum, 1);
  ASSERT_TRUE(p.body_dir_deg);
  EXPECT_DOUBLE_EQ(*p.body_dir_deg, 90.0);
  EXPECT_DOUBLE_EQ(*p.head_dir_deg, 90.0);
  EXPECT_TRUE(p.dist_chg);
}

TEST_F(VisionFixture, FarPlayersLoseNumberThenTeam) {
  // Beyond team_too_far_length (60 m) neither team nor number; between 40 and 60 a number is never given.
  place({-30, 0}, 0.0, {35.0, 0.0}, {0, 30});
  auto v = see();
  ASSERT_EQ(v.players.size(), 1u);
  EXPECT_TRUE(v.players[0].team.empty());
  EXPECT_EQ(v.players[0].unum, 0);
  EXPECT_FALSE(v.players[0].body_dir_deg);
  int with_team = 0;
  for (int i = 0; i < 200; ++i) {
    place({-30, 0}, 0.0, {15.0, 0.0}, {0, 30});  // about 45 m: team with probability 0.75, number never
    v = see();
    ASSERT_EQ(v.players.size(), 1u);
    EXPECT_EQ(v.players[0].unum, 0);
    if (!v.players[0].team.empty()) ++with_team;
  }
  EXPECT_GT(with_team, 100);
  EXPECT_LT(with_team, 190);
}

TEST_F(VisionFixture, LowQualityGivesDirectionsOnly) {
  place({0, 0}, 0.0, {10, 0}, {5, 0});
  std::vector<PlayerCommands> cmds{{self, {cmd::ChangeView{ViewWidth::kNormal, ViewQuality::kLow}}}};
  sim.step(cmds);
  const auto v = see();
  EXPECT_FALSE(v.high_quality);
  ASSERT_TRUE(v.ball);
  EXPECT_DOUBLE_EQ(v.ball->dist, 0.0);
  EXPECT_FALSE(v.ball->dist_chg);
}

TEST_F(VisionFixture, OneLineIsSeenInsideThePitch) {
  place({0, 0}, 0.0, {10, 0}, {5, 0});
  const auto v = see();
  ASSERT_EQ(v.lines.size(), 1u);
  EXPECT_EQ(v.lines[0].which, 1);  // l r
  EXPECT_NEAR(v.lines[0].dist, manual_quant(52.5, 0.01), 1e-9);
}

int sees_in(Simulation& sim, PlayerId id, int cycles) {
  int n = 0;
  for (int i = 0; i < cycles; ++i) {
    sim.step({});
    n += sim.sees_due(id);
  }
  return n;
}

TEST(VisionTiming, SeePeriodsFollowViewWidthAndQuality) {
  const MatchParams mp = make_params(true);
  struct Case {
    ViewWidth w;
    ViewQuality q;
    int expected;
  };
  for (const Case c :
       {Case{ViewWidth::kNormal, ViewQuality::kHigh, 20}, Case{ViewWidth::kNarrow, ViewQuality::kHigh, 40},
        Case{ViewWidth::kWide, ViewQuality::kHigh, 10}, Case{ViewWidth::kNormal, ViewQuality::kLow, 40},
        Case{ViewWidth::kWide, ViewQuality::kLow, 20}}) {
    Simulation sim(mp, 1);
    const PlayerId id = sim.add_player(Side::kLeft, "A");
    std::vector<PlayerCommands> cmds{{id, {cmd::ChangeView{c.w, c.q}}}};
    sim.step(cmds);
    EXPECT_EQ(sees_in(sim, id, 30), c.expected) << static_cast<int>(c.w) << "/" << static_cast<int>(c.q);
  }
}

TEST(VisionTiming, NormalHighGivesTwoSeesInThreeCycles) {
  const MatchParams mp = make_params(true);
  Simulation sim(mp, 1);
  const PlayerId id = sim.add_player(Side::kLeft, "A");
  for (int k = 0; k < 5; ++k) EXPECT_EQ(sees_in(sim, id, 3), 2);
}

}  // namespace
}  // namespace minisim

namespace minisim {
namespace {

TEST(FastAngle, MatchesAtan2WellWithinItsErrorBound) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-120.0, 120.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng), y = u(rng);
    const double exact = std::atan2(y, x) * 180.0 / std::numbers::pi;
    worst = std::max(worst, std::fabs(fast_atan2_deg(y, x) - exact));
  }
  for (const auto& [y, x] : {std::pair{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}, {1.0, 1.0}, {-1.0, -1.0}})
    worst = std::max(worst, std::fabs(fast_atan2_deg(y, x) - std::atan2(y, x) * 180.0 / std::numbers::pi));
  EXPECT_LT(worst, kFastAtanErrorDeg / 100.0);
  EXPECT_EQ(fast_atan2_deg(0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace minisim
