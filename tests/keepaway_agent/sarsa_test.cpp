// Tests of the Sarsa(lambda) keepers: tile coding of constructed states, the hashing, an update worked by hand,
// eligibility traces, weight files (round trip, merging saves, corrupt and foreign files) and the policy's hooks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/sarsa_learner.hpp"
#include "keepaway_agent/sarsa_policy.hpp"
#include "keepaway_agent/sarsa_weights_file.hpp"
#include "keepaway_agent/tile_coding.hpp"
#include "rcss_client/protocol/splitmix64.hpp"

namespace keepaway {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("ka_sarsa_" + std::to_string(::getpid()) + "_" + name);
}

TEST(TileCoding, ClassicWidthsAreTheListedOnesFor3v2) {
  EXPECT_THAT(classic_tile_widths(3, 2), ElementsAre(2, 2, 3, 2, 3, 2, 3, 3, 3, 4, 4, 10, 10));
  EXPECT_EQ(classic_tile_widths(4, 3).size(), 19u);
  EXPECT_EQ(classic_tile_widths(2, 1).size(), 7u);
  EXPECT_THROW(classic_tile_widths(1, 1), std::invalid_argument);
}

TEST(TileCoding, TileOfEachTilingHoldsTheValueAndStartsAtItsOffset) {
  for (double x : {-3.7, 0.0, 0.01, 1.0, 1.99, 2.0, 17.3}) {
    const auto q = static_cast<std::int64_t>(std::floor(x / 2.0 * 32));
    for (int j = 0; j < 32; ++j) {
      const std::int64_t c = tile_coordinate(x, 2.0, 32, j);
      EXPECT_LE(c, q) << x << " " << j;
      EXPECT_GT(c + 32, q) << x << " " << j;
      EXPECT_EQ(((c - j) % 32 + 32) % 32, 0) << x << " " << j;
    }
  }
}

TEST(TileCoding, StatesShareOneTilingLessPerThirtySecondOfAWidth) {
  const TileCoder coder({{2.0}, 32, 1u << 20, 1});
  std::vector<std::uint32_t> a(32), b(32);
  const double base = 0.3;
  coder.active_tiles(std::vector<double>{base}, 0, a);
  for (int steps : {0, 1, 8, 16, 31, 32, 40}) {
    coder.active_tiles(std::vector<double>{base + steps * 2.0 / 32}, 0, b);
    int shared = 0;
    for (int j = 0; j < 32; ++j) shared += a[static_cast<std::size_t>(j)] == b[static_cast<std::size_t>(j)];
    EXPECT_EQ(shared, std::max(0, 32 - steps)) << steps;
  }
}

TEST(TileCoding, ActionsAndVariablesHaveTilesOfTheirOwn) {
  const TileCoder coder({{2.0, 2.0}, 32, 1u << 20, 3});
  std::set<std::uint32_t> all;
  std::vector<std::uint32_t> t(64);
  for (int a = 0; a < 3; ++a) {
    coder.active_tiles(std::vector<double>{1.0, 1.0}, a, t);
    all.insert(t.begin(), t.end());
  }
  EXPECT_EQ(all.size(), 3u * 64u);  // the same values in two variables and three actions: 192 distinct tiles
}

TEST(TileCoding, HashIsTheDocumentedSplitMixChain) {
  using rcss::protocol::splitmix64;
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(splitmix64(3) ^ 1) ^ 7) ^ static_cast<std::uint64_t>(-5));
  EXPECT_EQ(tile_index(3, 1, 7, -5, 1u << 20), h % (1u << 20));
  EXPECT_LT(tile_index(12, 2, 31, 123456, 1000), 1000u);
  // Saved weight files depend on it: a change of the hash must change kSarsaHash too.
  EXPECT_EQ(tile_index(0, 0, 0, 0, 1u << 20), splitmix64(splitmix64(splitmix64(splitmix64(0)))) % (1u << 20));
  EXPECT_EQ(kSarsaHash, "splitmix64-chain-v1");
}

TEST(TileCoding, BadStatesAreRefused) {
  const TileCoder coder({{2.0, 2.0}, 4, 64, 2});
  std::vector<std::uint32_t> t(8);
  EXPECT_THROW(coder.active_tiles(std::vector<double>{1.0}, 0, t), std::invalid_argument);
  EXPECT_THROW(coder.active_tiles(std::vector<double>{1.0, NAN}, 0, t), std::invalid_argument);
  EXPECT_THROW(coder.active_tiles(std::vector<double>{1.0, 1.0}, 2, t), std::invalid_argument);
  EXPECT_THROW(TileCoder({{2.0, 0.0}, 4, 64, 2}), std::invalid_argument);
}

