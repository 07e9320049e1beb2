"""The examples of python/examples run as a user runs them, and do what they say."""
import os
import re
import subprocess
import sys

from conftest import DATA, SOURCE

EXAMPLES = SOURCE / "python" / "examples"


def example(name, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=SOURCE, capture_output=True, text=True,
                          env={**os.environ}, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout, done.stderr


def test_random_actions_runs_episodes_to_their_end():
    out, _ = example("random_actions.py", "scenarios/sec3_4_gnp.yaml", "--episodes", "2")
    episodes = re.findall(r"episode \d: (\d+) steps \((terminated|truncated)\)", out)
    assert len(episodes) == 2 and all(int(steps) <= 200 for steps, _ in episodes)


def test_q_learning_in_python_learns_ball_pursuit():
    out, _ = example("q_learning.py", "--episodes", "100")
    random_deg, learned_deg = map(float, re.search(r"random actions ([\d.]+) deg, learned greedy policy ([\d.]+) deg", out).groups())
    assert learned_deg < random_deg / 2


def test_the_evolution_example_shows_progress_and_plots_the_fitness(tmp_path):
    out, err = example("evolve_main_job.py", "--scenario", str(DATA / "short_evolution.yaml"), "--out", str(tmp_path / "run"))
    assert "generation 6/6" in err
    png = tmp_path / "run" / "fitness_matplotlib.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    last = (tmp_path / "run" / "generations.csv").read_text().splitlines()[-1].split(",")
    assert f"best fitness {float(last[1]):.1f}" in out
