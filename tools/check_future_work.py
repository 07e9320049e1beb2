#!/usr/bin/env python3
"""Recompute the future-work figures of docs/results.md from what the runs wrote.

An independent check, sharing no code with gnplab. It reads the folders that
tools/make_docs_figures.sh writes under W (out/docs):

  W/future/sweep.csv             compare-methods of scenarios/suites/future_work.yaml, kinematic
  W/future_box2d/sweep.csv       the same on Box2D (optional)
  W/future_runs/NAME.SEED/       gnplab run NAME.yaml --seed SEED, seeds 1-5, for chapter 5, the
                                 size runs and the smoothness variants

and prints the tables in Markdown: every method on the held-out suite (the suite score
recomputed from the test metrics), the size runs per seed (each chosen individual's reachable
nodes recomputed from its individual.yaml by a search from the start node, checked against
summary.json), and the smoothness near walls (recomputed from the held-out test traces: the
robot centre within 20 cm of a wall). It exits 1 when a recomputation disagrees.

    tools/check_future_work.py [W]
"""
import csv
import glob
import json
import statistics as st
import sys
from pathlib import Path

import yaml

FIELD_W, FIELD_H = 220.0, 180.0
SIZE_RUNS = ["ch5_gnp_fuzzy_rl", "future_variable_size", "future_variable_size_17"]
SMOOTH_RUNS = [("Pseudo code 13; connections (chapter 5)", "ch5_gnp_fuzzy_rl"),
               ("with the smoothness term; connections", "future_smooth_term_only"),
               ("Pseudo code 13; connections and attributes", "future_smooth_attributes_only"),
               ("with the smoothness term; connections and attributes (`future_smooth.yaml`)", "future_smooth")]
failures = []


def score(m):
    """The choice measure walls_pursuit_score of a set of test metrics."""
    return m["desired_speed_fraction"] + (1 - m["mean_abs_ball_angle_deg"] / 180) - m["wall_contact_steps"] / 100


def reachable(individual_yaml):
    """(nodes reachable from the start node, all nodes) of an individual file."""
    nodes = yaml.safe_load(Path(individual_yaml).read_text())["nodes"]
    seen, stack = {0}, [0]
    while stack:
        for sub in nodes[stack.pop()]["connections"]:
            for t in sub:
                if t not in seen:
                    seen.add(t)
                    stack.append(t)
    return len(seen), len(nodes)


def ms(values, fmt):
    if not values:
        return "–"
    return fmt % st.mean(values) + (" ± " + fmt % st.stdev(values) if len(values) > 1 else "")


def methods_table(sweep_csv, methods_file):
    rows = list(csv.DictReader(open(sweep_csv)))
    by = {}
    for r in rows:
        by.setdefault(Path(r["scenario"]).name.removesuffix(".yaml"), []).append(r)
    out = ["| method | best fitness | suite score | \\|angle\\| (deg) | desired speed | near wall | collisions | wall contact | "
           "steps to ball | \\|heading change\\| (deg) | \\|wheel change\\| (cm/step) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    suite = {}
    for m in yaml.safe_load(Path(methods_file).read_text())["methods"]:
        key = Path(m["scenario"]).name.removesuffix(".yaml")
        if key not in by:
            continue
        runs = by[key]
        col = lambda name: [float(r["test_" + name]) for r in runs if r["test_" + name] not in ("", "nan")]
        scores = []
        for r in runs:
            s = score({n: float(r["test_" + n]) for n in ("desired_speed_fraction", "mean_abs_ball_angle_deg", "wall_contact_steps")})
            suite[(key, int(r["seed"]))] = s
            scores.append(s)
        out.append("| %s (`%s`) | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            m["label"], key, ms([float(r["best_fitness"]) for r in runs], "%.0f"), ms(scores, "%.2f"),
            ms(col("mean_abs_ball_angle_deg"), "%.1f"), ms(col("desired_speed_fraction"), "%.2f"), ms(col("wall_close_steps"), "%.0f"),
            ms(col("wall_collisions"), "%.2f"), ms(col("wall_contact_steps"), "%.1f"), ms(col("steps_to_reach_ball"), "%.0f"),
            ms(col("mean_abs_heading_change_deg"), "%.1f"), ms(col("mean_abs_wheel_change"), "%.2f")))
    return "\n".join(out), suite


