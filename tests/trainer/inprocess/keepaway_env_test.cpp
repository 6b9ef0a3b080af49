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

TEST(KeepawayEnv, EveryKeeperLearnsAtOnceWithRewardsPerKeeper) {
  EnvOptions o;
  o.learners = {3, 1, 2};
  KeepawayEnv env(o);
  EXPECT_EQ(env.learners(), (std::vector<int>{1, 2, 3}));
  env.reset(4);
  std::vector<int> last(4, -1);
  last[static_cast<std::size_t>(env.decider())] = env.decision_cycle();
  StepResult r;
  int steps = 0;
  do {
    const int cycle_before = env.decision_cycle();
    r = env.step(steps % 3);
    if (!r.terminated && !r.truncated) {
      ASSERT_GE(r.decider, 1);
      ASSERT_LE(r.decider, 3);
      const int prev = last[static_cast<std::size_t>(r.decider)];
      if (prev >= 0) {
        ASSERT_EQ(r.rewards.size(), 1u);
        EXPECT_NEAR(r.rewards[0].second, (env.decision_cycle() - prev) * 0.1, 1e-9);
      } else {
        EXPECT_TRUE(r.rewards.empty());  // the keeper's first decision of the episode ends no SMDP step
      }
      EXPECT_GE(env.decision_cycle(), cycle_before);
      last[static_cast<std::size_t>(r.decider)] = env.decision_cycle();
    }
  } while (!r.terminated && !r.truncated && ++steps < 2000);
  ASSERT_TRUE(r.terminated);
  int decided = 0;
  for (int u = 1; u <= 3; ++u) decided += last[static_cast<std::size_t>(u)] >= 0;
  EXPECT_EQ(static_cast<int>(r.rewards.size()), decided);  // every keeper that decided gets its last reward
  EXPECT_EQ(r.decider, 0);
  for (const std::vector<int>& bad : {std::vector<int>{1, 1}, std::vector<int>{4}}) {
    EnvOptions b;
    b.learners = bad;
    EXPECT_THROW(KeepawayEnv{b}, std::invalid_argument);
  }
}

TEST(KeepawayEnv, FrameAndTheTwoHalvesOfStep) {
  KeepawayEnv env(EnvOptions{});
  EXPECT_THROW(env.frame(), std::logic_error);
  env.reset_async(2);
  EXPECT_THROW(env.frame(), std::logic_error);  // the match runs
  const auto obs = env.reset_wait();
  EnvFrame f = env.frame();
  EXPECT_EQ(f.players.size(), 5u);
  EXPECT_EQ(f.cycle, env.decision_cycle());
  EXPECT_LT(std::abs(f.ball_x), f.region_length_m / 2);
  EXPECT_DOUBLE_EQ(f.region_width_m, 20.0);
  // The same episode by step() and by step_async() + step_wait().
  KeepawayEnv other(EnvOptions{});
  EXPECT_EQ(other.reset(2), obs);
  for (int i = 0; i < 5; ++i) {
    env.step_async(0);
    EXPECT_THROW(env.step_async(0), std::logic_error);
    const StepResult a = env.step_wait();
    const StepResult b = other.step(0);
    EXPECT_EQ(a.observation, b.observation);
    EXPECT_EQ(a.reward, b.reward);
    if (a.terminated) break;
  }
  EXPECT_THROW(env.step_wait(), std::logic_error);
}

}  // namespace
}  // namespace trainer::inprocess
