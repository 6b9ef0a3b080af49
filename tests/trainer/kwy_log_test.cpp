// Tests of the .kwy reader on rcssserver's own logs and on malformed or half-written text.
#include "trainer/kwy_log.hpp"

#include <gtest/gtest.h>

namespace trainer {
namespace {

TEST(KwyLog, ReadsRcssserverLog) {
  const auto log = read_kwy(std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/gt_v15.kwy");
  ASSERT_TRUE(log.has_value());
  EXPECT_TRUE(log->errors.empty());
  ASSERT_GE(log->episodes.size(), 19u);
  EXPECT_EQ(log->episodes[0].episode, 1);
  EXPECT_EQ(log->episodes[0].duration_cycles, 13);
  EXPECT_EQ(log->episodes[0].end_reason, 'o');
  EXPECT_EQ(log->episodes[4].start_cycle, 74);
  EXPECT_EQ(log->episodes[4].end_cycle, 102);
  EXPECT_EQ(log->episodes[4].duration_cycles, 28);
  EXPECT_EQ(log->episodes[4].end_reason, 't');
  for (std::size_t i = 1; i < log->episodes.size(); ++i) {
    EXPECT_EQ(log->episodes[i].start_cycle, log->episodes[i - 1].end_cycle);
  }
}

TEST(KwyLog, IgnoresAPartialLastLineAndReportsGarbage) {
  const auto log =
      parse_kwy("# Keepers: 3\n1\t0\t13\t13\to\nnonsense here\n2\t13\t28\t15\tx\n3\t28\t49\t21\to\n4\t49\t7");
  ASSERT_EQ(log.episodes.size(), 2u);
  EXPECT_EQ(log.episodes[1].episode, 3);
  EXPECT_EQ(log.errors.size(), 2u);
  EXPECT_FALSE(read_kwy("/nonexistent/x.kwy").has_value());
}

}  // namespace
}  // namespace trainer
