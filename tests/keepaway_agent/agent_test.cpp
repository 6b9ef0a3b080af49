// Tests of the transport-free agent: a classic keeper's received datagrams in, commands and (done) out.
#include "keepaway_agent/agent.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace keepaway {
namespace {

std::vector<std::string> received(const std::string& file) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth_ut/" + file);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 3 || line[0] != '<') continue;
    const auto sp = line.find(' ', 2);
    if (sp != std::string::npos) out.push_back(line.substr(sp + 1));
  }
  return out;
}

TEST(KeepawayAgent, AnswersEveryThinkWithDoneAndDecodesEverything) {
  const auto msgs = received("ut_keeper1_proxy.txt");
  ASSERT_GT(msgs.size(), 1000u);
  AgentConfig cfg;
  cfg.version = 12;
  KeepawayAgent agent(cfg, make_policy("hand", 3, 2, 1), std::mt19937_64(1), std::make_shared<spdlog::logger>("t"));
  EXPECT_EQ(agent.init_command(), "(init keepers (version 12))");
  std::vector<std::string> out;
  long thinks = 0, dones = 0, kicks = 0;
  for (const auto& m : msgs) {
    out.clear();
    agent.on_datagram(m, out);
    if (m == "(think)") ++thinks;
    for (const auto& d : out) {
      if (d == "(done)") ++dones;
      if (d.find("(kick ") != std::string::npos) ++kicks;
    }
  }
  EXPECT_TRUE(agent.initialised());
  EXPECT_TRUE(agent.synchronous());
  EXPECT_EQ(agent.stats().decode_errors, 0);
  EXPECT_EQ(dones, thinks);
  EXPECT_GT(agent.stats().episodes, 3);  // the referee's "training Keepaway 1" resets were seen
  EXPECT_GT(kicks, 10);                  // it had the ball and decided
  ASSERT_NE(agent.keeper(), nullptr);
  EXPECT_GT(agent.keeper()->stats().decisions, 0);
}

TEST(KeepawayAgent, CountsUndecodableDatagramsAndCarriesOn) {
  AgentConfig cfg;
  cfg.role = Role::kTaker;
  KeepawayAgent agent(cfg, nullptr, std::mt19937_64(1), nullptr);
  std::vector<std::string> out;
  agent.on_datagram("(sense_body 1 (view_mode", out);
  agent.on_datagram("garbage", out);
  EXPECT_EQ(agent.stats().decode_errors, 2);
  agent.on_datagram("(init r 2 before_kick_off)", out);
  EXPECT_TRUE(agent.initialised());
  EXPECT_EQ(agent.world().self().unum, 2);
  out.clear();
  agent.on_datagram("(think)", out);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back(), "(done)");
  EXPECT_THROW(KeepawayAgent(AgentConfig{}, nullptr, std::mt19937_64(1), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace keepaway
