// Tests of the say codec.
#include "keepaway_agent/say_codec.hpp"

#include <gtest/gtest.h>

namespace keepaway {
namespace {

TEST(SayCodec, RoundTripWithinResolution) {
  const SayInfo in{{-7.31, 4.02}, {1.25, -0.4}, {9.99, -9.5}, 3, true};
  const std::string s = encode_say(in);
  ASSERT_EQ(s.size(), kSayLength);
  for (char c : s) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c))) << s;
  const auto out = decode_say(s);
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR(out->ball_pos.x, -7.31, 0.02);
  EXPECT_NEAR(out->ball_pos.y, 4.02, 0.02);
  EXPECT_NEAR(out->ball_vel.x, 1.25, 0.05);
  EXPECT_NEAR(out->ball_vel.y, -0.4, 0.05);
  EXPECT_NEAR(out->self_pos.x, 9.99, 0.13);  // 488 levels over 120 m
  EXPECT_NEAR(out->self_pos.y, -9.5, 0.09);  // 488 levels over 80 m
  EXPECT_EQ(out->ball_age, 3);
  EXPECT_TRUE(out->kicked);
  EXPECT_TRUE(decode_say("\"" + s + "\"").has_value());
  const auto fresh = decode_say(encode_say({{0, 0}, {0, 0}, {0, 0}, 0, false}));
  ASSERT_TRUE(fresh.has_value());
  EXPECT_EQ(fresh->ball_age, 0);
  EXPECT_FALSE(fresh->kicked);
}

TEST(SayCodec, ClampsAndRefusesForeignText) {
  const auto out = decode_say(encode_say({{100, -100}, {9, -9}, {0, 0}, 99, false}));
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->ball_age, kMaxSayBallAge);
  EXPECT_NEAR(out->ball_pos.x, 60.0, 1e-9);
  EXPECT_NEAR(out->ball_pos.y, -40.0, 1e-9);
  EXPECT_NEAR(out->ball_vel.x, 3.0, 1e-9);
  EXPECT_FALSE(decode_say("short").has_value());
  EXPECT_FALSE(decode_say("0123456789a").has_value());
  EXPECT_FALSE(decode_say("01234 6789").has_value());
  EXPECT_FALSE(decode_say("000000ZZZ0").has_value());  // speaker field beyond 488 x 488
}

}  // namespace
}  // namespace keepaway
