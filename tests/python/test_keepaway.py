# pytest tests of the Python package keepaway: the Gymnasium contract, seeding, errors, and evaluate() against
# build/bin/evaluate_policy. Run: PYTHONPATH=build/python KA_BIN_DIR=build/bin /usr/bin/python3 -m pytest tests/python
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import keepaway

BIN = os.environ.get("KA_BIN_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "build", "bin"))
ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def play(env, seed, action_seed, max_steps=300):
    """(observations, rewards, terminated, truncated) of one episode with uniformly random actions."""
    rng = np.random.default_rng(action_seed)
    obs, info = env.reset(seed=seed)
    observations, rewards = [obs], []
    for _ in range(max_steps):
        obs, reward, terminated, truncated, info = env.step(int(rng.integers(env.action_space.n)))
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return observations, rewards, terminated, truncated
    return observations, rewards, False, False


def test_spaces_and_shapes():
    env = keepaway.KeepawayEnv(seed=3)
    assert env.observation_space.shape == (13,)
    assert env.observation_space.dtype == np.float64
    assert env.action_space.n == 3
    obs, info = env.reset()
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == (13,)
    assert env.observation_space.contains(obs)
    assert info["seed"] >= 0
    obs2, reward, terminated, truncated, info = env.step(0)
    assert obs2.shape == (13,) and isinstance(reward, float) and reward > 0
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert all(env.action_space.contains(a) for a in range(3))
    assert not env.action_space.contains(3) and not env.action_space.contains(-1)
    assert not env.action_space.contains(1.0) and not env.action_space.contains(True)


def test_other_sizes():
    env = keepaway.KeepawayEnv(keepers=4, takers=3, width=25, length=25, seed=1)
    assert env.observation_space.shape == (4 * 4 + 2 * 3 - 3,)
    assert env.action_space.n == 4
    obs, _ = env.reset()
    assert obs.shape == (19,)


def test_same_seed_same_episode_different_seeds_differ():
    env = keepaway.KeepawayEnv(seed=1)
    a = play(env, seed=11, action_seed=5)
    b = play(env, seed=11, action_seed=5)
    c = play(env, seed=12, action_seed=5)
    assert len(a[0]) == len(b[0]) and all(np.array_equal(x, y) for x, y in zip(a[0], b[0]))
    assert a[1] == b[1]
    assert len(a[0]) != len(c[0]) or any(not np.array_equal(x, y) for x, y in zip(a[0], c[0]))


def test_environment_seed_sets_the_episode_seeds():
    seeds_a = [keepaway.KeepawayEnv(seed=9).reset()[1]["seed"] for _ in range(2)]
    env = keepaway.KeepawayEnv(seed=9)
    first, second = env.reset()[1]["seed"], env.reset()[1]["seed"]
    assert seeds_a[0] == seeds_a[1] == first and second != first
    assert keepaway.KeepawayEnv().seed != keepaway.KeepawayEnv().seed  # drawn from the OS, kept for a rerun


def test_episodes_end_and_rewards_are_the_seconds_between_decisions():
    env = keepaway.KeepawayEnv(seed=2)
    observations, rewards, terminated, truncated = play(env, seed=4, action_seed=1, max_steps=2000)
    assert terminated and not truncated
    assert all(r > 0 and abs(r * 10 - round(r * 10)) < 1e-9 for r in rewards)  # whole 100 ms cycles
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)


def test_truncation():
    env = keepaway.KeepawayEnv(seed=2, max_episode_seconds=0.5)
    env.reset(seed=4)
    truncated = False
    for _ in range(50):
        _, _, terminated, truncated, _ = env.step(0)
        if terminated or truncated:
            break
    assert truncated or terminated


