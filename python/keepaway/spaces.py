"""Observation and action spaces: Gymnasium's when it is importable, else objects with the same attributes."""
import numpy as np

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
