"""Gymnasium-shaped environments over a scenario's task: ``Env`` (one world) and ``VectorEnv``
(n worlds stepped in one call, with next-step autoreset). See docs/python.md."""
import numpy as np

from . import _gnplab
from .scenario import _MAX_STEPS, _integer, load_scenario
from .spaces import Box, Discrete, MultiDiscrete

try:  # pragma: no cover - depends on the machine
    import gymnasium
except ImportError:  # pragma: no cover
    gymnasium = None

__all__ = ["Env", "VectorEnv", "OBSERVATION_NAMES"]

#: What each element of an observation is, in order (cm, degrees, cm/step; angles by the thesis's
#: sign convention: negative = the target is to the left of the heading).
OBSERVATION_NAMES = tuple(_gnplab.observation_names)


class _StandInEnv:
    """What gymnasium.Env gives an env, where Gymnasium cannot be imported: ``unwrapped``,
    ``np_random`` (a numpy Generator, seeded by reset(seed=...)), ``with env:``."""

    _np_random = None

    def reset(self, *, seed=None, options=None):
        if seed is not None or self._np_random is None:
            self._np_random = np.random.default_rng(seed)

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


_EnvBase = gymnasium.Env if gymnasium is not None else _StandInEnv
_VectorBase = gymnasium.vector.VectorEnv if gymnasium is not None else _StandInEnv
# Gymnasium's vector wrappers read the autoreset mode as its enum (Gymnasium 1.x).
_NEXT_STEP = getattr(getattr(getattr(gymnasium, "vector", None), "AutoresetMode", None), "NEXT_STEP", "NextStep")


def _observation_space(core):
    return Box(core.observation_low, core.observation_high, shape=(len(OBSERVATION_NAMES),), dtype=np.float32)


def _action_space(core):
    if core.action_kind == "steering":
        return Discrete(len(core.actions_deg))
    limit = core.max_wheel_speed
    return Box(-limit, limit, shape=(2,), dtype=np.float32)


class Env(_EnvBase):
    """One world running a scenario's task, Gymnasium's ``Env`` API exactly.

    ``scenario``: a scenario file, a dict with the same keys, or a loaded :class:`Scenario`.
    ``backend``: ``"kinematic"`` or ``"box2d"`` instead of the scenario's. ``environment``: the name
    of one of the task's environments (or test environments) to start every episode from; none: a
    random start at every reset, drawn from the env's own generator. ``reward``: a reward name
    instead of the task's. ``action``: ``"wheels"`` (the wheel pair, cm/step) or ``"steering"``
    (an index into a Fuzzy-RL controller's heading changes); none: steering for a scenario whose
    controller is a Fuzzy-RL, wheels otherwise. ``max_episode_steps``: the step limit instead of
    the environment's. ``render_mode``: None or ``"rgb_array"``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(self, scenario, *, backend=None, environment=None, reward=None, action=None, max_episode_steps=None,
                 render_mode=None):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        self.scenario = load_scenario(scenario, backend=backend)
        self.render_mode = render_mode
        steps = _integer("max_episode_steps", max_episode_steps, 1, _MAX_STEPS)
        self._core = _gnplab.StepEnv(self.scenario, environment or "", action, reward, steps, render_mode == "rgb_array")
        self.observation_space = _observation_space(self._core)
        self.action_space = _action_space(self._core)

    @property
    def actions_deg(self):
        """The heading changes of the steering actions, degrees/step (empty for wheel actions)."""
        return tuple(self._core.actions_deg)

    @property
    def max_episode_steps(self):
        return self._core.max_episode_steps

    @property
    def state(self):
        """The world after the last reset or step, in double precision (positions in cm)."""
        return self._core.state

    def reset(self, *, seed=None, options=None):
        """Start an episode; ``seed`` reseeds the env's generator (else it goes on drawing).
        ``options`` is accepted and unused. Returns (observation, info)."""
        if seed is not None:
            self._core.seed(seed)  # checks it: a ValueError for anything but an integer 0 to 2**64 - 1
            seed = int(seed)
        super().reset(seed=seed)  # np_random, for code that reads it; gnplab draws from its own generator
        obs = self._core.reset()
        return obs, {"environment": self._core.start_name, "episode_steps": 0}

    def step(self, action):
        """Returns (observation, reward, terminated, truncated, info): ``terminated`` when the
        task's termination rule fired, ``truncated`` at the step limit. A bad action (wrong shape,
        NaN, outside the action space) raises ValueError and changes nothing."""
        obs, reward, terminated, truncated = self._core.step(action)
        return obs, reward, terminated, truncated, {"episode_steps": self._core.episode_steps}

    def render(self):
        """With render_mode="rgb_array": the episode so far as an RGB uint8 array (H, W, 3),
        drawn by the OSMesa renderer like the runs' trace pictures; otherwise None."""
        if self.render_mode is None:
            return None
        return self._core.render()

    def close(self):
        """Nothing to release that garbage collection does not; may be called any number of times."""

    def __repr__(self):
        return f"<gnplab.Env {self.scenario.name} ({self.scenario.backend}, {self._core.action_kind} actions)>"


