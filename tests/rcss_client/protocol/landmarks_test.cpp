// Tests of the landmark table: counts, unique names, positions from rcssserver's field layout, lookups.
#include "rcss_client/protocol/landmarks.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace rcss::protocol {
namespace {

TEST(Landmarks, CountsAndUniqueNames) {
  const auto table = landmarks();
  ASSERT_EQ(table.size(), 55u);
  std::set<std::string_view> names;
  int goals = 0;
  for (const auto& l : table) {
    names.insert(l.name);
    goals += l.is_goal ? 1 : 0;
  }
  EXPECT_EQ(names.size(), 55u);
  EXPECT_EQ(goals, 2);
}

TEST(Landmarks, EveryNameFindsItself) {
  const auto table = landmarks();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto id = find_landmark(table[i].name);
    ASSERT_TRUE(id.has_value()) << table[i].name;
    EXPECT_EQ(*id, i);
    EXPECT_EQ(&landmark(*id), &table[i]);
  }
}

TEST(Landmarks, PositionsMatchRcssserver) {
  struct Row {
    const char* name;
    double x, y;
  };
  const Row rows[] = {
      {"f c", 0, 0},           {"f c t", 0, -34},      {"f c b", 0, 34},
      {"f l t", -52.5, -34},   {"f r b", 52.5, 34},    {"f p l t", -36, -20.16},
      {"f p r c", 36, 0},      {"f p r b", 36, 20.16}, {"f g l t", -52.5, -7.01},
      {"f g r b", 52.5, 7.01}, {"f t 0", 0, -39},      {"f t l 50", -50, -39},
      {"f t r 10", 10, -39},   {"f b 0", 0, 39},       {"f b r 50", 50, 39},
      {"f b l 30", -30, 39},   {"f l 0", -57.5, 0},    {"f l t 30", -57.5, -30},
      {"f l b 10", -57.5, 10}, {"f r 0", 57.5, 0},     {"f r t 20", 57.5, -20},
      {"f r b 30", 57.5, 30},  {"g l", -52.5, 0},      {"g r", 52.5, 0},
  };
  for (const auto& r : rows) {
    const auto id = find_landmark(r.name);
    ASSERT_TRUE(id.has_value()) << r.name;
    EXPECT_DOUBLE_EQ(landmark(*id).pos.x, r.x) << r.name;
    EXPECT_DOUBLE_EQ(landmark(*id).pos.y, r.y) << r.name;
  }
  EXPECT_TRUE(landmark(kGoalLeft).is_goal);
  EXPECT_EQ(landmark(kGoalRight).name, "g r");
}

TEST(Landmarks, UnknownNamesAreRefused) {
  for (const char* bad : {"", "f", "f x", "f t l 60", "f t  l 10", "g c", "f t r 10 ", "f p l tt", "l t"})
    EXPECT_FALSE(find_landmark(bad).has_value()) << bad;
  EXPECT_FALSE(find_landmark_key(0).has_value());
}

TEST(Landmarks, FlagsAreSymmetric) {
  // Every flag mirrored in x (l <-> r) and in y (t <-> b) is another flag.
  for (const auto& l : landmarks()) {
    bool mx = false, my = false;
    for (const auto& o : landmarks()) {
      mx |= o.pos == Vec2{-l.pos.x, l.pos.y};
      my |= o.pos == Vec2{l.pos.x, -l.pos.y};
    }
    EXPECT_TRUE(mx && my) << l.name;
  }
}

TEST(Landmarks, Lines) {
  const auto lines = field_lines();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].name, "l l");
  EXPECT_DOUBLE_EQ(lines[0].a.x, -52.5);
  EXPECT_TRUE(lines[1].vertical);
  EXPECT_EQ(lines[2].name, "l t");
  EXPECT_DOUBLE_EQ(lines[2].a.y, -34.0);
  EXPECT_DOUBLE_EQ(lines[3].b.y, 34.0);
  EXPECT_FALSE(lines[3].vertical);
}

}  // namespace
}  // namespace rcss::protocol
