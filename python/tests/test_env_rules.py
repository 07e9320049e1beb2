"""Gymnasium's env-checker rules, written out (Gymnasium cannot be installed here), on every
shipped scenario: spaces, dtypes, reset and step signatures, seeding and RNG state, flags, render,
close."""
import numpy as np
import pytest

import gnplab
from conftest import SCENARIOS

STEPS = 60  # enough to leave the start, little enough for 28 scenarios × 2 backends


def actions(env, count, seed):
    env.action_space.seed(seed)
    return [env.action_space.sample() for _ in range(count)]


def rollout(env, seed, acts):
    obs, info = env.reset(seed=seed)
    out = [obs]
    for a in acts:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((obs, reward, terminated, truncated))
        if terminated or truncated:
            break
    return out


def same(a, b):
    assert len(a) == len(b)
    np.testing.assert_array_equal(a[0], b[0])
    for x, y in zip(a[1:], b[1:]):
        np.testing.assert_array_equal(x[0], y[0])
        assert x[1:] == y[1:]


@pytest.fixture(params=SCENARIOS, ids=lambda p: p.stem)
def scenario(request):
    return gnplab.load_scenario(request.param)


@pytest.mark.parametrize("backend", ["kinematic", "box2d"])
def test_spaces_reset_and_step_follow_the_api(scenario, backend):
    env = gnplab.Env(scenario, backend=backend)
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.shape == (21,) and obs_space.dtype == np.float32
    assert obs_space.low.dtype == np.float32 and obs_space.high.dtype == np.float32
    if scenario.controller == "fuzzy_rl":
        assert isinstance(act_space, gnplab.spaces.Discrete) and act_space.n == len(env.actions_deg)
    else:
        assert act_space.shape == (2,) and act_space.dtype == np.float32
    result = env.reset(seed=7, options={})
    assert isinstance(result, tuple) and len(result) == 2
    obs, info = result
    assert isinstance(info, dict)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs in obs_space
    for a in actions(env, STEPS, 1):
        assert a in act_space
        result = env.step(a)
        assert isinstance(result, tuple) and len(result) == 5
        obs, reward, terminated, truncated, info = result
        assert obs.dtype == np.float32 and obs_space.contains(obs), obs
        assert isinstance(reward, float) and np.isfinite(reward)
        assert type(terminated) is bool and type(truncated) is bool
        assert isinstance(info, dict)
        if terminated or truncated:
            obs, info = env.reset()
            assert obs in obs_space
    env.close()
    env.close()  # twice is allowed


def test_reset_with_a_seed_is_deterministic_and_keeps_the_rng_state(scenario):
    env = gnplab.Env(scenario)
    acts = actions(env, STEPS, 2)
    first = rollout(env, 123, acts)
    same(first, rollout(env, 123, acts))  # the same seed: the same episode
    # A reset without a seed goes on drawing from the generator the seed left: after seed 123 it
    # gives the same start every time, and not the seeded one.
    env.reset(seed=123)
    after_123, _ = env.reset()
    env.reset(seed=123)
    np.testing.assert_array_equal(env.reset()[0], after_123)
    # Another env of the same scenario, seeded alike, gives the same episode: nothing global.
    same(first, rollout(gnplab.Env(scenario), 123, acts))


def test_different_seeds_give_different_random_starts(scenario):
    env = gnplab.Env(scenario)
    starts = {env.reset(seed=s)[0].tobytes() for s in range(5)}
    assert len(starts) == 5
    fixed = gnplab.Env(scenario, environment=scenario.environments[0])
    assert fixed.reset(seed=1)[0].tobytes() == fixed.reset(seed=2)[0].tobytes()  # a named start is that start


def test_render_returns_the_pitch_as_rgb(scenario):
    if not gnplab.WITH_RENDER:
        env = gnplab.Env(scenario, render_mode="rgb_array")
        env.reset(seed=4)
        with pytest.raises(RuntimeError, match="built without pictures"):
            env.render()
        return
    assert "rgb_array" in gnplab.Env.metadata["render_modes"] and gnplab.Env.metadata["render_fps"] > 0
    env = gnplab.Env(scenario, render_mode="rgb_array")
    env.reset(seed=4)
    for a in actions(env, 10, 4):
        env.step(a)
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[0] > 100 and frame.shape[1] > 100
    packed = frame[::2, ::2].astype(np.uint32) @ np.array([1 << 16, 1 << 8, 1], dtype=np.uint32)
    assert len(np.unique(packed)) > 4  # the pitch, lines, robot, ball: not a blank frame
    assert gnplab.Env(scenario).render() is None  # no render mode: nothing
