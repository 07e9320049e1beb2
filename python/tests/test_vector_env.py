"""gnplab.VectorEnv: n worlds in one call, each exactly the Env it stands for, with next-step autoreset."""
import numpy as np
import pytest

import gnplab
from conftest import SOURCE

S = SOURCE / "scenarios"


@pytest.mark.parametrize("name", ["sec3_3_fuzzy_rl", "ch5_gnp_fuzzy_rl", "sec3_4_gnp"])
def test_each_env_of_the_batch_is_the_env_seeded_with_seed_plus_its_index(name):
    n, steps = 4, 30
    vec = gnplab.VectorEnv(S / f"{name}.yaml", n, max_episode_steps=12)
    assert vec.num_envs == n and vec.observation_space.shape == (n, 21)
    obs, infos = vec.reset(seed=40)
    assert obs.shape == (n, 21) and obs.dtype == np.float32 and isinstance(infos, dict)
    vec.action_space.seed(1)
    batch_actions = [vec.action_space.sample() for _ in range(steps)]
    singles = [gnplab.Env(S / f"{name}.yaml", max_episode_steps=12) for _ in range(n)]
    expected = [env.reset(seed=40 + i)[0] for i, env in enumerate(singles)]
    np.testing.assert_array_equal(obs, np.stack(expected))
    ended = [False] * n
    for actions in batch_actions:
        obs, rewards, terminated, truncated, _ = vec.step(actions)
        assert rewards.dtype == np.float64 and terminated.dtype == np.bool_ and truncated.dtype == np.bool_
        for i, env in enumerate(singles):
            if ended[i]:  # next-step autoreset: this step resets env i
                o, r, te, tr = env.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, _ = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert (rewards[i], terminated[i], truncated[i]) == (r, te, tr)
            ended[i] = te or tr
    assert vec.observation_space.contains(obs)


def test_the_step_after_an_episode_ends_resets_it_and_ignores_its_action():
    vec = gnplab.VectorEnv(S / "chase_baseline.yaml", 2, max_episode_steps=3)
    vec.reset(seed=1)
    for _ in range(2):
        vec.step(np.zeros((2, 2)))
    _, _, terminated, truncated, _ = vec.step(np.zeros((2, 2)))
    assert list(truncated) == [True, True] and not terminated.any()
    obs, rewards, terminated, truncated, _ = vec.step(np.full((2, 2), np.nan))  # ignored: both reset
    assert not rewards.any() and not terminated.any() and not truncated.any()
    assert vec.observation_space.contains(obs)


def test_bad_actions_name_the_env_and_step_none():
    vec = gnplab.VectorEnv(S / "chase_baseline.yaml", 3)
    ref = gnplab.VectorEnv(S / "chase_baseline.yaml", 3)
    vec.reset(seed=2), ref.reset(seed=2)
    good = np.full((3, 2), 1.0)
    bad = good.copy()
    bad[2, 1] = 9.0
    with pytest.raises(ValueError, match="env 2: the right wheel speed 9 is outside"):
        vec.step(bad)
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        vec.step(np.ones((2, 2)))
    np.testing.assert_array_equal(vec.step(good)[0], ref.step(good)[0])  # the refused steps moved nothing
    steer = gnplab.VectorEnv(S / "sec3_3_fuzzy_rl.yaml", 2)
    steer.reset(seed=0)
    with pytest.raises(ValueError, match="env 1: the action 7 is outside the action space: 0 to 6"):
        steer.step([0, 7])
    with pytest.raises(ValueError, match="integer indices"):
        steer.step(np.array([0.0, 6.0]))
    steer.step(np.array([0, 6]))


def test_one_thread_at_a_time_steps_a_vector_env():
    import threading

    vec = gnplab.VectorEnv(S / "ch5_gnp_fuzzy_rl.yaml", 64, backend="box2d")
    vec.reset(seed=0)
    actions = np.ones((64, 2))
    errors = []

    def work():
        try:
            for _ in range(100):
                vec.step(actions)
        except RuntimeError as e:
            errors.append(str(e))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # Whether the two ever met depends on the scheduler; if they did, one was refused, never both let in.
    assert all("another thread" in e for e in errors)
    assert vec.observation_space.contains(vec.step(actions)[0])


def test_reset_takes_one_seed_a_list_or_none():
    vec = gnplab.VectorEnv(S / "sec3_3_fuzzy_rl.yaml", 3)
    a = vec.reset(seed=[5, None, 7])[0]
    b = vec.reset(seed=[5, None, 7])[0]
    np.testing.assert_array_equal(a[[0, 2]], b[[0, 2]])
    np.testing.assert_array_equal(a[2], gnplab.Env(S / "sec3_3_fuzzy_rl.yaml").reset(seed=7)[0])
    with pytest.raises(ValueError, match="one seed per env"):
        vec.reset(seed=[1, 2])
    unseeded = gnplab.VectorEnv(S / "sec3_3_fuzzy_rl.yaml", 3).reset()[0]
    assert len({row.tobytes() for row in unseeded}) == 3  # unseeded, each env has its own stream
    np.testing.assert_array_equal(unseeded, gnplab.VectorEnv(S / "sec3_3_fuzzy_rl.yaml", 3).reset()[0])
