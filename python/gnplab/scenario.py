"""Scenarios from Python: a file, a dict with a scenario file's keys, or one already loaded."""
import json
import os
from collections.abc import Mapping

import numpy as np

from . import _gnplab

__all__ = ["Scenario", "load_scenario"]

Scenario = _gnplab.Scenario


_MAX_STEPS = 100_000_000  # an episode's most steps, as gnplab run's --steps


def _integer(name, value, low, high):
    """An option as gnplab run takes it: None, or an integer in [low, high] (a ValueError otherwise)."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not low <= value <= high:
        raise ValueError(f"{name} must be an integer from {low} to {high}, not {value!r}")
    return int(value)


def load_scenario(scenario, *, seed=None, backend=None, steps=None, threads=None):
    """Read and validate a scenario. ``scenario``: a path, a dict with the keys of a scenario file
    (docs/scenarios.md; its relative paths are read from the current folder), or a
    :class:`Scenario` (returned as is without overrides). ``seed``, ``backend``, ``steps`` and
    ``threads`` override the file as ``gnplab run``'s options do. A bad scenario raises
    :class:`gnplab.ScenarioError` with its file, line, column and key."""
    seed = _integer("seed", seed, 0, 2**63 - 1)
    steps = _integer("steps", steps, 1, _MAX_STEPS)
    threads = _integer("threads", threads, 0, 256)
    if backend is not None and backend not in ("kinematic", "box2d"):
        raise ValueError(f"backend must be 'kinematic' or 'box2d', not {backend!r}")
    if isinstance(scenario, Scenario):
        if seed is None and backend is None and steps is None and threads is None:
            return scenario
        return scenario.with_overrides(seed=seed, backend=backend, steps=steps, threads=threads)
    if isinstance(scenario, Mapping):
        try:
            text = json.dumps(scenario, indent=1)  # JSON is YAML: the same reader checks it
        except TypeError as e:
            raise TypeError(f"a scenario dict holds plain numbers, strings, lists and dicts: {e}") from None
        return _gnplab._parse_scenario(text, "<scenario dict>", seed, backend, steps, threads)
    if not isinstance(scenario, (str, os.PathLike)):
        raise TypeError(f"a scenario is a path, a dict or a gnplab.Scenario, not {type(scenario).__name__}")
    return _gnplab._load_scenario(os.fspath(scenario), seed, backend, steps, threads)