def size_table(runs, suite):
    out = ["| seed | chapter 5: best fitness, reachable of 17 nodes, suite score | from 3: best fitness, reachable of all nodes, "
           "suite score | from 3: smallest re-tested point as good as chapter 5 on its own tests (reachable nodes, score) | "
           "from 17: best fitness, reachable of all nodes, suite score |", "|---|---|---|---|---|"]
    for seed in range(1, 6):
        reference = json.loads((runs / f"ch5_gnp_fuzzy_rl.{seed}" / "summary.json").read_text())["chosen"]["score"]
        cells = []
        for name in SIZE_RUNS:
            folder = runs / f"{name}.{seed}"
            summary = json.loads((folder / "summary.json").read_text())
            chosen = summary["chosen"]
            if abs(score(chosen["test_metrics"]) - chosen["score"]) > 1e-9:
                failures.append(f"{folder}: score {chosen['score']} recomputed as {score(chosen['test_metrics'])}")
            reach, total = reachable(folder / "individual.yaml")
            if (reach, total) != (chosen["reachable_nodes"], chosen["nodes"]):
                failures.append(f"{folder}: {reach} of {total} reachable nodes recomputed, summary.json says {chosen['reachable_nodes']} of {chosen['nodes']}")
            cells.append("%.0f, %d of %d, %.2f" % (summary["evolution"]["best_fitness"], reach, total, suite.get((name, seed), float("nan"))))
            if name == "future_variable_size":
                points = [(int(p["reachable_nodes"]), float(p["score"])) for p in csv.DictReader(open(folder / "front.csv")) if p["score"]]
                passing = [p for p in points if p[1] >= reference]
                small = min(passing, key=lambda p: (p[0], -p[1])) if passing else None
                cells.append("%d, %.2f (chapter 5: %.2f)" % (small[0], small[1], reference) if small else "none (chapter 5: %.2f)" % reference)
        out.append("| %d | %s |" % (seed, " | ".join(cells)))
    return "\n".join(out)


def near_wall(trace_csv, near_cm=20.0):
    """Per step near a wall (after the first): |heading change|, |change of turn|, |wheel change|."""
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(trace_csv))]
    out, previous_turn = [], 0.0
    for a, b in zip(rows, rows[1:]):
        turn = (b["heading_deg"] - a["heading_deg"] + 180.0) % 360.0 - 180.0
        distance = min(b["robot_x"], FIELD_W - b["robot_x"], b["robot_y"], FIELD_H - b["robot_y"])
        if distance < near_cm and b["step"] > 1:
            out.append((abs(turn), abs(turn - previous_turn),
                        0.5 * (abs(b["left_wheel"] - a["left_wheel"]) + abs(b["right_wheel"] - a["right_wheel"]))))
        previous_turn = turn
    return out


def smooth_table(runs):
    out = ["| fitness; what evolves | \\|heading change\\| (°/step) | \\|change of turn\\| (°/step) | \\|wheel change\\| (cm/step) | "
           "steps near a wall (50 tests) | best fitness | score, own held-out tests |", "|---|---|---|---|---|---|---|"]
    for label, name in SMOOTH_RUNS:
        per_seed, steps, best, scores = [], 0, [], []
        for seed in range(1, 6):
            folder = runs / f"{name}.{seed}"
            samples = [s for trace in sorted(glob.glob(str(folder / "test_trace_*.csv"))) for s in near_wall(trace)]
            per_seed.append([st.mean(column) for column in zip(*samples)])
            steps += len(samples)
            summary = json.loads((folder / "summary.json").read_text())
            best.append(summary["evolution"]["best_fitness"])
            scores.append(summary["chosen"]["score"])
        columns = list(zip(*per_seed))
        out.append("| %s | %s | %s | %s | %d | %.0f | %s |" % (label, ms(columns[0], "%.2f"), ms(columns[1], "%.2f"), ms(columns[2], "%.3f"),
                                                              steps, st.mean(best), ms(scores, "%.2f")))
    return "\n".join(out)


def main():
    w = Path(sys.argv[1] if len(sys.argv) > 1 else "out/docs")
    methods = Path(__file__).resolve().parent.parent / "scenarios/suites/future_work.yaml"
    table, suite = methods_table(w / "future" / "sweep.csv", methods)
    print("Kinematic, held-out suite, seeds 1-5:\n\n" + table + "\n")
    if (w / "future_box2d" / "sweep.csv").exists():
        print("Box2D:\n\n" + methods_table(w / "future_box2d" / "sweep.csv", methods)[0] + "\n")
    print("The node count, per seed:\n\n" + size_table(w / "future_runs", suite) + "\n")
    print("Smoothness near walls, seeds 1-5:\n\n" + smooth_table(w / "future_runs") + "\n")
    for f in failures:
        print("MISMATCH: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
