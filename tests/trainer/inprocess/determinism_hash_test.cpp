// Determinism against committed values (as Box2D's determinism test does): fixed-seed in-process matches must give
// these fingerprints of the server state and every agent's beliefs after every turn, and these .kwy logs, on the
// typed path and on the text path alike. A change that alters a match on purpose updates the values (print them with
// build/bin/speed_fingerprint SEED TURNS); one that should not, fails here.
#include <gtest/gtest.h>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "tests/support/match_fingerprint.hpp"

namespace trainer::inprocess {
namespace {

struct Fingerprint {
  std::uint64_t turns_hash = 0, kwy_hash = 0;
  std::size_t episodes = 0;
};

Fingerprint fingerprint(std::uint64_t seed, long turns, bool typed, int join_cycles, const std::string& policy) {
  MatchOptions o;
  o.setup.seed = seed;
  o.typed_messages = typed;
  o.join_cycles = join_cycles;
  if (!policy.empty()) o.keeper_policy = [policy](int unum) { return keepaway::make_policy(policy, 3, 2, unum); };
  InProcessMatch m(std::move(o));
  ka::test::Fnv f;
  for (long t = 0; t < turns; ++t) {
    m.advance();
    ka::test::add_turn(f, m);
  }
  ka::test::Fnv k;
  k.text(m.kwy_text());
  return {f.h, k.h, m.episodes().size()};
}

struct Case {
  std::uint64_t seed;
  int join_cycles;
  std::string policy;
  std::uint64_t turns_hash, kwy_hash;
  std::size_t episodes;
};

TEST(DeterminismHashes, FixedSeedsGiveTheCommittedFingerprintsOnBothPaths) {
  const std::vector<Case> cases{
      {42, 0, "", 0x7c68f1c87dd4ca23ULL, 0xeaa462953c6c5840ULL, 22},
      {7, keepaway::kSeededJoinGaps, "", 0x681416c88ad2a2f3ULL, 0xfc34e12f992ae271ULL, 23},
      {3, keepaway::kSeededJoinGaps, "random", 0xbcdf5040b9cefc0aULL, 0x97d43dbf7b3293aeULL, 54},
  };
  for (const Case& c : cases) {
    const Fingerprint typed = fingerprint(c.seed, 3000, true, c.join_cycles, c.policy);
    const Fingerprint text = fingerprint(c.seed, 3000, false, c.join_cycles, c.policy);
    EXPECT_EQ(typed.turns_hash, text.turns_hash) << "seed " << c.seed;
    EXPECT_EQ(typed.kwy_hash, text.kwy_hash) << "seed " << c.seed;
    if (typed.turns_hash != c.turns_hash || typed.kwy_hash != c.kwy_hash) {
      std::printf("seed %llu now gives: turns 0x%016llxULL, kwy 0x%016llxULL, %zu episodes\n",
                  static_cast<unsigned long long>(c.seed), static_cast<unsigned long long>(typed.turns_hash),
                  static_cast<unsigned long long>(typed.kwy_hash), typed.episodes);
    }
    EXPECT_EQ(typed.turns_hash, c.turns_hash) << "seed " << c.seed;
    EXPECT_EQ(typed.kwy_hash, c.kwy_hash) << "seed " << c.seed;
    EXPECT_EQ(typed.episodes, c.episodes) << "seed " << c.seed;
  }
}

}  // namespace
}  // namespace trainer::inprocess
