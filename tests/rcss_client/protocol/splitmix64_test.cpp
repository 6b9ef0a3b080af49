// splitmix64 against the reference sequence of Vigna's splitmix64.c from state 0.
#include "rcss_client/protocol/splitmix64.hpp"

#include <gtest/gtest.h>

namespace rcss::protocol {
namespace {

TEST(SplitMix64, ReproducesTheReferenceSequence) {
  std::uint64_t state = 0;
  const std::uint64_t expected[] = {0xe220a8397b1dcdafULL, 0x6e789e6aa1b965f4ULL, 0x06c45d188009454fULL};
  for (const std::uint64_t e : expected) {
    EXPECT_EQ(splitmix64(state), e);
    state += kSplitMix64Increment;
  }
  static_assert(splitmix64(0) == 0xe220a8397b1dcdafULL, "usable in constant expressions");
}

}  // namespace
}  // namespace rcss::protocol
