#!/usr/bin/env python3
"""Recompute the chapter 5 fitness of an evolved individual from what its run wrote.

An independent check, sharing no code with gnplab: for each output folder of an evolution with
`fitness: {name: walls_pursuit_speed}`, it reads the chosen individual's training traces
(trace_ENV.csv) and node logs (nodes_ENV.csv), derives every step's observation from the
positions (nearest wall, angles, distances), scores each step by the thesis's Pseudo code 13 and
each episode's end, and compares the sum with the fitness the program reports for that individual
(summary.json, chosen.fitness). It prints the score of each kind of step in the node log
(processing, judgment_cycle) and exits 1 when any folder differs.

    tools/check_ch5_fitness.py [--expect-kinds KIND,KIND] OUT_DIR [OUT_DIR...]

With --expect-kinds, a folder whose node logs lack a listed kind of step fails too (a test uses
it to make sure every kind was recomputed).

Wall 1 is the top of the field, 2 the right, 3 the bottom, 4 the left. Read from
scenario.resolved.yaml: the field's size, the speed tolerance, the §5.3.3 variants
(evolution.fitness.penalties; avoidance_reward, paid on a step a node with `avoid_wall` commands
within 20 cm of a wall) and score_judgment_cycles. It also checks that the node logs hold as many
judgment_cycle steps as summary.json counts. The fitness is the individual's over its training
environments, so the check needs an individual that runs the same way each time (the chapter 5
scenarios' greedy pursuit node; a learning or ε-greedy one differs from run to run).
"""
import csv
import json
import math
import re
import sys
from pathlib import Path

WALL_DIRECTION = {1: 90.0, 2: 0.0, 3: 270.0, 4: 180.0}  # outward normal of each wall, degrees


def angle180(a):
    """An angle in (-180, 180]."""
    a = math.fmod(a, 360.0)
    if a <= -180.0:
        a += 360.0
    elif a > 180.0:
        a -= 360.0
    return a


def observe(row, width, height):
    x, y, heading = float(row["robot_x"]), float(row["robot_y"]), float(row["heading_deg"])
    bx, by = float(row["ball_x"]), float(row["ball_y"])
    walls = {1: height - y, 2: width - x, 3: y, 4: x}
    nearest = min(walls, key=lambda w: (walls[w], w))  # ties: the lower-numbered wall
    return {
        "wall_distance": walls[nearest],
        "wall_angle": angle180(heading - WALL_DIRECTION[nearest]),
        "ball_distance": math.sqrt((bx - x) * (bx - x) + (by - y) * (by - y)),
        "ball_angle": angle180(heading - math.degrees(math.atan2(by - y, bx - x))),
        "speed": float(row["speed"]),
    }


def ball_reward(angle):
    """Table 5.1: Small -> 8, Medium -> 4, Large -> 0 by the centre of mass (memberships: see docs/model.md)."""
    a = abs(angle)
    small = 1.0 if a <= 10 else 0.0 if a >= 30 else (30 - a) / 20
    medium = 0.0 if a <= 10 or a >= 90 else (a - 10) / 20 if a <= 30 else (90 - a) / 60
    large = 0.0 if a <= 30 else 1.0 if a >= 90 else (a - 30) / 60
    return (8 * small + 4 * medium) / (small + medium + large)


def table_speed(distance):
    return 0.5 if distance < 10 else 1.0 if distance < 20 else 1.5 if distance < 50 else 2.0


def step_fitness(before, after, tolerance, penalties=True):
    """Pseudo code 13, one step (penalties=False: without rules 3 and 4, a §5.3.3 variant)."""
    f = 0.0
    if after["wall_distance"] < 20:
        if abs(after["wall_angle"]) >= 90:
            f += 20 + ball_reward(after["ball_angle"])
    else:
        f += ball_reward(after["ball_angle"])
    if abs(after["speed"] - table_speed(after["ball_distance"])) <= tolerance:
        f += 6
    if not penalties:
        return f
    if after["wall_distance"] < 15:
        f -= 50
    if after["ball_distance"] > before["ball_distance"]:
        f -= 15
    return f


