// minisim's synchronous cycle held to rcssserver 15.0.1 recordings of our agents (synch_offset 80 and 60): the kinds
// of message a player gets per cycle, in order (referee hears, sense_body, hears, see, think, sees after the think).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "minisim/server/server.hpp"

namespace {

using minisim::MatchParams;
using minisim::server::ClientId;
using minisim::server::ClientKind;
using minisim::server::Server;
using minisim::server::ServerOptions;
namespace rp = rcss::protocol;

const std::string kDir = std::string(KA_TEST_DATA_DIR) + "/rcssserver15/our_agents/";

/// One letter per message kind: R referee hear, B sense_body, S own say heard (self), T a teammate's, O an
/// opponent's, V see, K think; '?' anything else a player gets in a cycle; empty for the set-up messages.
std::string kind_of(const std::string& text) {
  const auto head_end = text.find_first_of(" )");
  const std::string head = text.substr(1, head_end == std::string::npos ? std::string::npos : head_end - 1);
  if (head == "sense_body") return "B";
  if (head == "see") return "V";
  if (head == "think") return "K";
  if (head == "hear") {
    // (hear T referee ...), (hear T self "..."), (hear T DIR our N "..."), (hear T DIR opp "...")
    std::vector<std::string> w;
    std::size_t p = 0;
    while (w.size() < 4 && p < text.size()) {
      const auto q = text.find(' ', p);
      w.push_back(text.substr(p, q == std::string::npos ? std::string::npos : q - p));
      p = q == std::string::npos ? text.size() : q + 1;
    }
    if (w.size() > 2 && w[2] == "referee") return "R";
    if (w.size() > 2 && w[2] == "self") return "S";
    if (w.size() > 3 && w[3] == "our") return "T";
    if (w.size() > 3 && w[3] == "opp") return "O";
    return "?";
  }
  if (head == "init" || head == "server_param" || head == "player_param" || head == "player_type") return "";
  return "?";
}

/// Per cycle, from each sense_body to the next: the kinds in order. Referee hears sent in the step, before the
/// sense_body, open the cycle they precede ("RBSTOVK"). Kinds before the first sense_body go to `before`.
std::vector<std::string> cycle_patterns(const std::vector<std::string>& received, std::string* before = nullptr) {
  std::vector<std::string> cycles;
  std::string pending;  // kinds seen since the last sense_body
  bool started = false;
  for (const auto& text : received) {
    const std::string k = kind_of(text);
    if (k.empty()) continue;
    if (k != "B") {
      pending += k;
      continue;
    }
    std::string lead;
    while (!pending.empty() && pending.back() == 'R') {
      lead.insert(lead.begin(), 'R');
      pending.pop_back();
    }
    if (started)
      cycles.back() += pending;
    else if (before)
      *before = pending;
    started = true;
    cycles.push_back(lead + "B");
    pending.clear();
  }
  if (started) cycles.back() += pending;
  return cycles;
}

/// Where the cycle's see is: '-' none, 'b' before the think, 'a' after it (then the player has already answered).
char see_place(const std::string& cycle) {
  const auto v = cycle.find('V');
  if (v == std::string::npos) return '-';
  const auto k = cycle.find('K');
  return k != std::string::npos && v > k ? 'a' : 'b';
}

std::string see_places(const std::vector<std::string>& cycles) {
  std::string out;
  for (const auto& c : cycles) out += see_place(c);
  return out;
}

/// rcssserver's rules for one cycle of a v15 player (README, "Observed order"): referee hears only before the
/// sense_body, one sense_body, the own say first among the hears, at most one teammate's and one opponent's say
/// (hear_max 1), the says before the see and the think, at most one see and one think.
void expect_cycle_rules(const std::vector<std::string>& cycles, const std::string& what) {
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const std::string& c = cycles[i];
    const std::string ctx = what + " cycle " + std::to_string(i) + " '" + c + "'";
    const auto b = c.find('B');
    ASSERT_NE(b, std::string::npos) << ctx;
    EXPECT_EQ(c.find_first_not_of('R'), b) << ctx;
    EXPECT_EQ(c.find('R', b), std::string::npos) << ctx;
    EXPECT_EQ(c.find('?'), std::string::npos) << ctx;
    const std::string after = c.substr(b + 1);
    const auto count = [&](char k) { return std::count(after.begin(), after.end(), k); };
    EXPECT_EQ(count('B'), 0) << ctx;
    EXPECT_LE(count('S'), 1) << ctx;
    EXPECT_LE(count('T'), 1) << ctx;
    EXPECT_LE(count('O'), 1) << ctx;
    EXPECT_LE(count('V'), 1) << ctx;
    EXPECT_LE(count('K'), 1) << ctx;
    if (count('S')) {
      EXPECT_EQ(after.front(), 'S') << ctx;
    }
    const auto last_hear = after.find_last_of("STO");
    const auto first_other = after.find_first_of("VK");
    if (last_hear != std::string::npos && first_other != std::string::npos) {
      EXPECT_LT(last_hear, first_other) << ctx;
    }
  }
}

