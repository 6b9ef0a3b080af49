"""keepaway: RoboCup 2D keepaway (n keepers vs t takers) as a Gymnasium-style environment, over in-process matches.

The matches are those of the suite's trainer: minisim's server and the keepaway agents in one process, stepped in
lockstep, so an episode depends only on its seed and the learners' actions.

    import keepaway
    env = keepaway.KeepawayEnv(seed=7)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(0)   # 0 = hold, i = pass to the i-th closest teammate

keepaway.MultiAgentKeepawayEnv has every keeper learn at once, keepaway.VectorEnv steps n matches on threads;
keepaway.evaluate("hand", episodes=500, seed=1) gives the durations (s) that build/bin/evaluate_policy prints, and
takes policy files, sarsa:FILE weights and Python callables; keepaway.learn_sarsa runs the classic Sarsa learners.
"""
from .env import KeepawayEnv, MultiAgentKeepawayEnv
from .policies import evaluate, evaluate_callable, learn_sarsa, linear_policy, load_policy, save_policy
from .render import draw_frame
from .spaces import Box, Discrete
from .vector import VectorEnv

__all__ = ["KeepawayEnv", "MultiAgentKeepawayEnv", "VectorEnv", "evaluate", "evaluate_callable", "learn_sarsa",
           "load_policy", "save_policy", "linear_policy", "draw_frame", "Box", "Discrete"]
