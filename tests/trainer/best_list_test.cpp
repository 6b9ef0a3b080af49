// Tests of the best-list rules: seeded with the k best, entered only by strictly beating the minimum.
#include "trainer/best_list.hpp"

#include <gtest/gtest.h>

namespace trainer {
namespace {

Individual ind(std::uint64_t id, double fitness) {
  Individual i;
  i.id = id;
  i.fitness = fitness;
  return i;
}

std::vector<std::uint64_t> ids(const BestList& list) {
  std::vector<std::uint64_t> v;
  for (const auto& i : list.items()) v.push_back(i.id);
  return v;
}

TEST(BestList, SeededWithTheKBestSortedBestFirst) {
  BestList list(3);
  list.seed_from({ind(1, 5.0), ind(2, 9.0), ind(3, 1.0), ind(4, 7.0), ind(5, 9.0)});
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{2, 5, 4}));  // tie 9.0: lower id first
  EXPECT_DOUBLE_EQ(list.min_fitness(), 7.0);
  EXPECT_DOUBLE_EQ(list.max_fitness(), 9.0);
  EXPECT_TRUE(list.full());
}

TEST(BestList, EntersOnlyByStrictlyBeatingTheMinimum) {
  BestList list(3);
  list.seed_from({ind(1, 5.0), ind(2, 6.0), ind(3, 7.0)});
  EXPECT_FALSE(list.offer(ind(10, 4.0)));
  EXPECT_FALSE(list.offer(ind(11, 5.0)));  // equal to the minimum is not enough
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{3, 2, 1}));
  EXPECT_TRUE(list.offer(ind(12, 6.5)));  // drops the minimum (id 1)
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{3, 12, 2}));
  EXPECT_DOUBLE_EQ(list.min_fitness(), 6.0);
  EXPECT_TRUE(list.offer(ind(13, 100.0)));
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{13, 3, 12}));
  EXPECT_EQ(list.size(), 3u);
}

TEST(BestList, AMemberMeasuredAgainPoolsItsEpisodesInsteadOfACopy) {
  BestList list(3);
  Individual a = ind(1, 10.0);
  a.episodes = 50;
  list.seed_from({a, ind(2, 6.0), ind(3, 7.0)});
  Individual again = ind(1, 3.0);  // the same chromosome, another 50 episodes
  again.episodes = 50;
  EXPECT_TRUE(list.offer(again));
  EXPECT_EQ(list.size(), 3u);
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{3, 1, 2}));  // 7.0, then (10 + 3) / 2 = 6.5, then 6.0
  EXPECT_DOUBLE_EQ(list.items()[1].fitness, 6.5);
  EXPECT_EQ(list.items()[1].episodes, 100);
}

TEST(BestList, NotFullAcceptsAnything) {
  BestList list(4);
  EXPECT_TRUE(list.beats_minimum(-1.0));
  EXPECT_TRUE(list.offer(ind(1, 0.0)));
  EXPECT_TRUE(list.offer(ind(2, -3.0)));
  EXPECT_EQ(list.size(), 2u);
  EXPECT_DOUBLE_EQ(list.min_fitness(), -3.0);
  EXPECT_THROW(BestList(0), std::invalid_argument);
}

TEST(BestList, AssignSortsAndTruncates) {
  BestList list(2);
  list.assign({ind(1, 1.0), ind(2, 3.0), ind(3, 2.0)});
  EXPECT_EQ(ids(list), (std::vector<std::uint64_t>{2, 3}));
}

}  // namespace
}  // namespace trainer
