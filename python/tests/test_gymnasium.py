"""Where Gymnasium can be imported (not from Debian): its own env checker and vector wrappers accept
gnplab's envs. Elsewhere test_env_rules.py checks the same rules itself."""
import numpy as np
import pytest

import gnplab
from conftest import SOURCE

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

S = SOURCE / "scenarios"


@pytest.mark.parametrize("name", ["sec3_3_fuzzy_rl", "ch5_gnp_fuzzy_rl", "sec3_4_gnp", "ch4_fuzzy_rl_walls_band"])
def test_gymnasiums_env_checker_passes(name):
    env = gnplab.Env(S / f"{name}.yaml", render_mode="rgb_array" if gnplab.WITH_RENDER else None)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=not gnplab.WITH_RENDER)


def test_make_and_the_vector_wrappers_take_gnplab_envs():
    env = gymnasium.make("gnplab/Scenario-v0", scenario=str(S / "ch5_gnp_fuzzy_rl.yaml"))
    env.reset(seed=1)
    env.step(env.action_space.sample())
    vec = gymnasium.wrappers.vector.RecordEpisodeStatistics(gnplab.VectorEnv(S / "chase_baseline.yaml", 3, max_episode_steps=4))
    vec.reset(seed=0)
    infos = [vec.step(np.zeros((3, 2)))[4] for _ in range(5)]
    assert "episode" in infos[3] and list(infos[3]["episode"]["l"]) == [4, 4, 4]  # ended at step 4
    gymnasium.wrappers.vector.NormalizeObservation(gnplab.VectorEnv(S / "chase_baseline.yaml", 2)).reset(seed=0)
