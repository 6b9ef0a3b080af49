// The golden test of the typed path: in-process players that get their sees and sense_bodies as decoded records
// play exactly the match they play when every message is text: every record equals the decoder's reading of its
// text, and every datagram every player sends, and the .kwy log, are the same, cycle for cycle.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "rcss_client/protocol/decoder.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace trainer::inprocess {
namespace {

/// What one match showed: per player, every datagram it sent (with the time of the message it answered).
struct Transcript {
  std::vector<std::vector<std::string>> sent;
  std::string kwy;
  long typed = 0, text = 0, mismatches = 0, sees = 0, bodies = 0;
};

Transcript play(std::uint64_t seed, bool typed, const std::string& policy, int turns) {
  MatchOptions o;
  o.setup.seed = seed;
  o.join_cycles = keepaway::kSeededJoinGaps;
  o.typed_messages = typed;
  if (!policy.empty()) {
    o.keeper_policy = [policy](int unum) { return keepaway::make_policy(policy, 3, 2, unum); };
  }
  Transcript t;
  t.sent.resize(5);
  rcss::protocol::MessageDecoder decoder;
  rcss::protocol::Message decoded;
  o.on_delivery = [&](int player, std::string_view text, const rcss::protocol::Message* record,
                      const std::vector<std::string>& sent) {
    if (record != nullptr) {
      ++t.typed;
      // The record must be what the agent would have decoded from the text, every field bit for bit.
      if (decoder.decode(text, decoded) || decoded.index() != record->index()) {
        ++t.mismatches;
      } else if (const auto* see = std::get_if<rcss::protocol::See>(record)) {
        if (!(*see == std::get<rcss::protocol::See>(decoded))) ++t.mismatches;
        ++t.sees;
      } else if (const auto* body = std::get_if<rcss::protocol::SenseBody>(record)) {
        if (!(*body == std::get<rcss::protocol::SenseBody>(decoded))) ++t.mismatches;
        ++t.bodies;
      } else {
        ++t.mismatches;  // no other kind is handed over as a record
      }
    } else {
      ++t.text;
    }
    auto& out = t.sent[static_cast<std::size_t>(player)];
    for (const auto& s : sent) out.push_back(s);
  };
  InProcessMatch m(std::move(o));
  for (int i = 0; i < turns; ++i) m.advance();
  t.kwy = m.kwy_text();
  return t;
}

TEST(TypedMessagesGolden, EveryDatagramAndTheKwyLogAsOverTheTextPath) {
  for (const std::uint64_t seed : {1u, 7u, 42u}) {
    for (const std::string policy : {"", "random", "nn:" KA_SOURCE_DIR "/policies/evolved_3v2.json"}) {
      const Transcript text = play(seed, false, policy, 2500);
      const Transcript typed = play(seed, true, policy, 2500);
      EXPECT_EQ(text.typed, 0);
      EXPECT_GT(typed.sees, 5000) << "sees handed over as records";
      EXPECT_GT(typed.bodies, 10000) << "sense_bodies handed over as records";
      EXPECT_EQ(typed.mismatches, 0) << "records that differ from the decoded text, seed " << seed << " " << policy;
      EXPECT_EQ(typed.typed + typed.text, text.text) << "messages delivered";
      EXPECT_FALSE(text.kwy.empty());
      EXPECT_EQ(typed.kwy, text.kwy) << "seed " << seed << " " << policy;
      for (std::size_t p = 0; p < 5; ++p) {
        ASSERT_EQ(typed.sent[p].size(), text.sent[p].size()) << "player " << p + 1 << " seed " << seed;
        EXPECT_EQ(typed.sent[p], text.sent[p]) << "player " << p + 1 << " seed " << seed << " " << policy;
      }
    }
  }
}

}  // namespace
}  // namespace trainer::inprocess
