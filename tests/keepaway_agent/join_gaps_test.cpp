// Tests of the seeded join gaps and of the --join-cycles setting.
#include "keepaway_agent/join_gaps.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>
#include <stdexcept>

namespace keepaway {
namespace {

TEST(JoinGaps, AreOneToThreeAPureFunctionOfTheSeedAndCoverEveryArrangement) {
  EXPECT_EQ(join_gaps(7, 4), join_gaps(7, 4));
  EXPECT_EQ(join_gaps(7, 0).size(), 0u);
  std::array<int, 3> counts{};
  std::set<std::vector<int>> arrangements;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    const auto g = join_gaps(seed, 4);
    ASSERT_EQ(g.size(), 4u);
    for (int x : g) {
      ASSERT_GE(x, 1);
      ASSERT_LE(x, 3);
      ++counts[static_cast<std::size_t>(x - 1)];
    }
    arrangements.insert(g);
    // A longer draw starts with the shorter one, so a 3v2 match and a 4v3 match of one seed agree on the keepers.
    const auto longer = join_gaps(seed, 6);
    EXPECT_TRUE(std::equal(g.begin(), g.end(), longer.begin()));
  }
  EXPECT_EQ(arrangements.size(), 81u);  // all 3^4 arrangements of four gaps occur
  for (int c : counts) EXPECT_NEAR(c, 800, 120);
}

TEST(JoinGaps, MatchGapsAreSeededOrFixed) {
  EXPECT_EQ(match_join_gaps(kSeededJoinGaps, 9, 5), join_gaps(9, 5));
  EXPECT_EQ(match_join_gaps(2, 9, 3), (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(match_join_gaps(0, 9, 2), (std::vector<int>{0, 0}));
}

TEST(JoinGaps, ParsesTheSettingAndNamesBadValues) {
  EXPECT_EQ(parse_join_cycles("seeded"), kSeededJoinGaps);
  EXPECT_EQ(parse_join_cycles("0"), 0);
  EXPECT_EQ(parse_join_cycles("1000"), 1000);
  EXPECT_EQ(parse_join_cycles(join_cycles_name(kSeededJoinGaps)), kSeededJoinGaps);
  EXPECT_EQ(parse_join_cycles(join_cycles_name(17)), 17);
  for (const char* bad : {"", "-1", "1001", "many", "3.5", "99999"}) {
    try {
      parse_join_cycles(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace keepaway
