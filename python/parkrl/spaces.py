"""Observation and action spaces: gymnasium.spaces.Box when gymnasium can be
imported, else this small Box with the same fields and methods."""
import numpy as np

try:
    import gymnasium as _gym
except ImportError:  # Debian 12 has no gymnasium package
    _gym = None


class Box:
    """A box in R^n (gymnasium.spaces.Box's fields: shape, low, high, dtype;
    sample() and contains(); seed())."""

    def __init__(self, low, high, dtype=np.float32):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype)
        self.high = np.asarray(high, dtype=self.dtype)
        if self.low.shape != self.high.shape:
            raise ValueError(f"low {self.low.shape} and high {self.high.shape} differ in shape")
        self.shape = self.low.shape
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        # Unbounded sides as gymnasium samples them: normal draws.
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        out = self._rng.normal(size=self.shape)
        both = np.isfinite(lo) & np.isfinite(hi)
        out[both] = self._rng.uniform(lo[both], hi[both])
        below = np.isfinite(lo) & ~np.isfinite(hi)
        out[below] = lo[below] + self._rng.exponential(size=self.shape)[below]
        above = ~np.isfinite(lo) & np.isfinite(hi)
        out[above] = hi[above] - self._rng.exponential(size=self.shape)[above]
        return out.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.shape}, {self.dtype})"


def box(low, high, batch=None):
    """A Box of low..high, repeated over a leading batch axis when `batch` is given."""
    low = np.asarray(low, dtype=np.float32)
    high = np.asarray(high, dtype=np.float32)
    if batch is not None:
        low, high = np.tile(low, (batch, 1)), np.tile(high, (batch, 1))
    if _gym is not None:
        return _gym.spaces.Box(low=low, high=high, dtype=np.float32)
    return Box(low, high)
