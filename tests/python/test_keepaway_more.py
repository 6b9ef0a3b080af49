# pytest tests of the keepaway package's multi-agent env, VectorEnv, rendering, callable policies and policy files.
# Run: PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
import os

import numpy as np
import pytest

import keepaway

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def hand_coded(obs):
    """The benchmark's hand-coded keeper in Python, over the 3v2 observation (policies/FORMAT.md's order)."""
    if obs[3] >= 5.0:  # d(K1, T1): no taker within 5 m
        return 0
    best, score = 0, 90.0
    for i, (dist, ang) in enumerate(((obs[9], obs[11]), (obs[10], obs[12])), start=1):
        s = 4.0 * dist + ang
        if s > score:
            best, score = i, s
    return best


def test_callables_give_the_named_policies_durations():
    np.testing.assert_array_equal(keepaway.evaluate(lambda obs: 0, episodes=30, seed=2),
                                  keepaway.evaluate("hold", episodes=30, seed=2))
    np.testing.assert_array_equal(keepaway.evaluate(hand_coded, episodes=40, seed=3, jobs=2, episodes_per_match=10),
                                  keepaway.evaluate("hand", episodes=40, seed=3, episodes_per_match=10))


def test_callable_errors():
    with pytest.raises((RuntimeError, IndexError), match="returned action 7"):
        keepaway.evaluate(lambda obs: 7, episodes=5)
    def boom(obs):
        raise KeyError("no such thing")
    with pytest.raises(RuntimeError, match="no such thing"):
        keepaway.evaluate(boom, episodes=5, jobs=2)
    with pytest.raises(RuntimeError, match="int action"):
        keepaway.evaluate(lambda obs: "hold", episodes=5)


def test_multi_agent_env_matches_the_single_learner_world():
    env = keepaway.MultiAgentKeepawayEnv(seed=1)
    obs, infos = env.reset(seed=11)
    assert len(obs) == 1 and set(obs) <= {1, 2, 3}
    first = next(iter(obs))
    with pytest.raises(ValueError):
        env.step({first % 3 + 1: 0})
    rewards_of, deciders, done = {1: [], 2: [], 3: []}, [first], False
    while not done:
        k = next(iter(obs))
        obs, rewards, terminated, truncated, infos = env.step({k: 0})
        for key, r in rewards.items():
            assert r > 0
            rewards_of[key].append(r)
        done = terminated["__all__"] or truncated["__all__"]
        if not done:
            deciders.append(next(iter(obs)))
    assert terminated["__all__"] and not obs
    with pytest.raises(RuntimeError):
        env.step({1: 0})
    # Everyone holding, keeper 1's SMDP rewards are those of the single-learner env with hold teammates.
    single = keepaway.KeepawayEnv(learner=1, others="hold", seed=1)
    single.reset(seed=11)
    got, done = [], False
    while not done:
        _, r, terminated, truncated, _ = single.step(0)
        got.append(r)
        done = terminated or truncated
    if 1 in deciders:
        np.testing.assert_allclose(got, rewards_of[1], rtol=0, atol=1e-12)


def test_vector_env_steps_each_env_as_a_single_env_would():
    venv = keepaway.VectorEnv(2, seed=5)
    obs, _ = venv.reset()
    assert obs.shape == (2, 13) and obs.dtype == np.float64
    rng = np.random.default_rng(0)
    actions, rows, rewards, seeds, ended_at = [], [obs[0]], [], None, None
    for t in range(400):
        a = rng.integers(3, size=2)
        obs, r, terminated, truncated, infos = venv.step(a)
        assert r.shape == (2,) and terminated.dtype == np.bool_
        if seeds is None:
            seeds = infos["seed"].copy()
        actions.append(int(a[0]))
        rewards.append(r[0])
        if infos["_final_observation"][0]:
            ended_at = t
            rows.append(infos["final_observation"][0])
            assert infos["seed"][0] != seeds[0]  # the next episode has a seed of its own
            break
        rows.append(obs[0])
    assert ended_at is not None
    single = keepaway.KeepawayEnv(seed=0)
    o, _ = single.reset(seed=int(seeds[0]))
    np.testing.assert_array_equal(o, rows[0])
    for t, a in enumerate(actions):
        o, r, terminated, truncated, _ = single.step(a)
        np.testing.assert_array_equal(o, rows[t + 1])
        assert r == rewards[t]
    assert terminated or truncated
    again = keepaway.VectorEnv(2, seed=5)
    np.testing.assert_array_equal(again.reset()[0], venv.reset()[0])
    with pytest.raises(ValueError):
        venv.step([0])
    with pytest.raises((ValueError, IndexError)):
        venv.step([0, 5])


def test_render_draws_the_players_and_ball_where_the_frame_puts_them():
    frame = {"region": (20.0, 20.0), "ball": (5.0, 0.0),
             "players": np.array([[1, 1, 0.0, 0.0, 0.0], [0, 1, -5.0, 5.0, 90.0]])}
    img = keepaway.draw_frame(frame, size=240, margin_m=0.0)
    assert img.shape == (240, 240, 3) and img.dtype == np.uint8
    assert tuple(img[120, 120]) == (40, 90, 230)   # the keeper at the centre
    assert tuple(img[120, 180]) == (255, 255, 255)  # the ball 5 m to the right (12 px per m)
    assert tuple(img[180, 60]) == (220, 40, 40)     # the taker 5 m left and 5 m down
    assert tuple(img[30, 200]) == (30, 120, 40)     # grass
    env = keepaway.KeepawayEnv(seed=3, render_mode="rgb_array", render_size=200)
    assert keepaway.KeepawayEnv().render() is None
    with pytest.raises(RuntimeError):
        env.render()
    env.reset(seed=3)
    pic = env.render()
    assert pic.ndim == 3 and pic.shape[2] == 3 and pic.dtype == np.uint8
    assert (pic == (40, 90, 230)).all(axis=2).sum() > 10 and (pic == (220, 40, 40)).all(axis=2).sum() > 10
    with pytest.raises(ValueError):
        keepaway.KeepawayEnv(render_mode="human")


def test_policy_files_from_python(tmp_path):
    p = keepaway.load_policy(os.path.join(ROOT, "policies", "reference_linear_hold_3v2.json"))
    assert p["keepers"] == 3 and p["layer_sizes"] == [13, 3]
    w = np.zeros((3, 13))
    w[0, 3] = 1.0  # hold = d(K1, T1): hold while the closest taker is far
    b = np.array([-2.0, 0.0, 0.0])
    path = tmp_path / "lin.json"
    keepaway.save_policy(path, keepaway.linear_policy(w, b, provenance={"command": "test"}))
    assert keepaway.load_policy(path)["blocks"][2]["layers"][0]["biases"] == [-2.0, 0.0, 0.0]
    assert keepaway.evaluate(str(path), episodes=10, seed=1).shape == (10,)
    bad = keepaway.linear_policy(w, b)
    bad["keepers"] = 4
    with pytest.raises(RuntimeError, match="lin2.json"):
        keepaway.save_policy(tmp_path / "lin2.json", bad)
    assert not (tmp_path / "lin2.json").exists()
    with pytest.raises(ValueError):
        keepaway.linear_policy(np.zeros((3, 12)))
