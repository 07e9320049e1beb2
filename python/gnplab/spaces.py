"""Box and Discrete spaces with Gymnasium's API (shape, dtype, low, high, n, sample(), contains(),
seed()). When gymnasium can be imported, gnplab uses gymnasium.spaces itself; these stand in for
them where it cannot (Gymnasium is not a Debian package)."""
import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium.spaces as _gym_spaces
except ImportError:  # pragma: no cover
    _gym_spaces = None

__all__ = ["Box", "Discrete", "MultiDiscrete", "Space"]


class Space:
    """What every space has: a shape, a dtype and its own random generator (never a global one)."""

    def __init__(self, shape, dtype, seed=None):
        self._shape = None if shape is None else tuple(int(s) for s in shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seed the space's generator (None: from the operating system); returns the seed."""
        self._np_random = np.random.default_rng(seed)
        return seed

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """A box in R^n: every element between ``low`` and ``high`` (either may be infinite)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.low = np.full(shape, low, dtype=dtype) if np.ndim(low) == 0 else np.asarray(low, dtype=dtype).copy()
        self.high = np.full(shape, high, dtype=dtype) if np.ndim(high) == 0 else np.asarray(high, dtype=dtype).copy()
        if self.low.shape != tuple(shape) or self.high.shape != tuple(shape):
            raise ValueError(f"low {self.low.shape} and high {self.high.shape} must have the shape {tuple(shape)}")
        if np.any(self.low > self.high):
            raise ValueError("low must not exceed high")
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """Uniform where both bounds are finite; normal, or shifted exponential, where one is not."""
        rng = self.np_random
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        out = rng.normal(size=self.shape)
        both = np.isfinite(low) & np.isfinite(high)
        only_low = np.isfinite(low) & ~np.isfinite(high)
        only_high = ~np.isfinite(low) & np.isfinite(high)
        out[both] = rng.uniform(low[both], high[both])
        out[only_low] = low[only_low] + rng.exponential(size=int(only_low.sum()))
        out[only_high] = high[only_high] - rng.exponential(size=int(only_high.sum()))
        return np.clip(out.astype(self.dtype), self.low, self.high)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype and \
            np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high)


class Discrete(Space):
    """The integers start, start + 1, …, start + n − 1."""

    def __init__(self, n, seed=None, start=0):
        if int(n) < 1:
            raise ValueError("a Discrete space needs n >= 1")
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def sample(self):
        return np.int64(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_)):
            value = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            value = int(x)
        else:
            return False
        return bool(self.start <= value < self.start + self.n)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class MultiDiscrete(Space):
    """One Discrete per element: a batch of steering actions."""

    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        super().__init__(self.nvec.shape, np.int64, seed)

    def sample(self):
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(np.int64)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and np.issubdtype(x.dtype, np.integer) and np.all(x >= 0) and np.all(x < self.nvec))

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)


if _gym_spaces is not None:  # pragma: no cover - the real ones, where they exist
    Box, Discrete, MultiDiscrete, Space = _gym_spaces.Box, _gym_spaces.Discrete, _gym_spaces.MultiDiscrete, _gym_spaces.Space
