// KeepawayEnv checks in the spirit of Gymnasium's env checker: sizes, reset/step contract, seeding determinism.
#include <gtest/gtest.h>

#include <random>

#include "trainer/inprocess/keepaway_env.hpp"

namespace trainer::inprocess {
namespace {

struct Trace {
  std::vector<std::vector<double>> observations;
  std::vector<double> rewards;
  bool terminated = false, truncated = false;
  bool operator==(const Trace&) const = default;
};

Trace play(KeepawayEnv& env, std::uint64_t seed, std::uint64_t action_seed, int max_steps = 400) {
  Trace t;
  std::mt19937_64 rng(action_seed);
  t.observations.push_back(env.reset(seed));
  for (int i = 0; i < max_steps; ++i) {
    const int a = std::uniform_int_distribution<int>(0, env.action_count() - 1)(rng);
    StepResult r = env.step(a);
    t.observations.push_back(r.observation);
    t.rewards.push_back(r.reward);
    if (r.terminated || r.truncated) {
      t.terminated = r.terminated;
      t.truncated = r.truncated;
      break;
    }
  }
  return t;
}

TEST(KeepawayEnv, DeclaredSizesMatchObservations) {
  KeepawayEnv env(EnvOptions{});
  EXPECT_EQ(env.action_count(), 3);
  EXPECT_EQ(env.observation_size(), 13);
  const Trace t = play(env, 4, 1);
  for (const auto& o : t.observations) EXPECT_EQ(static_cast<int>(o.size()), env.observation_size());
  EXPECT_TRUE(t.terminated || t.truncated);
  for (double r : t.rewards) EXPECT_GT(r, 0.0);  // time always passes between decisions
  EnvOptions four;
  four.setup.keepers = 4;
  four.setup.takers = 3;
  KeepawayEnv env43(four);
  EXPECT_EQ(env43.action_count(), 4);
  EXPECT_EQ(env43.observation_size(), 19);
  EXPECT_EQ(static_cast<int>(env43.reset(2).size()), 19);
}

TEST(KeepawayEnv, SameSeedSameTrajectory) {
  KeepawayEnv a(EnvOptions{}), b(EnvOptions{});
  const Trace ta = play(a, 9, 5);
  const Trace tb = play(b, 9, 5);
  EXPECT_EQ(ta, tb);
  // reset with the same seed on a used environment repeats too
  EXPECT_EQ(play(a, 9, 5), ta);
}

TEST(KeepawayEnv, DifferentSeedsDiffer) {
  KeepawayEnv env(EnvOptions{});
  const Trace t1 = play(env, 1, 5);
  const Trace t2 = play(env, 2, 5);
  EXPECT_NE(t1.observations.front(), t2.observations.front());
}

TEST(KeepawayEnv, ContractErrors) {
  KeepawayEnv env(EnvOptions{});
  EXPECT_THROW(env.step(0), std::logic_error);
  env.reset(3);
  EXPECT_GE(env.decision_cycle(), 0);
  EXPECT_THROW(env.step(3), std::out_of_range);
  EXPECT_THROW(env.step(-1), std::out_of_range);
  StepResult r;
  do r = env.step(0);
  while (!r.terminated && !r.truncated);
  EXPECT_THROW(env.step(0), std::logic_error);  // the episode is over: reset first
  EnvOptions bad;
  bad.learner_unum = 4;
  EXPECT_THROW(KeepawayEnv{bad}, std::invalid_argument);
}

TEST(KeepawayEnv, TruncatesAtTheCycleCap) {
  EnvOptions o;
  o.max_episode_cycles = 12;
  KeepawayEnv env(o);
  int truncated = 0, terminated = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    env.reset(seed);
    const int first = env.decision_cycle();
    StepResult r;
    double elapsed_s = 0;
    int steps = 0;
    do {
      r = env.step(0);
      elapsed_s += r.reward;
    } while (!r.terminated && !r.truncated && ++steps < 1000);
    ASSERT_TRUE(r.terminated || r.truncated);
    EXPECT_FALSE(r.terminated && r.truncated);
    EXPECT_EQ(env.decision_cycle(), -1);
    EXPECT_GT(first, 0);
    if (r.truncated) {
      ++truncated;
      EXPECT_LE(elapsed_s, 1.2 + 1e-9);  // never past the cap (12 cycles of 0.1 s from the episode's start)
    } else {
      ++terminated;
    }
  }
  EXPECT_GT(truncated, 0);
}

}  // namespace
}  // namespace trainer::inprocess
