// Tests of the parameter tables: rcssserver 15.0.1's key set and defaults, setting and printing values.
#include "rcss_client/protocol/params.hpp"

#include <gtest/gtest.h>

namespace rcss::protocol {
namespace {

TEST(ServerParams, Rcssserver15DefaultsThatKeepawayDependsOn) {
  const ServerParams p;
  EXPECT_EQ(server_param_table().size(), 188u);
  EXPECT_EQ(player_param_table().size(), 29u);
  EXPECT_DOUBLE_EQ(p.min_dash_power, -100.0);
  EXPECT_DOUBLE_EQ(p.back_dash_rate, 0.6);
  EXPECT_DOUBLE_EQ(p.dash_angle_step, 45.0);
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.94);
  EXPECT_EQ(p.port, 6000);
  EXPECT_EQ(p.coach_port, 6001);
  EXPECT_EQ(p.olcoach_port, 6002);
  EXPECT_FALSE(p.synch_mode);
  EXPECT_EQ(p.say_msg_size, 10);
}

TEST(ServerParams, SetAndPrint) {
  ServerParams p;
  EXPECT_FALSE(set_param(p, "visible_angle", "360").has_value());
  EXPECT_DOUBLE_EQ(p.visible_angle, 360.0);
  EXPECT_FALSE(set_param(p, "synch_mode", "true").has_value());
  EXPECT_TRUE(p.synch_mode);
  EXPECT_FALSE(set_param(p, "keepaway_log_dir", "\"./logs\"").has_value());
  EXPECT_EQ(p.keepaway_log_dir, "./logs");
  EXPECT_EQ(set_param(p, "no_such_param", "1"), SetParamError::kUnknownName);
  EXPECT_EQ(set_param(p, "port", "60.5"), SetParamError::kBadValue);
  EXPECT_EQ(set_param(p, "ball_decay", "nan"), SetParamError::kBadValue);
  EXPECT_EQ(param_text(p, *find_server_param("keepaway_log_dir")), "\"./logs\"");
  EXPECT_EQ(param_text(p, *find_server_param("synch_mode")), "1");
  EXPECT_EQ(param_text(p, *find_server_param("kick_power_rate")), "0.027");
  EXPECT_EQ(format_number(130600.0), "130600");
}

}  // namespace
}  // namespace rcss::protocol
