// keepaway_player's command line: --help, the printed join gaps, and bad values named with exit 2 before any
// network traffic.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "tests/support/process_support.hpp"

namespace {

using PlayerRun = ka::test::ProgramRun;

PlayerRun player(const std::vector<std::string>& args) {
  std::vector<std::string> argv{std::string(KA_BIN_DIR) + "/keepaway_player"};
  argv.insert(argv.end(), args.begin(), args.end());
  return ka::test::run_program(argv, std::chrono::seconds(20));
}

TEST(KeepawayPlayerCli, PrintsTheJoinGapsOfASeed) {
  const PlayerRun r = player({"--print-join-gaps", "123", "4"});
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream in(r.output);
  std::vector<int> gaps;
  for (int g; in >> g;) gaps.push_back(g);
  EXPECT_EQ(gaps, keepaway::join_gaps(123, 4));
  EXPECT_EQ(player({"--print-join-gaps", "123", "65"}).status, 2);
  EXPECT_EQ(player({"--print-join-gaps", "123"}).status, 2);
}

TEST(KeepawayPlayerCli, BadValuesAreNamedAndExitTwo) {
  EXPECT_EQ(player({"--help"}).status, 0);
  for (const auto& bad : std::vector<std::vector<std::string>>{{"--max-cycles", "-7"},
                                                               {"--signal-join", "file"},
                                                               {"--signal-join", "file:0"},
                                                               {"--role", "goalie"},
                                                               {"--log-level", "loud"},
                                                               {"--policy", "nn:/nonexistent.json"},
                                                               {"--policy", "sarsa:/nonexistent.json"},
                                                               {"--learn", "--policy=hand"},
                                                               {"--save-every", "0"}}) {
    const PlayerRun r = player(bad);
    EXPECT_EQ(r.status, 2) << bad[0] << " " << bad[1] << ": " << r.output;
    EXPECT_NE(r.output.find(bad[0]), std::string::npos) << r.output;
  }
}

}  // namespace