def check(folder, expected_kinds):
    summary = json.loads((folder / "summary.json").read_text())
    resolved = (folder / "scenario.resolved.yaml").read_text()
    match = re.search(r"\bspeed_tolerance:\s*([0-9.eE+-]+)", resolved)
    tolerance = float(match.group(1)) if match else 0.25
    penalties = not re.search(r"\bpenalties:\s*false\b", resolved)
    match = re.search(r"\bavoidance_reward:\s*([0-9.eE+-]+)", resolved)
    avoidance_reward = float(match.group(1)) if match else 0.0
    score_cycles = not re.search(r"\bscore_judgment_cycles:\s*false\b", resolved)
    width = float(re.search(r"\bwidth_cm:\s*([0-9.eE+-]+)", resolved).group(1))
    height = float(re.search(r"\bheight_cm:\s*([0-9.eE+-]+)", resolved).group(1))
    avoiders = set(re.findall(r"\{name: ([^,}]+), avoid_wall:", resolved))
    training = [e["environment"] for e in summary["episodes"] if not e["test"]]
    total, by_kind, steps_by_kind = 0.0, {}, {}
    for env in training:
        name = "trace.csv" if len(summary["episodes"]) == 1 else f"trace_{env}.csv"
        with open(folder / name) as f:
            rows = [observe(r, width, height) for r in csv.DictReader(f)]
        with open(folder / name.replace("trace", "nodes", 1)) as f:
            log = {int(r["step"]): r for r in csv.DictReader(f)}
        episode = 0.0
        for step in range(1, len(rows)):
            f = step_fitness(rows[step - 1], rows[step], tolerance, penalties)
            kind = log[step]["kind"]
            if kind == "judgment_cycle" and not score_cycles:
                f = 0.0  # Appendix B's code: a step spent in judgments scores nothing
            function = log[step]["function"].split(" ", 1)[-1]  # "P7 avoid_wall1" → "avoid_wall1"
            if kind == "processing" and function in avoiders and rows[step]["wall_distance"] < 20:
                f += avoidance_reward
            by_kind[kind] = by_kind.get(kind, 0.0) + f
            steps_by_kind[kind] = steps_by_kind.get(kind, 0) + 1
            episode += f
        end = 500 - 10 * rows[-1]["ball_distance"]
        by_kind["end of episode"] = by_kind.get("end of episode", 0.0) + end
        total += episode + end
    program = summary["chosen"]["fitness"]
    same = math.isclose(total, program, rel_tol=1e-9, abs_tol=1e-6)
    print(f"{folder}: program {program:.6f}, recomputed {total:.6f} ({'same' if same else 'DIFFERS by %.6f' % (program - total)})")
    for kind, f in sorted(by_kind.items()):
        steps = f" over {steps_by_kind[kind]} steps" if kind in steps_by_kind else ""
        print(f"  {kind}: {f:.3f}{steps}")
    missing = [k for k in expected_kinds if k not in steps_by_kind]
    if missing:
        print(f"  no step of kind {', '.join(missing)}")
    counted = summary["judgment_cycle_steps"]["training"]
    logged = steps_by_kind.get("judgment_cycle", 0)
    if counted != logged:
        print(f"  summary.json counts {counted} judgment_cycle steps in training, the node logs {logged}")
    return same and not missing and counted == logged


def main(argv):
    args = argv[1:]
    expected_kinds = []
    if args and args[0] == "--expect-kinds":
        if len(args) < 2:
            print("check_ch5_fitness.py: error: --expect-kinds needs a list of kinds", file=sys.stderr)
            return 2
        expected_kinds = args[1].split(",")
        args = args[2:]
    if not args:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: check_ch5_fitness.py [--expect-kinds KIND,KIND] OUT_DIR [OUT_DIR...]", file=sys.stderr)
        return 2
    ok = True
    for arg in args:
        folder = Path(arg)
        if not (folder / "summary.json").is_file():
            print(f"{folder}: error: no summary.json (not the output folder of a run)", file=sys.stderr)
            return 2
        ok &= check(folder, expected_kinds)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