// Two actions, one variable of width 1 with 2 tilings: s = 0.2 and s' = 5.0 share no tile.
SarsaLearner hand_learner(double lambda) {
  SarsaParams p;
  p.alpha = 0.5;
  p.epsilon = 0.0;
  p.lambda = lambda;
  return SarsaLearner({{1.0}, 2, 1u << 20, 2}, p);
}

TEST(Sarsa, OneUpdateWorkedByHand) {
  SarsaLearner l = hand_learner(0.0);
  std::mt19937_64 rng(1);
  const std::vector<double> s{0.2}, s2{5.0};
  const int a = l.start_episode(s, rng, true);
  const int a2 = l.step(3.0, s2, rng, true);
  // delta = 3 + Q(s', a2) - Q(s, a) = 3; each of a's 2 tiles at s moves by alpha / 2 x delta = 0.75, so Q(s, a) = 1.5.
  EXPECT_DOUBLE_EQ(l.values(s)[static_cast<std::size_t>(a)], 1.5);
  EXPECT_DOUBLE_EQ(l.values(s)[static_cast<std::size_t>(1 - a)], 0.0);
  EXPECT_DOUBLE_EQ(l.values(s2)[static_cast<std::size_t>(a2)], 0.0);
  // The end: delta = 2 - Q(s', a2) = 2, so Q(s', a2) = 2 x 0.5 = 1.0.
  l.end_episode(2.0, true);
  EXPECT_DOUBLE_EQ(l.values(s2)[static_cast<std::size_t>(a2)], 1.0);
  EXPECT_EQ(l.updates(), 2);
  // Greedy play takes the better action now, and a second visit learns from the new values: Q(s, a) = 1.5 + 0.5 x
  // (4 + Q(s', a2) - 1.5) = 3.25.
  EXPECT_EQ(l.start_episode(s, rng, false), a);
  l.end_episode(0.0, false);
  EXPECT_EQ(l.updates(), 2);
  EXPECT_EQ(l.start_episode(s, rng, true), a);
  EXPECT_EQ(l.step(4.0, s2, rng, true), a2);
  EXPECT_DOUBLE_EQ(l.values(s)[static_cast<std::size_t>(a)], 3.25);
}

TEST(Sarsa, TracesAreReplacingAndDecayByGammaLambda) {
  SarsaLearner l = hand_learner(0.5);
  std::mt19937_64 rng(2);
  const std::vector<double> s{0.2}, s2{5.0}, s3{9.0};
  const int a = l.start_episode(s, rng, true);
  std::vector<std::uint32_t> ts(2), ts2(2), ts2_other(2);
  l.coder().active_tiles(s, a, ts);
  for (auto f : ts) EXPECT_DOUBLE_EQ(l.trace(f), 1.0);
  EXPECT_EQ(l.traced().size(), 2u);
  const int a2 = l.step(1.0, s2, rng, true);
  for (auto f : ts) EXPECT_DOUBLE_EQ(l.trace(f), 0.5);  // gamma x lambda
  l.coder().active_tiles(s2, a2, ts2);
  l.coder().active_tiles(s2, 1 - a2, ts2_other);
  for (auto f : ts2) EXPECT_DOUBLE_EQ(l.trace(f), 1.0);
  for (auto f : ts2_other) EXPECT_DOUBLE_EQ(l.trace(f), 0.0);
  // With lambda 0.5 the second update reaches the first state's tiles at half strength: delta 1 + 0 - 0 at (s2, a2),
  // so (s, a) gains 0.25 x 1 x 0.5 per tile on top of its first 0.25 x 1.
  (void)l.step(1.0, s3, rng, true);
  EXPECT_DOUBLE_EQ(l.values(s)[static_cast<std::size_t>(a)], 2 * (0.25 + 0.125));
  // A revisit replaces a trace with 1 rather than adding to it.
  (void)l.step(0.0, s, rng, true);
  for (std::uint32_t f : l.traced()) EXPECT_LE(l.trace(f), 1.0);
  // Traces under min_trace are dropped: after 7 halvings 1/128 < 0.01.
  for (int i = 0; i < 8; ++i) (void)l.step(0.0, std::vector<double>{100.0 + 10 * i}, rng, true);
  for (auto f : ts2) EXPECT_DOUBLE_EQ(l.trace(f), 0.0);
}

TEST(Sarsa, LambdaZeroKeepsOnlyTheCurrentTiles) {
  SarsaLearner l = hand_learner(0.0);
  std::mt19937_64 rng(3);
  (void)l.start_episode(std::vector<double>{0.2}, rng, true);
  (void)l.step(1.0, std::vector<double>{5.0}, rng, true);
  EXPECT_EQ(l.traced().size(), 2u);
}

