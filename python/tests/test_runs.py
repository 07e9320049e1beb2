"""gnplab.run and gnplab.resume: the CLI's outputs byte for byte, results as Python objects,
progress, a clean stop from Python, trained and evolved controllers that act."""
import json
import subprocess

import numpy as np
import pytest

import gnplab
from conftest import GNPLAB, SOURCE

S = SOURCE / "scenarios"


def comparable(folder):
    """Every file's bytes, but how the run ran (summary.json's execution, generations.csv's last two
    columns: the cache's hits, which a resumed run's empty cache changes, and the wall times)."""
    out = {}
    for f in sorted(p for p in folder.iterdir() if p.is_file()):
        data = f.read_bytes()
        if f.name == "summary.json":
            j = json.loads(data)
            j.pop("execution", None)
            data = json.dumps(j, sort_keys=True).encode()
        elif f.name == "generations.csv":
            data = b"\n".join(line.rsplit(b",", 2)[0] for line in data.splitlines())
        out[f.name] = data
    return out


def cli(scenario, out, *args):
    subprocess.run([GNPLAB, "run", str(scenario), "--out", str(out), "--quiet", *args], check=True)


def test_an_evolution_from_python_writes_what_the_cli_writes(tmp_path, short_evolution):
    cli(short_evolution, tmp_path / "cli")
    seen = []
    result = gnplab.run(short_evolution, tmp_path / "py", on_generation=seen.append)
    expected = comparable(tmp_path / "cli")
    assert comparable(tmp_path / "py") == expected and "individual.yaml" in expected
    assert ("fitness.png" in expected) == gnplab.WITH_RENDER
    assert result.outcome == "complete" and result.folder == (tmp_path / "py").resolve()

    # Progress: one call per generation with its figures; the results are the files' numbers.
    assert [g["generation"] for g in seen] == list(range(1, 7)) and all(g["generations"] == 6 for g in seen)
    rows = [line.split(",") for line in (tmp_path / "cli" / "generations.csv").read_text().splitlines()[1:]]
    np.testing.assert_array_equal(result.generations["best"], [float(r[1]) for r in rows])
    assert [g["best"] for g in seen] == list(result.generations["best"])
    assert result.summary["chosen"]["fitness"] == result.individual.fitness == result.tested[0]["fitness"]
    metrics = {k: np.nan if v is None else v for k, v in result.summary["test_metrics"].items()}  # JSON null: no value
    assert metrics == pytest.approx(result.metrics["test"], nan_ok=True)
    assert result.individual.to_yaml() == (tmp_path / "cli" / "individual.yaml").read_text()

    # The episodes are the chosen individual's, with the traces of the trace files.
    wall1 = next(e for e in result.episodes if e.environment == "wall1")
    t = gnplab.read_trace(tmp_path / "py" / "trace_wall1.csv")
    np.testing.assert_array_equal(t, wall1.trace)
    assert wall1.steps == 200 and t["step"][-1] == 200


def test_a_training_run_from_python_writes_what_the_cli_writes_and_its_controller_acts(tmp_path):
    scenario = S / "sec3_3_fuzzy_rl.yaml"
    cli(scenario, tmp_path / "cli", "--steps", "3000")
    result = gnplab.run(scenario, tmp_path / "py", steps=3000)
    assert comparable(tmp_path / "py") == comparable(tmp_path / "cli")
    # The trained controller, in an Env, turns towards the ball: its mean |angle from ball| after
    # the first 50 steps is far below a random policy's (about 90 degrees).
    controller = result.controller
    assert controller.name == "fuzzy_rl" and len(controller.learned_values) > 0
    env = gnplab.Env(scenario, action="wheels")
    angles = []
    for seed in range(5):
        obs, _ = env.reset(seed=seed)
        controller.reset(seed)
        for t in range(200):
            obs, *_ = env.step(controller.act(obs))
            if t >= 50:
                angles.append(abs(float(obs[0])))
    assert np.mean(angles) < 30


def test_an_exception_in_on_generation_stops_the_run_cleanly_and_resume_ends_as_the_whole_run(tmp_path, short_evolution):
    whole = gnplab.run(short_evolution, tmp_path / "whole")

    class Enough(Exception):
        pass

    def stop_at_3(g):
        if g["generation"] == 3:
            raise Enough("stop here")

    with pytest.raises(Enough, match="stop here"):
        gnplab.run(short_evolution, tmp_path / "part", on_generation=stop_at_3)
    checkpoint = tmp_path / "part.checkpoint.yaml"
    assert checkpoint.exists()
    summary = json.loads((tmp_path / "part" / "summary.json").read_text())
    assert summary["evolution"]["interrupted"] is True and summary["evolution"]["generations_done"] == 3

    seen = []
    resumed = gnplab.resume(tmp_path / "part", on_generation=lambda g: seen.append(g["generation"]))
    assert seen == [4, 5, 6] and not checkpoint.exists()
    assert comparable(tmp_path / "part") == comparable(tmp_path / "whole")
    np.testing.assert_array_equal(resumed.generations["best"], whole.generations["best"])


def test_a_run_without_a_folder_returns_its_results_and_leaves_nothing(tmp_path, short_evolution, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", None)
    result = gnplab.run(short_evolution, seed=4)
    assert result.folder is None and result.summary["seed"] == 4 and len(result.generations["generation"]) == 6
    assert list(tmp_path.iterdir()) == []
    # The chosen individual saved, read back and run acts as the one returned.
    path = tmp_path / "best.yaml"
    result.individual.save(path)
    again = gnplab.load_individual(path, short_evolution)
    assert again.connections == result.individual.connections
    obs = gnplab.Env(short_evolution, environment="wall1").reset()[0]
    np.testing.assert_array_equal(again.controller().act(obs), result.individual.controller().act(obs))


def test_errors_of_runs_are_python_exceptions(tmp_path, short_evolution):
    with pytest.raises(gnplab.ScenarioError, match="cannot open file"):
        gnplab.run(tmp_path / "missing.yaml")
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(gnplab.OutputRefused):
        gnplab.run(short_evolution, tmp_path / "file")
    with pytest.raises(gnplab.ScenarioError, match="no checkpoint to resume from"):
        gnplab.resume(tmp_path / "nothing_to_resume")
    bad = tmp_path / "bad.csv"
    bad.write_text("step,robot_x,robot_y,heading_deg,speed,left_wheel,right_wheel,ball_x,ball_y\n0,1,2,x,4,5,6,7,8\n")
    with pytest.raises(ValueError, match="bad.csv:2"):
        gnplab.read_trace(bad)
    with pytest.raises(FileNotFoundError):
        gnplab.read_trace(tmp_path / "none.csv")
    with pytest.raises(TypeError, match="callable"):
        gnplab.run(short_evolution, tmp_path / "x", on_generation=42)
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="no GNP controller"):
        gnplab.load_individual(tmp_path / "x.yaml", S / "chase_baseline.yaml")
