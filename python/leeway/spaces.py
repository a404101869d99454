"""Box spaces for leeway.gym when Gymnasium is not installed.

leeway.spaces.Box has the attributes and methods of gymnasium.spaces.Box that environments and
checkers use: shape, dtype, low, high, seed(), sample(), contains() (and `in`). With Gymnasium
importable, leeway.gym uses gymnasium.spaces.Box instead.
"""

import numpy as np

__all__ = ["Box", "make_box"]


class Box:
    """A box [low, high] of shape `shape` and dtype `dtype` (float32 by default)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._rng

    def sample(self):
        """A uniform draw inside the box (bounded boxes only), of the box's dtype."""
        lo = np.where(np.isfinite(self.low), self.low, -1.0).astype(np.float64)
        hi = np.where(np.isfinite(self.high), self.high, 1.0).astype(np.float64)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        try:
            a = np.asarray(x)
        except Exception:
            return False
        if a.shape != self.shape:
            return False
        if not np.can_cast(a.dtype, self.dtype, casting="same_kind"):
            return False
        return bool(np.all(np.isfinite(a)) and np.all(a >= self.low) and np.all(a <= self.high))

    __contains__ = contains

    def is_bounded(self):
        return bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def make_box(low, high, shape=None, dtype=np.float32):
    """gymnasium.spaces.Box when Gymnasium imports, else leeway.spaces.Box."""
    try:
        from gymnasium.spaces import Box as GymBox
    except ImportError:
        return Box(low, high, shape=shape, dtype=dtype)
    return GymBox(low=low, high=high, shape=shape, dtype=dtype)