TEST(Sarsa, ExploresOnlyWhileLearningAndBreaksTiesAtRandom) {
  SarsaParams p;
  p.epsilon = 1.0;
  SarsaLearner l({{1.0}, 2, 1u << 10, 3}, p);
  std::mt19937_64 rng(4);
  std::vector<int> count(3);
  for (int i = 0; i < 3000; ++i) {
    ++count[static_cast<std::size_t>(l.start_episode(std::vector<double>{0.5}, rng, false))];  // all Q = 0: ties
    l.end_episode(0.0, false);
  }
  for (int c : count) EXPECT_GT(c, 850);
  // A clear best action is always taken when not learning, even with epsilon 1.
  std::vector<double> w(1u << 10, 0.0);
  std::vector<std::uint32_t> t(2);
  l.coder().active_tiles(std::vector<double>{0.5}, 2, t);
  for (auto f : t) w[f] = 1.0;
  l.set_weights(w);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(l.start_episode(std::vector<double>{0.5}, rng, false), 2);
    l.end_episode(0.0, false);
  }
  int explored = 0;
  for (int i = 0; i < 300; ++i) {
    explored += l.start_episode(std::vector<double>{0.5}, rng, true) != 2;
    l.end_episode(0.0, false);
  }
  EXPECT_GT(explored, 150);  // epsilon 1: two in three choices are another action
}

TEST(SarsaFile, SavesMergeTablesAndRoundTripExactly) {
  const auto path = temp_file("merge.json");
  std::filesystem::remove(path);
  const SarsaWeightsFile header = classic_sarsa_file(3, 2);
  std::vector<double> w(header.layout.memory, 0.0);
  w[5] = 0.1 + 0.2;
  w[77777] = -1e-300;
  w[header.layout.memory - 1] = 12345.678901234567;
  save_sarsa_table(path, header, make_sarsa_table(2, 10, 20, w));
  w[5] = 7.0;
  save_sarsa_table(path, header, make_sarsa_table(1, 3, 4, w));
  const SarsaWeightsFile f = load_sarsa_file(path);
  ASSERT_EQ(f.tables.size(), 2u);
  EXPECT_EQ(f.layout, header.layout);
  EXPECT_EQ(f.params, header.params);
  ASSERT_NE(find_table(f, 2), nullptr);
  const auto w2 = dense_weights(*find_table(f, 2), f.layout.memory);
  EXPECT_EQ(w2[5], 0.1 + 0.2);
  EXPECT_EQ(w2[77777], -1e-300);
  EXPECT_EQ(w2[header.layout.memory - 1], 12345.678901234567);
  EXPECT_EQ(find_table(f, 1)->values.front(), 7.0);
  EXPECT_EQ(find_table(f, 2)->episodes, 10);
  EXPECT_EQ(find_table(f, 2)->updates, 20);
  EXPECT_EQ(parse_sarsa_json(sarsa_to_json(f), "again"), f);
  // Replacing keeper 1's table keeps keeper 2's.
  save_sarsa_table(path, header, make_sarsa_table(1, 4, 5, std::vector<double>(header.layout.memory, 0.0)));
  const SarsaWeightsFile g = load_sarsa_file(path);
  EXPECT_TRUE(find_table(g, 1)->indices.empty());
  EXPECT_EQ(*find_table(g, 2), *find_table(f, 2));
  // A file of another layout is not overwritten.
  EXPECT_THROW(
      save_sarsa_table(path, classic_sarsa_file(4, 3), make_sarsa_table(1, 0, 0, std::vector<double>(1u << 20))),
      PolicyFileError);
  EXPECT_EQ(load_sarsa_file(path), g);
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + ".lock");
}

struct CorruptCase {
  std::string name;
  std::string text;
  std::string fault;
};