/// A player's received datagrams from a compact transcript ("< CYCLE TEXT" lines).
std::vector<std::string> recorded(const std::string& name) {
  std::ifstream in(kDir + name);
  EXPECT_TRUE(in) << name;
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("< ", 0) != 0) continue;
    const auto sp = line.find(' ', 2);
    if (sp != std::string::npos) out.push_back(line.substr(sp + 1));
  }
  return out;
}

class RecordingOutbox : public minisim::server::Outbox {
 public:
  void send(ClientId client, std::string_view text) override { sent[client].emplace_back(text); }
  void drop(ClientId) override {}
  std::map<ClientId, std::vector<std::string>> sent;
};

/// The classic set-up of scripts/lib_match.sh with keepaway_start=1 and the given synch_offset.
MatchParams classic_params(int synch_offset) {
  rp::ServerParams sp;
  sp.synch_mode = true;
  sp.keepaway = true;
  sp.keepaway_start = 1;
  sp.half_time = -1;
  sp.use_offside = false;
  sp.forbid_kick_off_offside = false;
  sp.drop_ball_time = 0;
  sp.stamina_inc_max = 3500;
  sp.synch_offset = synch_offset;
  sp.visible_angle = 360;
  sp.coach_w_referee = true;  // the harness's trainer is an offline coach
  return MatchParams::build(sp, rp::PlayerParams{}, 1);
}

/// What keeper 1 and taker 1 got from minisim in a run of the classic set-up.
struct SimRun {
  std::vector<std::string> keeper, taker;
};

/// Five fake v15 clients join minisim, 3 keepers after `keepers_after` thinks and 2 takers after `takers_after` (as
/// rcssserver takes new players while it waits for (done)); each answers every think with a say and (done). A trainer
/// (eye on, answering every think) is there from the start, so that the loop runs before the players come, as
/// rcssserver's does (minisim holds its loop while nobody who thinks is connected); at think `ball_out_at` it moves the
/// ball out of the region, which ends an episode in the next step. Virtual time: 100 ms per cycle.
SimRun run_minisim(int synch_offset, int keepers_after, int takers_after, int cycles, int ball_out_at) {
  const MatchParams params = classic_params(synch_offset);
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  const std::string nul(1, '\0');
  std::vector<ClientId> joined;
  std::int64_t now = 0;
  server.receive(ClientKind::kTrainer, 99, "(init (version 15))" + nul, now);
  server.receive(ClientKind::kTrainer, 99, "(eye on)" + nul, now);
  for (int think = 0; think <= cycles + takers_after; ++think) {
    auto join = [&](const std::string& team, ClientId first, ClientId count) {
      for (ClientId id = first; id < first + count; ++id) {
        server.receive(ClientKind::kPlayer, id, "(init " + team + " (version 15))" + nul, now);
        joined.push_back(id);
      }
    };
    if (think == keepers_after) join("keepers", 1, 3);
    if (think == takers_after) join("takers", 4, 2);
    if (think == ball_out_at) server.receive(ClientKind::kTrainer, 99, "(move (ball) 15 0)" + nul, now);
    for (ClientId id : joined)
      server.receive(ClientKind::kPlayer, id, "(say \"p" + std::to_string(id) + "\")(done)" + nul, now);
    server.receive(ClientKind::kTrainer, 99, "(done)" + nul, now);
    server.poll(now);
    now += 100;
  }
  return {out.sent[1], out.sent[4]};
}

int count_starting_with_r(const std::vector<std::string>& cycles) {
  return static_cast<int>(
      std::count_if(cycles.begin(), cycles.end(), [](const std::string& c) { return c[0] == 'R'; }));
}

struct Case {
  int offset;
  const char* keeper;
  const char* taker;
};

class SynchReplay : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    std::string before_k, before_t;
    rec_k_ = cycle_patterns(recorded(c.keeper), &before_k);
    rec_t_ = cycle_patterns(recorded(c.taker), &before_t);
    ASSERT_GT(rec_k_.size(), 150u);
    ASSERT_GT(rec_t_.size(), 150u);
    EXPECT_EQ(before_k, "");
    EXPECT_EQ(before_t, "");
    // rcssserver takes a player in while it waits for (done): at one of the thinks of the 3-cycle see period. The
    // phase whose sees fall as they did on rcssserver is the one to compare.
    const std::string rk = see_places(rec_k_), rt = see_places(rec_t_);
    std::string tried;
    for (int k = 1; k <= 3 && !found_; ++k)
      for (int t = k; t <= k + 2 && !found_; ++t) {
        SimRun run = run_minisim(c.offset, k, t, static_cast<int>(rec_k_.size()) + 5, kBallOutAt);
        auto pk = cycle_patterns(run.keeper), pt = cycle_patterns(run.taker, &sim_before_);
        tried += "\nminisim, keepers after " + std::to_string(k) + " thinks, takers after " + std::to_string(t) + ": " +
                 see_places(pk).substr(0, 30) + " / " + see_places(pt).substr(0, 30);
        if (pk.size() < rec_k_.size() || pt.size() < rec_t_.size()) continue;
        if (see_places(pk).substr(0, rk.size()) != rk || see_places(pt).substr(0, rt.size()) != rt) continue;
        found_ = true;
        sim_raw_ = std::move(run);
        sim_k_.assign(pk.begin(), pk.begin() + static_cast<long>(rec_k_.size()));
        sim_t_.assign(pt.begin(), pt.begin() + static_cast<long>(rec_t_.size()));
      }
    phases_ = "rcssserver keeper 1: " + rk.substr(0, 30) + "\nrcssserver taker 1:  " + rt.substr(0, 30) + tried;
  }

  static constexpr int kBallOutAt = 60;
  std::vector<std::string> rec_k_, rec_t_, sim_k_, sim_t_;
  SimRun sim_raw_;
  std::string sim_before_, phases_;
  bool found_ = false;
};

