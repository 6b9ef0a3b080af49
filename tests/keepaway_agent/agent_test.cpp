// Tests of the keepaway player (agent and client cycle) over a loopback: a classic keeper's received datagrams in,
// commands and (done) out.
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

/// A keepaway player over a loopback channel; `server` is the other end.
struct LoopbackPlayer {
  explicit LoopbackPlayer(AgentConfig cfg, std::unique_ptr<Policy> policy)
      : ends(rcss::client::make_loopback_pair()),
        player(*ends.first, std::move(cfg), std::move(policy), std::mt19937_64(1),
               std::make_shared<spdlog::logger>("t")) {}
  /// Hands `text` to the player; returns what it sent in answer.
  std::vector<std::string> feed(const std::string& text) {
    ends.second->send(text);
    player.client.poll();
    std::vector<std::string> out;
    for (std::string d; ends.second->try_receive(d);) out.push_back(d);
    return out;
  }
  std::pair<std::unique_ptr<rcss::client::DatagramChannel>, std::unique_ptr<rcss::client::DatagramChannel>> ends;
  KeepawayPlayer player;
};

TEST(KeepawayAgent, AnswersEveryThinkWithDoneAndDecodesEverything) {
  const auto msgs = received("ut_keeper1_proxy.txt");
  ASSERT_GT(msgs.size(), 1000u);
  AgentConfig cfg;
  cfg.version = 12;
  LoopbackPlayer p(cfg, make_policy("hand", 3, 2, 1));
  EXPECT_EQ(p.player.client.init_text(), "(init keepers (version 12))");
  long thinks = 0, dones = 0, kicks = 0, says = 0;
  for (const auto& m : msgs) {
    if (m == "(think)") ++thinks;
    for (const auto& d : p.feed(m)) {
      if (d == "(done)") ++dones;
      if (d.find("(kick ") != std::string::npos) ++kicks;
      if (d.find("(say \"") != std::string::npos) ++says;
    }
  }
  const auto& client = p.player.client;
  EXPECT_TRUE(client.connected());
  EXPECT_TRUE(client.synchronous());
  EXPECT_EQ(client.stats().decode_errors, 0);
  EXPECT_EQ(dones, thinks);
  EXPECT_GT(p.player.agent.stats().episodes, 3);  // the referee's "training Keepaway 1" resets were seen
  EXPECT_GT(kicks, 10);                           // it had the ball and decided
  EXPECT_GT(says, thinks / 2);                    // it shared the ball whenever it knew where it was
  ASSERT_NE(p.player.agent.keeper(), nullptr);
  EXPECT_GT(p.player.agent.keeper()->stats().decisions, 0);
}

TEST(KeepawayAgent, CountsUndecodableDatagramsAndCarriesOn) {
  AgentConfig cfg;
  cfg.role = Role::kTaker;
  cfg.say = false;
  LoopbackPlayer p(cfg, nullptr);
  p.feed("(sense_body 1 (view_mode");
  p.feed("garbage");
  EXPECT_EQ(p.player.client.stats().decode_errors, 2);
  p.feed("(init r 2 before_kick_off)");
  EXPECT_TRUE(p.player.client.connected());
  EXPECT_EQ(p.player.client.world().self().unum, 2);
  const auto out = p.feed("(think)");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back(), "(done)");
  for (const auto& d : out) EXPECT_EQ(d.find("(say"), std::string::npos) << d;  // --no-say
  EXPECT_THROW(KeepawayAgent(AgentConfig{}, nullptr, std::mt19937_64(1), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace keepaway
