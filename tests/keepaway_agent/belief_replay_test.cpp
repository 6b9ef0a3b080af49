// Offline replay: keeper 1's and taker 1's recorded rcssserver 15.0.1 datagrams fed to the world model (with the
// teammates' says fused as KeepawayAgent fuses them), its belief at each (think) held to the game log's truth.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "keepaway_agent/belief_errors.hpp"
#include "keepaway_agent/say_codec.hpp"
#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/protocol/sexpr.hpp"
#include "tests/rcss_client/world/transcript_replay.hpp"

namespace keepaway {
namespace {

namespace proto = rcss::protocol;
using rcss::client::WorldModel;

const std::string kDir = std::string(KA_TEST_DATA_DIR) + "/rcssserver15/our_agents/";

using rcss::client::test::apply_sent;

struct Replay {
  std::vector<BeliefLine> beliefs;  ///< one per (think)
  int decode_errors = 0;
  int reports_taken = 0;
};

/// Replays a compact transcript ("< CYCLE TEXT" received, "> CYCLE TEXT" sent) through a world model.
Replay replay(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  Replay r;
  std::unique_ptr<WorldModel> wm;
  proto::MessageDecoder decoder;
  proto::Message msg;
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(' ', 2);
    if (line.size() < 4 || sp == std::string::npos) continue;
    const std::string_view body = std::string_view(line).substr(sp + 1);
    if (line[0] == '>') {
      if (body.rfind("(init ", 0) == 0) {
        std::istringstream is{std::string(body.substr(6))};
        std::string team;
        is >> team;
        wm = std::make_unique<WorldModel>(team);
      } else if (wm && body != "(done)") {
        apply_sent(*wm, body);
      }
      continue;
    }
    if (!wm) continue;
    if (decoder.decode(body, msg)) {
      ++r.decode_errors;
      continue;
    }
    if (std::holds_alternative<proto::Think>(msg)) {
      r.beliefs.push_back(belief_of(*wm));
      continue;
    }
    wm->on_message(msg);
    if (const auto* h = std::get_if<proto::Hear>(&msg)) {
      if (const auto report = teammate_report(*h)) r.reports_taken += wm->on_teammate_report(*report);
    }
  }
  return r;
}

proto::GameLog load_log(const std::string& name) {
  proto::GameLogReader reader;
  proto::GameLog log;
  const auto err = reader.read_file(kDir + name, log);
  EXPECT_FALSE(err) << err->to_string();
  return log;
}

/// Bounds on median and p90 (m) per kind: about twice the figures measured on these recordings (in the comments),
/// so a broken localiser, ball filter or player tracker fails them.
struct Bounds {
  double self_median, self_p90, ball_median, ball_p90, others_median, others_p90;
};

void check(const char* name, const BeliefErrors& e, const Bounds& b) {
  const auto self = summarize(e.overall("self"));
  const auto ball = summarize(e.overall("ball"));
  const auto others = summarize(e.overall("others"));
  std::printf(
      "%-16s self n=%3zu median=%.3f p90=%.3f | ball n=%3zu median=%.3f p90=%.3f | others n=%3zu median=%.3f "
      "p90=%.3f\n",
      name, self.count, self.median, self.p90, ball.count, ball.median, ball.p90, others.count, others.median,
      others.p90);
  EXPECT_GT(self.count, 140u);
  EXPECT_GT(ball.count, 140u);
  EXPECT_GT(others.count, 500u);
  EXPECT_LT(self.median, b.self_median);
  EXPECT_LT(self.p90, b.self_p90);
  EXPECT_LT(ball.median, b.ball_median);
  EXPECT_LT(ball.p90, b.ball_p90);
  EXPECT_LT(others.median, b.others_median);
  EXPECT_LT(others.p90, b.others_p90);
}

BeliefErrors replay_against(const std::string& transcript, const proto::GameLog& log) {
  const Replay r = replay(kDir + transcript);
  EXPECT_EQ(r.decode_errors, 0) << transcript;
  EXPECT_GT(r.beliefs.size(), 160u) << transcript;  // one decision per (think)
  BeliefErrors e;
  e.add(log, r.beliefs);
  return e;
}

// Measured with the world model of this commit (median/p90, m), offsets 80 | 60:
//   keeper 1: self 0.019/0.035 | 0.020/0.042, ball 0.080/0.351 | 0.082/0.235, others 0.351/0.752 | 0.459/0.816
//   taker 1:  self 0.022/0.060 | 0.024/0.056, ball 0.099/0.287 | 0.143/1.432, others 0.169/0.622 | 0.326/0.691
// (the takers' ball p90 comes from the few cycles after a keeper's kick; with 151 decisions it is a noisy figure).
constexpr Bounds kKeeper{0.05, 0.09, 0.18, 0.8, 0.9, 1.6};
constexpr Bounds kTaker{0.05, 0.12, 0.3, 2.5, 0.7, 1.4};

TEST(BeliefReplay, Keeper1Offset80) {
  check("keeper1 o80", replay_against("offset80_keeper1.txt", load_log("offset80.rcg")), kKeeper);
}
TEST(BeliefReplay, Taker1Offset80) {
  check("taker1 o80", replay_against("offset80_taker1.txt", load_log("offset80.rcg")), kTaker);
}
TEST(BeliefReplay, Keeper1Offset60) {
  check("keeper1 o60", replay_against("offset60_keeper1.txt", load_log("offset60.rcg")), kKeeper);
}
TEST(BeliefReplay, Taker1Offset60) {
  check("taker1 o60", replay_against("offset60_taker1.txt", load_log("offset60.rcg")), kTaker);
}

// The replay reproduces what the agent believed live (the belief lines it logged while recording): the harness feeds
// the model as the agent did. Loose, so that improvements of the world model do not break it.
TEST(BeliefReplay, AgreesWithTheBeliefsLoggedLive) {
  const Replay r = replay(kDir + "offset80_keeper1.txt");
  std::ifstream in(kDir + "offset80_keeper1_beliefs.txt");
  const auto live = read_belief_log(in, "offset80_keeper1_beliefs.txt");
  ASSERT_EQ(live.size(), r.beliefs.size());
  std::vector<double> self_diff;
  for (std::size_t i = 0; i < live.size(); ++i) {
    EXPECT_EQ(live[i].time, r.beliefs[i].time) << i;
    self_diff.push_back(live[i].self_pos.dist(r.beliefs[i].self_pos));
  }
  EXPECT_LT(quantile(self_diff, 0.5), 0.05);
}

}  // namespace
}  // namespace keepaway
