"""Keeper policies from Python: evaluation (policy files, sarsa weights or callables), Sarsa learning, policy files."""
import json
import os

import numpy as np

from ._keepaway import evaluate as _evaluate
from ._keepaway import evaluate_callable as _evaluate_callable
from ._keepaway import policy_json as _policy_json
from ._keepaway import save_policy_json as _save_policy_json
from ._keepaway import learn_sarsa as _learn_sarsa


def evaluate(policy, episodes=1000, seed=1, jobs=1, episodes_per_match=50, keepers=3, takers=2,
             join_cycles="seeded", server_args=()):
    """Episode durations (s, numpy array) of every keeper playing `policy` (hand, random, hold, nn:FILE, sarsa:FILE
    (greedy), a path to a policy file of policies/FORMAT.md, or a callable observation -> action): the episodes
    build/bin/evaluate_policy plays for the same arguments."""
    if callable(policy):
        return evaluate_callable(policy, episodes, seed, jobs, episodes_per_match, keepers, takers, join_cycles,
                                 server_args)
    spec = str(policy)
    if spec not in ("hand", "random", "hold") and not spec.startswith(("nn:", "sarsa:")):
        if not os.path.isfile(spec):
            raise FileNotFoundError(f"policy {spec!r} is not hand, random, hold, nn:FILE or a policy file")
        spec = "nn:" + spec
    return _evaluate(spec, episodes=int(episodes), seed=int(seed), jobs=int(jobs),
                     episodes_per_match=int(episodes_per_match), keepers=int(keepers), takers=int(takers),
                     join_cycles=str(join_cycles), server_args=[str(a) for a in server_args])


def learn_sarsa(weights, hours=25.0, seed=1, keepers=3, takers=2, server_args=(), save_every=1000):
    """Every keeper learns online with the classic SMDP Sarsa(lambda) (tile coding, policies/FORMAT.md) for `hours`
    of simulated play in one in-process match, as build/bin/learn_sarsa does; the weights go to the file `weights`
    (continued if it exists). Returns (hours, durations_s): numpy arrays, one entry per episode. Play the result with
    evaluate("sarsa:" + weights) or KeepawayEnv(others="sarsa:" + weights)."""
    return _learn_sarsa(str(weights), hours=float(hours), seed=int(seed), keepers=int(keepers), takers=int(takers),
                        server_args=[str(a) for a in server_args], save_every=int(save_every))


def evaluate_callable(policy, episodes=1000, seed=1, jobs=1, episodes_per_match=50, keepers=3, takers=2,
                      join_cycles="seeded", server_args=()):
    """Episode durations (s) with every keeper asking policy(observation) -> action at its decisions, in the same
    matches evaluate() plays: a callable equal to a named policy gives its durations."""
    return _evaluate_callable(policy, episodes=int(episodes), seed=int(seed), jobs=int(jobs),
                              episodes_per_match=int(episodes_per_match), keepers=int(keepers),
                              takers=int(takers), join_cycles=str(join_cycles),
                              server_args=[str(a) for a in server_args])


def load_policy(path):
    """A policy file of policies/FORMAT.md as a dict (validated: a corrupt file raises RuntimeError naming it)."""
    return json.loads(_policy_json(str(path)))


def save_policy(path, policy):
    """Writes the dict `policy` (the JSON of policies/FORMAT.md) to path after validating it."""
    _save_policy_json(str(path), json.dumps(policy))


def linear_policy(weights, biases=None, keepers=3, takers=2, input_scaling=None, provenance=None):
    """A policy dict of one linear layer for every keeper: weights (n x (4n + 2t - 3)), biases (n), optional
    input_scaling {"offset": [...], "scale": [...]}; save it with save_policy, play it with evaluate(path)."""
    w = np.asarray(weights, dtype=float)
    inputs = 4 * keepers + 2 * takers - 3
    if w.shape != (keepers, inputs):
        raise ValueError(f"weights must be {keepers} x {inputs}, got {w.shape}")
    b = np.zeros(keepers) if biases is None else np.asarray(biases, dtype=float)
    if b.shape != (keepers,):
        raise ValueError(f"biases must have {keepers} numbers, got {b.shape}")
    layer = {"weights": w.tolist(), "biases": b.tolist()}
    p = {"format": "keepaway-policy", "format_version": 1, "keepers": keepers, "takers": takers,
         "layer_sizes": [inputs, keepers], "output_activation": "linear",
         "blocks": [{"uniform": k, "layers": [layer]} for k in range(1, keepers + 1)]}
    if input_scaling is not None:
        p["input_scaling"] = input_scaling
    if provenance is not None:
        p["provenance"] = provenance
    return p
