// Tests of in-process Sarsa learning: a run repeats exactly from its seed, continues from its weight file, and refuses
// bad options and files before playing.
#include "trainer/inprocess/sarsa_learning.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "keepaway_agent/sarsa_weights_file.hpp"

namespace trainer::inprocess {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("ka_sarsa_learning_" + std::to_string(::getpid()) + "_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void remove_file(const fs::path& p) {
  fs::remove(p);
  fs::remove(p.string() + ".lock");
}

TEST(SarsaLearning, ARunRepeatsFromItsSeedAndContinuesFromItsFile) {
  const fs::path a = temp_file("a.json"), b = temp_file("b.json");
  remove_file(a);
  remove_file(b);
  SarsaLearning l;
  l.hours = 0.1;
  l.seed = 9;
  l.weights = a.string();
  const auto ea = learn_sarsa_in_process(l);
  l.weights = b.string();
  const auto eb = learn_sarsa_in_process(l);
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) EXPECT_EQ(ea[i].duration_s, eb[i].duration_s) << i;
  EXPECT_GE(ea.back().hours, 0.1);
  EXPECT_LT(ea[ea.size() - 2].hours, 0.1);
  EXPECT_EQ(slurp(a), slurp(b));
  const keepaway::SarsaWeightsFile f = keepaway::load_sarsa_file(a);
  ASSERT_EQ(f.tables.size(), 3u);
  long episodes = 0;
  for (const auto& t : f.tables) {
    EXPECT_GT(t.updates, 0);
    EXPECT_FALSE(t.indices.empty());
    episodes += t.episodes;
  }
  EXPECT_GE(episodes, static_cast<long>(ea.size()) - 1);
  // Continuing: the tables grow from where they were, and the run differs from a fresh one.
  const auto ec = learn_sarsa_in_process(l);
  const keepaway::SarsaWeightsFile g = keepaway::load_sarsa_file(b);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GT(g.tables[k].updates, f.tables[k].updates);
  bool differs = ec.size() != ea.size();
  for (std::size_t i = 0; !differs && i < ea.size(); ++i) differs = ec[i].duration_s != ea[i].duration_s;
  EXPECT_TRUE(differs);
  remove_file(a);
  remove_file(b);
}

TEST(SarsaLearning, BadOptionsAndFilesAreRefusedBeforePlay) {
  SarsaLearning l;
  l.weights = temp_file("bad.json").string();
  l.hours = 0.0;
  EXPECT_THROW(validate(l), std::invalid_argument);
  l.hours = 1.0;
  l.save_every_episodes = 0;
  EXPECT_THROW(validate(l), std::invalid_argument);
  l.save_every_episodes = 10;
  l.server_args = {"server::nonsense=1"};
  EXPECT_THROW(validate(l), std::invalid_argument);
  l.server_args.clear();
  std::ofstream(l.weights) << "{\"format\": \"keepaway-sarsa-weights\"";
  EXPECT_THROW(validate(l), keepaway::PolicyFileError);
  keepaway::save_sarsa_table(temp_file("4v3.json"), keepaway::classic_sarsa_file(4, 3),
                             keepaway::SarsaTable{1, 0, 0, {}, {}});
  l.weights = temp_file("4v3.json").string();
  EXPECT_THROW(validate(l), keepaway::PolicyFileError);  // 4v3 weights for a 3v2 match
  remove_file(temp_file("bad.json"));
  remove_file(temp_file("4v3.json"));
}

}  // namespace
}  // namespace trainer::inprocess