std::string valid_text() {
  SarsaWeightsFile f = classic_sarsa_file(3, 2);
  f.tables.push_back({1, 2, 3, {4, 9}, {0.5, -0.25}});
  return sarsa_to_json(f);
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SarsaFile, CorruptFilesNameTheirFault) {
  const std::string ok = valid_text();
  EXPECT_NO_THROW(parse_sarsa_json(ok, "ok"));
  const std::vector<CorruptCase> cases = {
      {"truncated", ok.substr(0, ok.size() / 2), "not valid JSON"},
      {"policy file", R"({"format": "keepaway-policy"})", "use nn:FILE"},
      {"version", replaced(ok, "\"format_version\":1", "\"format_version\":2"), "format_version 2 is not supported"},
      {"hash", replaced(ok, kSarsaHash.data(), "tiles2-unh"), "tile_coding.hash"},
      {"widths", replaced(ok, "\"widths\":[2.0,", "\"widths\":["), "tile_coding.widths: expected 13"},
      {"negative width", replaced(ok, "\"widths\":[2.0,", "\"widths\":[-2.0,"), "must be positive"},
      {"actions", replaced(ok, "\"actions\":3", "\"actions\":2"), "tile_coding.actions"},
      {"index range", replaced(ok, "\"indices\":[4,9]", "\"indices\":[4,1048576]"), "indices[1]"},
      {"not ascending", replaced(ok, "\"indices\":[4,9]", "\"indices\":[9,4]"), "strictly ascending"},
      {"lengths", replaced(ok, "\"values\":[0.5,-0.25]", "\"values\":[0.5]"), "same length"},
      {"value", replaced(ok, "\"values\":[0.5,-0.25]", "\"values\":[0.5,\"x\"]"), "values[1]: expected a number"},
      {"uniform", replaced(ok, "\"uniform\":1", "\"uniform\":4"), "tables[0].uniform"},
      {"alpha", replaced(ok, "\"alpha\":0.125", "\"alpha\":-1"), "alpha"},
      {"no tables", replaced(ok, "\"tables\"", "\"tablez\""), "tables: missing"},
  };
  for (const auto& c : cases) {
    try {
      (void)parse_sarsa_json(c.text, "w.json");
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const PolicyFileError& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.fault)) << c.name;
      EXPECT_THAT(e.what(), HasSubstr("w.json")) << c.name;
    }
  }
  SarsaWeightsFile twice = classic_sarsa_file(3, 2);
  twice.tables = {{1, 0, 0, {}, {}}, {1, 0, 0, {}, {}}};
  EXPECT_THROW(parse_sarsa_json(sarsa_to_json(twice), "t"), PolicyFileError);
}

TEST(SarsaPolicyTest, GreedyPlayNeedsItsTableAndTheRightSize) {
  const auto path = temp_file("greedy.json");
  std::filesystem::remove(path);
  PolicyOptions greedy;
  EXPECT_THROW(make_policy("sarsa:" + path.string(), 3, 2, 1, greedy), PolicyFileError);  // no file
  save_sarsa_table(path, classic_sarsa_file(3, 2), make_sarsa_table(1, 0, 0, std::vector<double>(1u << 20)));
  EXPECT_EQ(make_policy("sarsa:" + path.string(), 3, 2, 1, greedy)->name(), "sarsa:" + path.string());
  EXPECT_THROW(make_policy("sarsa:" + path.string(), 3, 2, 2, greedy), PolicyFileError);  // no table for keeper 2
  EXPECT_THROW(make_policy("sarsa:" + path.string(), 4, 3, 1, greedy), PolicyFileError);  // a 3v2 file
  PolicyOptions learn;
  learn.learn = true;
  EXPECT_NO_THROW(make_policy("sarsa:" + path.string(), 3, 2, 2, learn));  // a learner starts its table
  EXPECT_THROW(make_policy("hand", 3, 2, 1, learn), std::invalid_argument);
  std::ofstream(path) << "{";
  EXPECT_THROW(make_policy("sarsa:" + path.string(), 3, 2, 1, learn), PolicyFileError);  // corrupt, even to learn
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + ".lock");
}

TEST(SarsaPolicyTest, LearnsThroughTheHooksAndSavesAtFlushAndEveryNEpisodes) {
  const auto path = temp_file("hooks.json");
  std::filesystem::remove(path);
  PolicyOptions learn;
  learn.learn = true;
  learn.save_every_episodes = 2;
  std::mt19937_64 rng(5);
  std::vector<double> s(13, 3.0), s2(13, 9.0);
  {
    SarsaPolicy p(path, 3, 2, 3, learn);
    (void)p.choose(s, rng);
    p.on_step_reward(1.5);
    (void)p.choose(s2, rng);
    p.on_episode_end(0.7);
    EXPECT_FALSE(std::filesystem::exists(path));  // one episode of two
    (void)p.choose(s, rng);
    p.on_episode_end(2.0);
    ASSERT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(find_table(load_sarsa_file(path), 3)->episodes, 2);
    EXPECT_EQ(find_table(load_sarsa_file(path), 3)->updates, 3);
    (void)p.choose(s, rng);
    p.on_episode_end(1.0);
    p.flush();
    EXPECT_EQ(find_table(load_sarsa_file(path), 3)->episodes, 3);
    EXPECT_EQ(p.learner().updates(), 4);
  }
  // Loading continues from the saved table: the greedy values are the learned ones.
  SarsaPolicy q(path, 3, 2, 3, PolicyOptions{});
  EXPECT_EQ(q.episodes(), 3);
  EXPECT_GT(q.learner().values(s)[0] + q.learner().values(s)[1] + q.learner().values(s)[2], 0.0);
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + ".lock");
}

}  // namespace
}  // namespace keepaway