class VectorEnv(_VectorBase):
    """``num_envs`` worlds of one scenario stepped in one call: numpy in, numpy out, the GIL
    released while C++ steps them. Autoreset is Gymnasium's next-step mode: the step after one
    that ended an env's episode resets that env (its action is ignored, reward 0, flags False).
    ``reset(seed=s)`` seeds env i with s + i (a list: one seed each). Other keywords as :class:`Env`.
    One thread at a time may step a VectorEnv (another gets a RuntimeError): give each thread its own.
    """

    metadata = {"render_modes": [], "autoreset_mode": _NEXT_STEP}

    def __init__(self, scenario, num_envs, *, backend=None, environment=None, reward=None, action=None,
                 max_episode_steps=None):
        if int(num_envs) < 1:
            raise ValueError("num_envs must be at least 1")
        self.scenario = load_scenario(scenario, backend=backend)
        self.num_envs = int(num_envs)
        steps = _integer("max_episode_steps", max_episode_steps, 1, _MAX_STEPS)
        self._core = _gnplab.StepEnvBatch(self.scenario, self.num_envs, environment or "", action, reward, steps)
        self.single_observation_space = _observation_space(self._core)
        self.single_action_space = _action_space(self._core)
        n = self.num_envs
        self.observation_space = Box(np.tile(self.single_observation_space.low, (n, 1)),
                                     np.tile(self.single_observation_space.high, (n, 1)), dtype=np.float32)
        if isinstance(self.single_action_space, Discrete):
            self.action_space = MultiDiscrete(np.full(n, self.single_action_space.n))
        else:
            self.action_space = Box(np.tile(self.single_action_space.low, (n, 1)), np.tile(self.single_action_space.high, (n, 1)),
                                    dtype=np.float32)
        self.render_mode = None
        self.closed = False

    def reset(self, *, seed=None, options=None):
        """Reset every env; returns (observations (num_envs, 21), infos)."""
        obs = self._core.reset(seed)
        if isinstance(seed, (int, np.integer)):
            self._np_random = np.random.default_rng(int(seed))
        return obs, {}

    def step(self, actions):
        """Returns (observations, rewards, terminations, truncations, infos) as arrays of num_envs."""
        obs, rewards, terminated, truncated = self._core.step(actions)
        return obs, rewards, terminated, truncated, {}

    def close(self, **kwargs):
        self.closed = True

    def __repr__(self):
        return f"<gnplab.VectorEnv {self.scenario.name} x{self.num_envs}>"


if gymnasium is not None:  # pragma: no cover
    gymnasium.register(id="gnplab/Scenario-v0", entry_point="gnplab.env:Env", vector_entry_point="gnplab.env:VectorEnv")
