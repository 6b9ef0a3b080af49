"""VectorEnv: n independent keepaway environments stepped together, each match on its own thread with the GIL
released; numpy arrays in and out, Gymnasium's vector conventions (ended environments reset by themselves)."""
import numpy as np

from ._keepaway import VecEnv as _VecEnv
from .spaces import _box, _discrete


class VectorEnv:
    """n KeepawayEnv's (same arguments) in lockstep. reset(seed=None) -> (observations (n, d), infos);
    step(actions (n,)) -> (observations, rewards, terminated, truncated, infos). An environment whose episode ends
    starts its next one at once: its row of observations is the new episode's first, and infos["final_observation"]
    holds the ended episode's last rows where infos["_final_observation"] is True. Episode i.k's seed comes from
    the vector's seed, i and k (infos["seed"]), so a run repeats."""

    def __init__(self, n, keepers=3, takers=2, width=20.0, length=20.0, learner=1, others="hand",
                 max_episode_seconds=None, seed=None, server_args=()):
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
            raise ValueError(f"n must be a positive int, got {n!r}")
        if max_episode_seconds is None:
            max_episode_seconds = 300.0
        self.seed = int(np.random.SeedSequence().entropy % 2**63) if seed is None else int(seed)
        self._env = _VecEnv(int(n), keepers=int(keepers), takers=int(takers), width=float(width),
                            length=float(length), learner=int(learner), others=str(others),
                            max_episode_seconds=float(max_episode_seconds),
                            server_args=[str(a) for a in server_args], seed=self.seed)
        self.num_envs = int(n)
        self.single_observation_space = _box(-np.inf, np.inf, (self._env.observation_size,))
        self.single_action_space = _discrete(self._env.action_count)
        self._started = False

    def reset(self, seed=None, options=None):
        if options:
            raise ValueError(f"reset() takes no options, got {options!r}")
        if seed is not None:
            if int(seed) < 0:
                raise ValueError(f"seed must be >= 0, got {seed!r}")
            self.seed = int(seed)
        obs = self._env.reset(self.seed)
        self._started = True
        return obs, {}

    def step(self, actions):
        if not self._started:
            raise RuntimeError("step() before reset()")
        a = np.asarray(actions)
        if a.shape != (self.num_envs,) or not np.issubdtype(a.dtype, np.integer):
            raise ValueError(f"actions must be {self.num_envs} ints, got {actions!r}")
        obs, rewards, terminated, truncated, final_obs, seeds = self._env.step(a.astype(np.int64))
        ended = terminated | truncated
        infos = {"final_observation": final_obs, "_final_observation": ended, "seed": np.asarray(seeds, dtype=np.uint64)}
        return obs, rewards, terminated, truncated, infos

    def close(self):
        self._env = None
        self._started = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
