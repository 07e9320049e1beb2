"""gnplab.Env: the same world, reward and rules as a run; bad input is a Python exception."""
import subprocess

import numpy as np
import pytest

import gnplab
from conftest import GNPLAB, SOURCE

S = SOURCE / "scenarios"


def test_the_version_is_the_commands():
    out = subprocess.run([GNPLAB, "--version"], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["gnplab", gnplab.__version__]


def test_an_env_steps_the_world_a_run_steps():
    # The constant controller's run and an Env driven by the same wheel pair pass through the
    # same states, to the last bit (the Env's state is in double precision).
    result = gnplab.run(S / "constant_circle.yaml")
    trace = result.episodes[0].trace
    env = gnplab.Env(S / "constant_circle.yaml", environment=result.episodes[0].environment)
    obs, _ = env.reset()
    controller = result.controller
    for row in trace[1:]:
        obs = env.step(controller.act(obs))[0]
        s = env.state
        assert (s["step"], *s["robot_position"], *s["ball_position"]) == (row["step"], row["robot_x"], row["robot_y"],
                                                                          row["ball_x"], row["ball_y"])
        assert s["robot_heading_deg"] == row["heading_deg"]


def test_the_reward_is_the_tasks_pseudo_code_7():
    # sec3_3's reward (Pseudo code 7) recomputed from the observed angles, independently of gnplab.
    env = gnplab.Env(S / "sec3_3_fuzzy_rl.yaml")
    obs, _ = env.reset(seed=3)
    env.action_space.seed(3)
    positive = 0
    for _ in range(300):
        new, reward, *_ = env.step(env.action_space.sample())
        old_a, new_a = float(obs[0]), float(new[0])
        closer = (old_a < 0 and new_a < 0 and new_a > old_a) or (old_a > 0 and new_a > 0 and new_a < old_a)
        expected = 30 * (1 - new_a / old_a) if closer else (10.0 if abs(new_a) < 1 else 0.0)
        assert reward == pytest.approx(expected, abs=1e-3)
        positive += reward > 0
        obs = new
    assert positive > 30
    none = gnplab.Env(S / "sec3_3_fuzzy_rl.yaml", reward="none")
    none.reset(seed=3)
    assert all(none.step(a)[1] == 0.0 for a in [0, 5, 6] * 20)


def test_a_steering_action_turns_by_its_heading_change_at_the_controllers_speed():
    env = gnplab.Env(S / "sec3_3_fuzzy_rl.yaml", environment="start" if "start" in gnplab.load_scenario(
        S / "sec3_3_fuzzy_rl.yaml").environments else None)
    assert env.actions_deg == (0, 1, -1, 5, -5, 25, -25)
    env.reset(seed=1)
    for k, turn in enumerate(env.actions_deg):
        before = env.state["robot_heading_deg"]
        env.step(k)
        change = (env.state["robot_heading_deg"] - before + 180) % 360 - 180
        assert change == pytest.approx(turn, abs=1e-9)
        assert env.state["robot_speed"] == pytest.approx(0.6)


def test_termination_is_the_tasks_rule_and_truncation_the_step_limit():
    env = gnplab.Env(S / "sec3_4_gnp.yaml", environment="start", action="wheels")
    obs, _ = env.reset()
    for t in range(500):  # chase the ball with a proportional turn
        turn = float(np.clip(obs[0] * 0.05, -1, 1))
        obs, _, terminated, truncated, info = env.step([1.5 + turn, 1.5 - turn])
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert obs[1] <= 7.0  # ball_reached: within 7 cm of the robot centre
    assert info["episode_steps"] == t + 1
    with pytest.raises(RuntimeError, match="call reset"):
        env.step([0, 0])

    short = gnplab.Env(S / "constant_circle.yaml", max_episode_steps=5)
    short.reset()
    flags = [short.step([1, 1])[2:4] for _ in range(5)]
    assert flags == [(False, False)] * 4 + [(False, True)]


def test_the_ball_placement_rule_draws_from_the_envs_own_generator():
    def placements(seed):  # where the rule put the ball in 400 steps
        env = gnplab.Env(S / "ch4_fuzzy_rl_walls_band.yaml")
        obs, _ = env.reset(seed=seed)
        balls, last = [], (obs[17], obs[18])
        for _ in range(400):
            obs = env.step(0)[0]
            if np.hypot(obs[17] - last[0], obs[18] - last[1]) > 1:
                balls.append((float(obs[17]), float(obs[18])))
            last = (obs[17], obs[18])
        return balls

    np.random.seed(0)
    a = placements(11)
    np.random.seed(99)  # a global generator changes nothing
    assert placements(11) == a and len(a) >= 1
    assert placements(12) != a


def test_bad_actions_raise_value_errors_and_change_nothing():
    env = gnplab.Env(S / "chase_baseline.yaml")
    env.reset(seed=5)
    state = env.state
    for bad, text in [([np.nan, 0], "not a finite number"), ([1, 2, 3], r"shape \(2,\)"), ([3.5, 0], "outside the action space"),
                      ([[1, 1]], r"shape \(2,\)"), ("fast", "two numbers"), ([0, -np.inf], "not a finite number")]:
        with pytest.raises(ValueError, match=text):
            env.step(bad)
        assert env.state == state
    env.step(np.float32([3.0, -3.0]))  # the bounds themselves are inside

    steer = gnplab.Env(S / "sec3_3_fuzzy_rl.yaml")
    steer.reset(seed=5)
    for bad, text in [(7, "outside the action space"), (-1, "outside the action space"), (1.0, "integer index"),
                      (np.array([1, 2]), "one integer index"), ("2", "integer index")]:
        with pytest.raises(ValueError, match=text):
            steer.step(bad)
    with pytest.raises(ValueError, match=r"shape \(1, 1\)"):
        steer.step(np.array([[1]]))
    steer.step(np.int64(3))
    steer.step(np.array(3))


def test_bad_arguments_and_scenarios_raise_python_exceptions():
    with pytest.raises(ValueError, match="has no environment 'nowhere'"):
        gnplab.Env(S / "sec3_4_gnp.yaml", environment="nowhere")
    with pytest.raises(ValueError, match="fuzzy_rl controller"):
        gnplab.Env(S / "chase_baseline.yaml", action="steering")
    with pytest.raises(ValueError, match="render_mode"):
        gnplab.Env(S / "chase_baseline.yaml", render_mode="human")
    with pytest.raises(ValueError, match="reward must be one of"):
        gnplab.Env(S / "chase_baseline.yaml", reward="goals")
    env = gnplab.Env(S / "chase_baseline.yaml")
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0, 0])
    for seed in (-1, 2**64, 1.5):
        with pytest.raises(ValueError, match="seed"):
            env.reset(seed=seed)
    env.reset(seed=np.uint32(7))
    for bad in [dict(seed=-1), dict(seed=2**64), dict(steps=0), dict(steps=5.0), dict(threads=-1), dict(backend="mujoco")]:
        with pytest.raises(ValueError, match=next(iter(bad))):
            gnplab.load_scenario(S / "chase_baseline.yaml", **bad)
    for bad in (0, 5.0, 2**63):
        with pytest.raises(ValueError, match="max_episode_steps"):
            gnplab.Env(S / "chase_baseline.yaml", max_episode_steps=bad)

    controller = gnplab.Controller.from_scenario(S / "chase_baseline.yaml")  # a path, as everywhere
    obs = env.reset(seed=1)[0]
    assert np.all(np.isfinite(controller.act(obs)))
    obs[3] = np.nan
    with pytest.raises(ValueError, match="wall_distance_cm is not a finite number"):
        controller.act(obs)

    with pytest.raises(gnplab.ScenarioError) as e:
        gnplab.Env({"version": 2, "world": {"backend": "kinematic"}, "controller": {"type": "chase", "gian": 1}})
    assert isinstance(e.value, ValueError)
    assert (e.value.file, e.value.key) == ("<scenario dict>", "controller.gian")
    assert e.value.line > 1 and e.value.column > 1 and "unknown key" in e.value.message


def test_a_scenario_file_error_carries_file_line_column_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 2\nworld:\n  backend: kinematc\n")
    with pytest.raises(gnplab.ScenarioError) as e:
        gnplab.load_scenario(bad)
    assert (e.value.file, e.value.line, e.value.column, e.value.key) == (str(bad), 3, 12, "world.backend")
    assert str(e.value).startswith(f"{bad}:3:12: error: world.backend:")
    with pytest.raises(gnplab.ScenarioError, match="cannot open file") as e:
        gnplab.load_scenario(tmp_path / "missing.yaml")
    assert e.value.line is None
    with pytest.raises(TypeError):
        gnplab.load_scenario(42)


def test_overrides_change_what_they_name():
    s = gnplab.load_scenario(S / "ch5_gnp_fuzzy_rl.yaml", seed=9, backend="box2d", steps=50)
    assert (s.seed, s.backend, s.steps) == (9, "box2d", 50 * len(s.environments))
    assert gnplab.Env(s).max_episode_steps == 50
    with pytest.raises(ValueError, match="backend"):
        gnplab.load_scenario(S / "ch5_gnp_fuzzy_rl.yaml", backend="mujoco")