def test_bad_actions_and_arguments():
    env = keepaway.KeepawayEnv(seed=1)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset()
    for bad in (3, -1, 1.5, "1", None):
        with pytest.raises(ValueError, match="action"):
            env.step(bad)
    with pytest.raises(ValueError, match="learner"):
        keepaway.KeepawayEnv(learner=4)
    with pytest.raises((ValueError, RuntimeError), match="nonexistent"):
        keepaway.KeepawayEnv(others="nn:/nonexistent/policy.json")
    with pytest.raises(ValueError):
        keepaway.KeepawayEnv(others="sometimes")
    with pytest.raises(ValueError, match="max_episode_seconds"):
        keepaway.KeepawayEnv(max_episode_seconds=0)
    with pytest.raises(TypeError):
        keepaway.KeepawayEnv(keepers="three")
    with pytest.raises(ValueError):
        keepaway.KeepawayEnv(server_args=["server::no_such_parameter=1"])
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"x": 1})


def test_evaluate_matches_evaluate_policy(tmp_path):
    out = tmp_path / "d.csv"
    subprocess.run([os.path.join(BIN, "evaluate_policy"), "--policies", "hand", "--episodes", "60", "--seed", "5",
                    "--jobs", "2", "--episodes-per-match", "20", "--csv", str(out)], check=True, capture_output=True)
    with open(out) as f:
        expected = [float(r["duration_s"]) for r in csv.DictReader(f)]
    got = keepaway.evaluate("hand", episodes=60, seed=5, jobs=1, episodes_per_match=20)
    assert isinstance(got, np.ndarray) and got.shape == (60,)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
    # A policy file by path, as nn:FILE.
    policy = os.path.join(ROOT, "policies", "example_3v2_hold.json")
    np.testing.assert_array_equal(keepaway.evaluate(policy, episodes=10, seed=2),
                                  keepaway.evaluate("nn:" + policy, episodes=10, seed=2))


def test_evaluate_errors():
    with pytest.raises(FileNotFoundError, match="sometimes"):
        keepaway.evaluate("sometimes", episodes=10)
    with pytest.raises(RuntimeError, match="nonexistent"):
        keepaway.evaluate("nn:/nonexistent.json", episodes=10)
    with pytest.raises(ValueError, match="episodes"):
        keepaway.evaluate("hand", episodes=0)
    with pytest.raises(ValueError):
        keepaway.evaluate("hand", episodes=5, join_cycles="often")


def test_learn_sarsa_then_play_the_weights(tmp_path):
    weights = tmp_path / "w.json"
    hours, durations = keepaway.learn_sarsa(weights, hours=0.05, seed=3)
    assert hours.shape == durations.shape and hours.size > 5
    assert np.all(np.diff(hours) > 0) and hours[-1] >= 0.05
    np.testing.assert_allclose(np.cumsum(durations) / 3600.0, hours, rtol=1e-9)
    with open(weights) as f:
        doc = json.load(f)
    assert doc["format"] == "keepaway-sarsa-weights" and len(doc["tables"]) == 3
    # The same run again from a fresh file is the same run.
    again = keepaway.learn_sarsa(tmp_path / "v.json", hours=0.05, seed=3)
    np.testing.assert_array_equal(again[1], durations)
    # Greedy play from the file, for every keeper and for the learner's teammates.
    assert keepaway.evaluate("sarsa:" + str(weights), episodes=10, seed=1).shape == (10,)
    env = keepaway.KeepawayEnv(others="sarsa:" + str(weights), seed=4)
    _, rewards, terminated, truncated = play(env, 4, 1)
    assert terminated or truncated
    env.close()


def test_learn_sarsa_errors(tmp_path):
    with pytest.raises(ValueError, match="hours"):
        keepaway.learn_sarsa(tmp_path / "w.json", hours=0)
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "keepaway-policy"}')
    with pytest.raises(RuntimeError, match="nn:FILE"):
        keepaway.learn_sarsa(bad, hours=0.01)
    with pytest.raises(RuntimeError, match="does not exist"):
        keepaway.evaluate("sarsa:" + str(tmp_path / "none.json"), episodes=5)
