"""Runs and evolutions from Python, with the CLI's outputs: ``run``, ``resume``, and what they
return; traces and GNP individuals read back."""
import json
import os
import pathlib
import tempfile

import numpy as np

from . import _gnplab
from .scenario import _integer, load_scenario

__all__ = ["run", "resume", "RunResult", "Episode", "read_trace", "load_individual", "Controller", "Individual",
           "TRACE_COLUMNS"]

Controller = _gnplab.Controller
Individual = _gnplab.Individual
_controller_from_scenario = _gnplab.Controller.from_scenario
# A path or a dict too, as everywhere else.
Controller.from_scenario = staticmethod(lambda scenario: _controller_from_scenario(load_scenario(scenario)))
Controller.from_scenario.__doc__ = _controller_from_scenario.__doc__

#: The columns of a trace (trace.csv): the state after each step and the wheel command of the step.
TRACE_COLUMNS = ("step", "robot_x", "robot_y", "heading_deg", "speed", "left_wheel", "right_wheel", "ball_x", "ball_y")
_TRACE_DTYPE = np.dtype([("step", np.int64)] + [(name, np.float64) for name in TRACE_COLUMNS[1:]])


def _structured(rows):
    out = np.empty(len(rows), dtype=_TRACE_DTYPE)
    for i, name in enumerate(TRACE_COLUMNS):
        out[name] = rows[:, i]
    return out


def read_trace(path):
    """A trace CSV (trace.csv, trace_ENV.csv) as a numpy structured array with the fields of
    TRACE_COLUMNS: ``t = read_trace(p); t["robot_x"]``. Bad content raises ValueError naming the
    file, line and column."""
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return _structured(_gnplab._parse_trace(text, path))


def load_individual(path, scenario):
    """A GNP individual file (best_individual.yaml) of the scenario's node list."""
    return _gnplab._load_individual(os.fspath(path), load_scenario(scenario))


class Episode:
    """One episode of a run: ``environment``, ``test`` (a held-out test), ``steps``, ``terminated``,
    ``metrics`` (name → value) and ``trace`` (a structured array as read_trace returns; a long
    episode keeps every ``trace_stride``-th step)."""

    def __init__(self, d):
        self.environment = d["environment"]
        self.test = d["test"]
        self.steps = d["steps"]
        self.terminated = d["terminated"]
        self.metrics = d["metrics"]
        self.trace = _structured(d["trace"])
        self.trace_stride = d["trace_stride"]

    def __repr__(self):
        return f"<Episode {'test ' if self.test else ''}{self.environment}: {self.steps} steps>"


class RunResult:
    """What a run or an evolution produced.

    ``summary``: summary.json as a dict (None when the scenario writes none). ``generations``: an
    evolution's generations as numpy arrays by field (generation, best, mean, worst, top,
    hill_climbed, ...; empty for a run). ``tested``: the fittest re-tested on the held-out tests,
    best first (dicts with the individual). ``individual``: the chosen GNP individual (None for a
    run). ``controller``: the controller as the run ended (trained) or the chosen individual's.
    ``episodes``: the run's episodes (for an evolution, the chosen individual's). ``metrics``:
    {"training": ..., "test": ...} means. ``folder``: the output folder (None for a run without
    ``out``). ``outcome``: "complete" (a run stopped from Python raises instead of
    returning).
    """

    def __init__(self, d, folder, summary):
        self.outcome = d["outcome"]
        self.folder = folder
        self.summary = summary
        self.scenario = d["scenario"]
        self.written = [pathlib.Path(p) for p in d["written"]] if folder is not None else []
        self.picture_error = d["picture_error"] or None
        self.interrupted = bool(d.get("interrupted", False))
        self.episodes = [Episode(e) for e in d.get("episodes", [])]
        self.metrics = {"training": d.get("training_metrics", {}), "test": d.get("test_metrics", {})}
        self.controller = d.get("controller")
        self.individual = d.get("individual")
        self.tested = d.get("tested", [])
        gens = d.get("generations", [])
        self.generations = {key: np.array([g[key] for g in gens]) for key in (gens[0] if gens else {})}
        self.evolution_wall_time_s = d.get("evolution_wall_time_s", 0.0)
        self.world_steps = d.get("world_steps", 0)

    def __repr__(self):
        what = f"{len(self.generations.get('generation', []))} generations" if self.generations else f"{len(self.episodes)} episodes"
        return f"<gnplab.RunResult {self.scenario.name}: {self.outcome}, {what}>"


def _check_callback(on_generation):
    if on_generation is not None and not callable(on_generation):
        raise TypeError(f"on_generation must be callable, not {type(on_generation).__name__}")


def _result(d, folder):
    summary_path = pathlib.Path(d["folder"]) / "summary.json"
    summary = json.loads(summary_path.read_text(encoding="utf-8")) if summary_path.exists() else None
    return RunResult(d, folder, summary)


def run(scenario, out=None, *, seed=None, backend=None, threads=None, steps=None, on_generation=None):
    """Run a scenario as ``gnplab run`` does: evolve it if it evolves, else run its controller on
    its environments and tests. ``out``: the output folder to write (the CLI's files, byte for
    byte); None: the run's outputs go to a temporary folder that is removed, the results are
    returned all the same. ``seed``, ``backend``, ``threads``, ``steps`` override the scenario.
    ``on_generation(stats)`` is called after every generation with its figures (generation,
    generations, best, mean, worst, top, elapsed_s, ...); an exception raised there (a
    KeyboardInterrupt too) stops the run cleanly, as a signal stops ``gnplab run``: the folder gets
    a checkpoint and what was done, ``resume(out)`` goes on, and the exception propagates (without
    ``out`` there is nothing to resume: the temporary folder goes with the exception).
    """
    _check_callback(on_generation)
    loaded = load_scenario(scenario, seed=seed, backend=backend, steps=steps, threads=threads)
    if out is not None:
        return _result(_gnplab._run(loaded, os.fspath(out), on_generation), pathlib.Path(out).resolve())
    with tempfile.TemporaryDirectory(prefix="gnplab-run-") as tmp:
        return _result(_gnplab._run(loaded, os.path.join(tmp, "run"), on_generation), None)


def resume(out, *, threads=None, on_generation=None):
    """Go on with the interrupted run whose folder is ``out`` (``gnplab run --resume``); it ends
    exactly as the uninterrupted run would have."""
    _check_callback(on_generation)
    return _result(_gnplab._resume(os.fspath(out), _integer("threads", threads, 0, 256), on_generation), pathlib.Path(out).resolve())

