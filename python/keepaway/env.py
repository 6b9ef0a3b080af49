"""KeepawayEnv (one keeper's SMDP decisions) and MultiAgentKeepawayEnv (every keeper's) over an in-process keepaway
match, on Gymnasium's Env API."""
import numpy as np

from ._keepaway import Env as _Env
from .render import draw_frame
from .spaces import _box, _discrete


def check_int(name, value):
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool):
        raise TypeError(f"{name} must be an int, got {value!r}")


class _MatchEnv:
    """What both environments share: the C++ env, the episode seeds, the spaces, render() and close()."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, keepers, takers, width, length, max_episode_seconds, seed, server_args, render_mode,
                 render_size, **env_args):
        check_int("keepers", keepers)
        check_int("takers", takers)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._env = _Env(keepers=int(keepers), takers=int(takers), width=float(width), length=float(length),
                         max_episode_seconds=300.0 if max_episode_seconds is None else float(max_episode_seconds),
                         server_args=[str(a) for a in server_args], **env_args)
        self.seed = int(np.random.SeedSequence().entropy % 2**63) if seed is None else int(seed)
        self._seeds = np.random.default_rng(self.seed)
        self.observation_space = _box(-np.inf, np.inf, (self._env.observation_size,))
        self.action_space = _discrete(self._env.action_count)
        self.render_mode = render_mode
        self.render_size = int(render_size)
        self._episode_seed = None

    def _start(self, seed, options):
        """Starts an episode (seed: its seed, default the next one from the environment's); its first observation."""
        if options:
            raise ValueError(f"reset() takes no options, got {options!r}")
        episode_seed = int(self._seeds.integers(2**63)) if seed is None else int(seed)
        if episode_seed < 0:
            raise ValueError(f"seed must be >= 0, got {seed!r}")
        obs = self._env.reset(episode_seed)
        self._episode_seed = episode_seed
        return obs

    def _info(self):
        return {"seed": self._episode_seed, "cycle": self._env.decision_cycle}

    def _check_action(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in 0..{self._env.action_count - 1}")

    def render(self):
        """The field at the last decision (or the episode's end) as an RGB array; None without a render mode."""
        if self.render_mode is None:
            return None
        if self._env is None or self._episode_seed is None:
            raise RuntimeError("render() before reset()")
        return draw_frame(self._env.frame(), self.render_size)

    def close(self):
        self._env = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class KeepawayEnv(_MatchEnv):
    """One keeper's SMDP decisions in keepaway (Gymnasium's Env API: reset, step, spaces, render, close).

    keepers, takers: n vs t (3 vs 2 by default); width, length: the region in metres; learner: the keeper (1..n)
    whose decisions step() takes; others: the other keepers' policy (hand, random, hold, nn:FILE or sarsa:FILE);
    the takers play the hand-coded taker policy. An observation is the 4n + 2t - 3 state variables (m and
    degrees), an action 0 = hold or i = pass to the i-th closest teammate, the reward the seconds until the next
    decision. An episode ends (terminated) when the takers win the ball or it leaves the region; it is truncated
    after max_episode_seconds (default 300 s). seed: the seed of the episodes reset() starts without one (default:
    drawn from the OS, and kept in .seed so a run can be repeated). render_mode="rgb_array": render() returns the
    field as an HxWx3 uint8 array, render_size pixels across.
    """

    def __init__(self, keepers=3, takers=2, width=20.0, length=20.0, learner=1, others="hand",
                 max_episode_seconds=None, seed=None, server_args=(), render_mode=None, render_size=400):
        check_int("learner", learner)
        super().__init__(keepers, takers, width, length, max_episode_seconds, seed, server_args, render_mode,
                         render_size, learner=int(learner), others=str(others))
        self._pending = False

    def reset(self, seed=None, options=None):
        """Starts an episode; seed: its seed (default: the next one from the environment's seed)."""
        obs = self._start(seed, options)
        self._pending = True
        return obs, self._info()

    def step(self, action):
        if not self._pending:
            raise RuntimeError("step() without a pending decision: call reset() (again after an episode ends)")
        self._check_action(action)
        obs, reward, terminated, truncated, _, _ = self._env.step(int(action))
        self._pending = not (terminated or truncated)
        return obs, float(reward), bool(terminated), bool(truncated), self._info()

    def close(self):
        super().close()
        self._pending = False


class MultiAgentKeepawayEnv(_MatchEnv):
    """Every keeper learning at once: the keepers' SMDP decisions in one match, in the match's order (the takers are
    scripted). Observations, actions and rewards are dicts keyed by keeper number (1..n), PettingZoo-style: reset()
    -> ({k: obs}, infos) for the keeper that decides first; step({k: action}) with one action per keeper in the last
    observations -> (observations, rewards, terminated, truncated, infos). A keeper's reward is the seconds since
    its previous decision, given when it decides next or at the episode's end (then every keeper that decided gets
    its last one); terminated and truncated carry "__all__". Arguments as KeepawayEnv's, without learner and others.
    """

    def __init__(self, keepers=3, takers=2, width=20.0, length=20.0, max_episode_seconds=None, seed=None,
                 server_args=(), render_mode=None, render_size=400):
        check_int("keepers", keepers)
        self.agents = list(range(1, int(keepers) + 1))
        super().__init__(keepers, takers, width, length, max_episode_seconds, seed, server_args, render_mode,
                         render_size, learners=self.agents)
        self._decider = None

    def reset(self, seed=None, options=None):
        obs = self._start(seed, options)
        self._decider = self._env.decider
        return {self._decider: obs}, {self._decider: self._info()}

    def step(self, actions):
        if self._decider is None:
            raise RuntimeError("step() without a pending decision: call reset() (again after an episode ends)")
        if not isinstance(actions, dict) or set(actions) != {self._decider}:
            raise ValueError(f"step() wants {{{self._decider}: action}} (keeper {self._decider} decides), got {actions!r}")
        self._check_action(actions[self._decider])
        obs, _, terminated, truncated, decider, rewards = self._env.step(int(actions[self._decider]))
        over = bool(terminated or truncated)
        self._decider = None if over else decider
        observations = {} if over else {decider: obs}
        keys = set(rewards) | set(observations)
        info = self._info()
        return (observations, {k: float(v) for k, v in rewards.items()},
                {**{k: bool(terminated) for k in keys}, "__all__": bool(terminated)},
                {**{k: bool(truncated) for k in keys}, "__all__": bool(truncated)},
                {k: info for k in keys})

    def close(self):
        super().close()
        self._decider = None
