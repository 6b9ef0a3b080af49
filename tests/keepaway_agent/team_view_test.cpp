// Tests of the get-open point (5 x 5 grid, 15 % border, congestion, pass cone) and the pass-cone rule.
#include "keepaway_agent/team_view.hpp"

#include <gtest/gtest.h>

namespace keepaway {
namespace {

TEST(PassCone, BlocksOnlyInsideTheConeAndBetweenTheEnds) {
  const Vec2 from{0, 0}, to{10, 0};
  EXPECT_TRUE(pass_cone_blocked(from, to, {{5, 1.4}}));   // 1.4 < 0.3 x 5
  EXPECT_FALSE(pass_cone_blocked(from, to, {{5, 1.6}}));  // 1.6 > 1.5
  EXPECT_FALSE(pass_cone_blocked(from, to, {{-1, 0}}));   // behind the passer
  EXPECT_FALSE(pass_cone_blocked(from, to, {{11, 0}}));   // beyond the receiver
  EXPECT_FALSE(pass_cone_blocked(from, to, {}));
}

TEST(GetOpen, PicksTheLeastCongestedGridPointWithAnOpenCone) {
  Region r;  // 20 x 20 centred on the origin: grid x, y in {-7, -3.5, 0, 3.5, 7}
  // Everybody crowds the corner (7, 7); the far corner (-7, -7) is the least congested point.
  const std::vector<Vec2> others = {{7, 7}, {6, 6}, {5, 7}};
  const Vec2 p = get_open_point(r, {6, 6}, others, {});
  EXPECT_DOUBLE_EQ(p.x, -7.0);
  EXPECT_DOUBLE_EQ(p.y, -7.0);
  // A taker in the cone from the ball at (6,6) to (-7,-7) rules that point out.
  const Vec2 q = get_open_point(r, {6, 6}, others, {{0, 0}});
  EXPECT_FALSE(q.x == -7.0 && q.y == -7.0);
  EXPECT_FALSE(pass_cone_blocked({6, 6}, q, {{0, 0}}));
  // The grid follows the region's size: 30 x 10 has x in +-10.5, y in +-3.5.
  Region big;
  big.length_m = 30;
  big.width_m = 10;
  const Vec2 b = get_open_point(big, {10, 3}, {{10, 3}}, {});
  EXPECT_DOUBLE_EQ(b.x, -10.5);
  EXPECT_DOUBLE_EQ(b.y, -3.5);
}

}  // namespace
}  // namespace keepaway