// The recordings obey rcssserver's per-cycle rules and show the offset's signature (sees after the think only with
// synch_offset 60); minisim, with its clients joining at the same see phase, puts every cycle's see where rcssserver
// put it (none, before or after the think) and obeys the same rules.
TEST_P(SynchReplay, SeesFallAsOnRcssserverAndTheCycleRulesHold) {
  const Case& c = GetParam();
  expect_cycle_rules(rec_k_, std::string("rcssserver ") + c.keeper);
  expect_cycle_rules(rec_t_, std::string("rcssserver ") + c.taker);
  EXPECT_EQ(see_places(rec_k_).find('a') != std::string::npos, c.offset == 60) << see_places(rec_k_);
  EXPECT_EQ(see_places(rec_t_).find('a') != std::string::npos, c.offset == 60) << see_places(rec_t_);
  ASSERT_TRUE(found_) << "no join phase makes minisim's sees fall as rcssserver's did\n" << phases_;
  EXPECT_EQ(sim_before_, "");
  expect_cycle_rules(sim_k_, "minisim keeper 1");
  expect_cycle_rules(sim_t_, "minisim taker 1");
  // once everybody says every cycle: the own say first, then one teammate's and one opponent's
  for (const auto* cycles : {&sim_k_, &sim_t_})
    for (std::size_t i = 5; i < cycles->size(); ++i) {
      const std::string& s = (*cycles)[i];
      const std::string after = s.substr(s.find('B') + 1);
      EXPECT_EQ(after.substr(0, 1), "S") << "minisim cycle " << i << " '" << s << "'";
      EXPECT_NE(after.find('T'), std::string::npos) << "minisim cycle " << i << " '" << s << "'";
      EXPECT_NE(after.find('O'), std::string::npos) << "minisim cycle " << i << " '" << s << "'";
    }
}

// An episode reset: the referee's "training Keepaway 1" comes in the step, before that cycle's sense_body, on both
// servers (rcssserver: every reset of the recording; minisim: the trainer's ball out of the region).
TEST_P(SynchReplay, EpisodeResetHearBeforeTheSenseBody) {
  ASSERT_TRUE(found_) << phases_;
  EXPECT_GE(count_starting_with_r(rec_k_), 2);  // kick-off and at least one reset
  EXPECT_GE(count_starting_with_r(rec_t_), 2);
  const auto reset = static_cast<std::size_t>(kBallOutAt) + 2;  // moved after think 60, out in the next step
  bool seen = false;
  for (std::size_t i = reset - 4; i < reset + 4 && i < sim_k_.size(); ++i) seen = seen || sim_k_[i][0] == 'R';
  EXPECT_TRUE(seen) << "minisim keeper 1 got no referee hear before a sense_body near cycle " << reset;
}

/// True when `received` holds (hear 0 referee play_on) followed by a sense_body, with only referee hears between.
bool play_on_before_sense_body(const std::vector<std::string>& received) {
  for (std::size_t i = 0; i < received.size(); ++i) {
    if (received[i] != "(hear 0 referee play_on)") continue;
    for (std::size_t j = i + 1; j < received.size(); ++j) {
      const std::string k = kind_of(received[j]);
      if (k == "B") return true;
      if (k != "R") return false;
    }
  }
  return false;
}

// Kick-off: rcssserver's (hear 0 referee play_on) reaches every player, before the sense_body of that cycle, also the
// players that said something in the cycle before.
TEST_P(SynchReplay, KickOffHearReachesPlayersThatSay) {
  ASSERT_TRUE(found_) << phases_;
  const Case& c = GetParam();
  EXPECT_TRUE(play_on_before_sense_body(recorded(c.keeper)));
  EXPECT_TRUE(play_on_before_sense_body(recorded(c.taker)));
  EXPECT_TRUE(play_on_before_sense_body(sim_raw_.keeper)) << "minisim keeper 1 did not hear play_on";
  EXPECT_TRUE(play_on_before_sense_body(sim_raw_.taker)) << "minisim taker 1 did not hear play_on";
}

INSTANTIATE_TEST_SUITE_P(Recordings, SynchReplay,
                         ::testing::Values(Case{80, "offset80_keeper1.txt", "offset80_taker1.txt"},
                                           Case{60, "offset60_keeper1.txt", "offset60_taker1.txt"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return "SynchOffset" + std::to_string(info.param.offset);
                         });

}  // namespace
