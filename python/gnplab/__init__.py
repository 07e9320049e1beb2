"""gnplab: Genetic Network Programming with Fuzzy-RL nodes for robot soccer, from Python.

    import gnplab
    env = gnplab.Env("scenarios/sec3_3_fuzzy_rl.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

    result = gnplab.run("scenarios/ch5_gnp_fuzzy_rl.yaml", "out/ch5", on_generation=print)

The reference is docs/python.md.
"""
try:
    import numpy  # noqa: F401
    from . import _gnplab
except ImportError as e:  # another interpreter than the one gnplab was built for (a pyenv or conda python3)
    import sys

    from ._build import PYTHON_EXECUTABLE

    raise ImportError(f"{e}: gnplab was built for {PYTHON_EXECUTABLE} and this is {sys.executable}; run it with "
                      f"{PYTHON_EXECUTABLE}, or rebuild with cmake -DPython3_EXECUTABLE={sys.executable} "
                      "(that interpreter needs numpy)") from e
from .env import OBSERVATION_NAMES, Env, VectorEnv
from .errors import GnplabError, OutputRefused, PhysicsFault, RunStopped, ScenarioError
from .runs import TRACE_COLUMNS, Controller, Episode, Individual, RunResult, load_individual, read_trace, resume, run
from .scenario import Scenario, load_scenario

__version__ = _gnplab.__version__
#: False for a build without pictures: Env.render() then raises.
WITH_RENDER = _gnplab.with_render

__all__ = ["Env", "VectorEnv", "OBSERVATION_NAMES", "Scenario", "load_scenario", "run", "resume", "RunResult", "Episode",
           "Controller", "Individual", "load_individual", "read_trace", "TRACE_COLUMNS", "GnplabError", "ScenarioError",
           "PhysicsFault", "OutputRefused", "RunStopped", "WITH_RENDER", "__version__"]
