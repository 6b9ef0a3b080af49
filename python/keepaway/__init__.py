"""keepaway: RoboCup 2D keepaway (n keepers vs t takers) as a Gymnasium-style environment, over in-process matches.

The matches are those of the suite's trainer: minisim's server and the keepaway agents in one process, stepped in
lockstep, so an episode depends only on its seed and the learner's actions.

    import keepaway
    env = keepaway.KeepawayEnv(seed=7)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(0)   # 0 = hold, i = pass to the i-th closest teammate

keepaway.evaluate("hand", episodes=500, seed=1) gives the durations (s) that build/bin/evaluate_policy prints.
"""
import os

import numpy as np

from ._keepaway import Env as _Env
from ._keepaway import evaluate as _evaluate

__all__ = ["KeepawayEnv", "evaluate", "Box", "Discrete"]

try:  # Gymnasium's spaces when it is installed, so its tools accept the environment
    import gymnasium as _gym

    def _box(low, high, shape):
        return _gym.spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)

    def _discrete(n):
        return _gym.spaces.Discrete(n)

except ImportError:  # the same attributes, without the dependency
    _gym = None


class Box:
    """An n-dimensional box of float64 values (Gymnasium's spaces.Box subset): shape, dtype, low, high."""

    def __init__(self, low, high, shape):
        self.shape = tuple(shape)
        self.dtype = np.dtype(np.float64)
        self.low = np.full(self.shape, low, dtype=np.float64)
        self.high = np.full(self.shape, high, dtype=np.float64)
        self._rng = np.random.default_rng(0)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and np.issubdtype(x.dtype, np.number) and bool(
            np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains


class Discrete:
    """The actions 0..n-1 (Gymnasium's spaces.Discrete subset): n, shape, dtype."""

    def __init__(self, n):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng(0)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return int(self._rng.integers(self.n))

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)):
            return 0 <= int(x) < self.n
        if isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            return 0 <= int(x) < self.n
        return False

    __contains__ = contains


if _gym is None:
    def _box(low, high, shape):
        return Box(low, high, shape)

    def _discrete(n):
        return Discrete(n)


class KeepawayEnv:
    """One keeper's SMDP decisions in keepaway (Gymnasium's Env API: reset, step, spaces, close; no rendering yet).

    keepers, takers: n vs t (3 vs 2 by default); width, length: the region in metres; learner: the keeper (1..n)
    whose decisions step() takes; others: the other keepers' policy (hand, random, hold or nn:FILE); the takers
    play the hand-coded taker policy. An observation is the 4n + 2t - 3 state variables (m and degrees), an
    action 0 = hold or i = pass to the i-th closest teammate, the reward the seconds until the next decision.
    An episode ends (terminated) when the takers win the ball or it leaves the region; it is truncated after
    max_episode_seconds (default 300 s). seed: the seed of the episodes reset() starts without one (default: drawn
    from the OS, and kept in .seed so a run can be repeated).
    """

    metadata = {"render_modes": []}

    def __init__(self, keepers=3, takers=2, width=20.0, length=20.0, learner=1, others="hand",
                 max_episode_seconds=None, seed=None, server_args=()):
        for name, value in (("keepers", keepers), ("takers", takers), ("learner", learner)):
            if not isinstance(value, (int, np.integer)) or isinstance(value, bool):
                raise TypeError(f"{name} must be an int, got {value!r}")
        if max_episode_seconds is None:
            max_episode_seconds = 300.0
        self._env = _Env(keepers=int(keepers), takers=int(takers), width=float(width), length=float(length),
                         learner=int(learner), others=str(others),
                         max_episode_seconds=float(max_episode_seconds),
                         server_args=[str(a) for a in server_args])
        self.seed = int(np.random.SeedSequence().entropy % 2**63) if seed is None else int(seed)
        self._seeds = np.random.default_rng(self.seed)
        self.observation_space = _box(-np.inf, np.inf, (self._env.observation_size,))
        self.action_space = _discrete(self._env.action_count)
        self.render_mode = None
        self._pending = False
        self._episode_seed = None

    def reset(self, seed=None, options=None):
        """Starts an episode; seed: its seed (default: the next one from the environment's seed)."""
        if options:
            raise ValueError(f"reset() takes no options, got {options!r}")
        episode_seed = int(self._seeds.integers(2**63)) if seed is None else int(seed)
        if episode_seed < 0:
            raise ValueError(f"seed must be >= 0, got {seed!r}")
        obs = self._env.reset(episode_seed)
        self._pending = True
        self._episode_seed = episode_seed
        return obs, {"seed": episode_seed, "cycle": self._env.decision_cycle}

    def step(self, action):
        if not self._pending:
            raise RuntimeError("step() without a pending decision: call reset() (again after an episode ends)")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in 0..{self._env.action_count - 1}")
        obs, reward, terminated, truncated = self._env.step(int(action))
        self._pending = not (terminated or truncated)
        return obs, float(reward), bool(terminated), bool(truncated), {"seed": self._episode_seed,
                                                                      "cycle": self._env.decision_cycle}

    def close(self):
        self._env = None
        self._pending = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def evaluate(policy, episodes=1000, seed=1, jobs=1, episodes_per_match=50, keepers=3, takers=2,
             join_cycles="seeded", server_args=()):
    """Episode durations (s, numpy array) of every keeper playing `policy` (hand, random, hold, nn:FILE or a path to
    a policy file of policies/FORMAT.md): the episodes build/bin/evaluate_policy plays for the same arguments."""
    spec = str(policy)
    if spec not in ("hand", "random", "hold") and not spec.startswith("nn:"):
        if not os.path.isfile(spec):
            raise FileNotFoundError(f"policy {spec!r} is not hand, random, hold, nn:FILE or a policy file")
        spec = "nn:" + spec
    return _evaluate(spec, episodes=int(episodes), seed=int(seed), jobs=int(jobs),
                     episodes_per_match=int(episodes_per_match), keepers=int(keepers), takers=int(takers),
                     join_cycles=str(join_cycles), server_args=[str(a) for a in server_args])
