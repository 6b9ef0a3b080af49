// Tests of minisim's command line: rcssserver tokens, our flags, and a table of invalid arguments.
#include "minisim/server/server_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using minisim::server::parse_command_line;
using minisim::server::UsageError;

TEST(ServerConfig, TheKeepawayCommandLine) {
  const auto c = parse_command_line({"server::synch_mode=true",
                                     "server::keepaway=true",
                                     "server::keepaway_start=-1",
                                     "server::keepaway_log_dir=/tmp/k",
                                     "server::keepaway_log_fixed=true",
                                     "server::keepaway_log_fixed_name=kwy",
                                     "server::half_time=-1",
                                     "server::use_offside=false",
                                     "server::forbid_kick_off_offside=false",
                                     "server::stamina_inc_max=3500",
                                     "server::synch_offset=80",
                                     "server::visible_angle=360",
                                     "server::port=6400",
                                     "server::coach_port=6401",
                                     "server::olcoach_port=6402",
                                     "--max-episodes",
                                     "7",
                                     "--seed=42",
                                     "--bind",
                                     "0.0.0.0",
                                     "--log-level",
                                     "warn"});
  EXPECT_TRUE(c.server.synch_mode);
  EXPECT_TRUE(c.server.keepaway);
  EXPECT_EQ(c.server.keepaway_log_dir, "/tmp/k");
  EXPECT_DOUBLE_EQ(c.server.stamina_inc_max, 3500);
  EXPECT_DOUBLE_EQ(c.server.visible_angle, 360);
  EXPECT_EQ(c.server.port, 6400);
  EXPECT_EQ(c.server.olcoach_port, 6402);
  EXPECT_EQ(c.max_episodes, 7);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.bind_address, "0.0.0.0");
  EXPECT_EQ(c.log_level, "warn");
  EXPECT_FALSE(c.help);
}

TEST(ServerConfig, SeedFromRandomSeedToken) {
  EXPECT_EQ(parse_command_line({"server::random_seed=9"}).seed, 9u);
  EXPECT_FALSE(parse_command_line({"server::random_seed=-1"}).seed.has_value());
  EXPECT_TRUE(parse_command_line({"--help"}).help);
}

TEST(ServerConfig, InvalidArgumentsNameTheProblem) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"server::no_such_thing=1"}, "no_such_thing"},
      {{"player::bogus=1"}, "bogus"},
      {{"server::synch_mode=maybe"}, "synch_mode"},
      {{"server::port=70000"}, "port"},
      {{"server::port"}, "port"},
      {{"--max-episodes", "-3"}, "--max-episodes"},
      {{"--max-episodes"}, "--max-episodes"},
      {{"--seed", "abc"}, "--seed"},
      {{"--log-level", "loud"}, "--log-level"},
      {{"--frobnicate"}, "--frobnicate"},
  };
  for (const auto& [args, needle] : cases) {
    try {
      parse_command_line(args);
      ADD_FAILURE() << "accepted " << args[0];
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
}

TEST(ServerConfig, HelpListsTheParameters) {
  const std::string h = minisim::server::help_text();
  for (const char* name : {"--max-episodes", "keepaway_log_dir", "synch_offset", "visible_angle", "player_types"})
    EXPECT_NE(h.find(name), std::string::npos) << name;
}

}  // namespace
