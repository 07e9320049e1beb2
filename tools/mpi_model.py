#!/usr/bin/env python3
"""The speed-up of an evolution under mpirun on a cluster, on paper (docs/mpi.md, "The model").

Reads the structure of a run from its output folder (generations.csv, summary.json,
scenario.resolved.yaml, individual.yaml: how many evaluations each generation's batch and each
hill-climbing batch holds, and the world steps they took), and predicts its wall time on P cores
(P ranks of one thread) from measured costs:

  T(P) = S + sum over batches b of ( ceil(n_b / P) * t + L ) + (jobs) * h

  t  the time of one evaluation: its world steps times --step-us (the backend's cost per step);
     --pessimistic takes every evaluation as long as the longest (full-length episodes)
  S  --serial-s: rank 0's own part (breeding, re-tests of the fittest, the chosen run, outputs)
  L  --latency-us: one batch's round trip on the network (hand out, answer)
  h  --root-job-us: rank 0's cost per job (encode, send, receive, decode): the bound on how fast
     it hands out, P * h < t, beyond which rank 0 is the bottleneck

A sweep of R independent runs on P cores: each run on one core, ceil(R / P) rounds of the
longest run (runs are handed out whole; nothing of one run is spread).

  tools/mpi_model.py RUN_DIR --step-us 3.0 --serial-s 6 [--cores 8 64 512]
  tools/mpi_model.py --sweep-runs 100 --run-s 7.1 [--cores 8 64 512]
"""
import argparse
import csv
import json
import math
import re
from pathlib import Path


def batches(run):
    """(jobs per batch) for every batch of the run, and its world steps per evaluation."""
    summary = json.loads((run / "summary.json").read_text())
    resolved = (run / "scenario.resolved.yaml").read_text()
    population = summary["evolution"]["population"]
    elites = int(re.search(r"^  elites: (\d+)", resolved, re.M).group(1))
    kept = elites if re.search(r"^  reevaluate_elites: false", resolved, re.M) else 0
    climbs = int(re.search(r"hill_climbing: \{[^}]*elites: (\d+)", resolved).group(1)) if "hill_climbing:" in resolved else 0
    connections = sum(len(re.findall(r"\d+", c)) for c in re.findall(r"connections: \[(\[.*\])\]", (run / "individual.yaml").read_text()))
    sizes, evaluations = [], 0
    for row in csv.DictReader(open(run / "generations.csv")):
        first = int(row["generation"]) == 1
        n = population if first else population - kept  # kept elites are not evaluated again
        sizes.append(n)
        evaluations += n
        candidates = int(row["hill_climb_evaluations"])
        if row["hill_climbed"] == "yes" and candidates > 0:
            sizes.append(climbs)  # the climbs' starts, together
            rest = candidates - climbs
            # the climbs go through the connections together: one batch per connection some climb reads
            per = max(1, math.ceil(rest / connections))
            sizes += [per] * (rest // per) + ([rest % per] if rest % per else [])
            evaluations += candidates
    return sizes, summary["evolution"]["world_steps"] / evaluations


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", nargs="?", type=Path, help="an evolution's output folder (gnplab run)")
    p.add_argument("--step-us", type=float, help="cost of one world step with its controller, microseconds")
    p.add_argument("--full-steps", type=float, help="world steps of the longest evaluation (--pessimistic)")
    p.add_argument("--serial-s", type=float, default=0.0)
    p.add_argument("--latency-us", type=float, default=20.0)
    p.add_argument("--root-job-us", type=float, default=3.6)
    p.add_argument("--pessimistic", action="store_true")
    p.add_argument("--sweep-runs", type=int)
    p.add_argument("--run-s", type=float, help="a sweep's longest run on one core, seconds")
    p.add_argument("--cores", type=int, nargs="+", default=[1, 2, 8, 64, 512])
    a = p.parse_args()
    if a.sweep_runs:
        for cores in a.cores:
            t = math.ceil(a.sweep_runs / cores) * a.run_s
            print(f"{cores:5d} cores: {t:9.1f} s   speed-up {a.sweep_runs * a.run_s / t:6.1f}")
        return
    sizes, steps = batches(a.run)
    t = (a.full_steps if a.pessimistic else steps) * a.step_us * 1e-6
    jobs = sum(sizes)
    one = a.serial_s + jobs * t
    print(f"{len(sizes)} batches, {jobs} evaluations ({max(sizes)} at most per batch), {steps:.0f} world steps each, t = {t * 1e3:.2f} ms")
    print(f"rank 0 is the bottleneck beyond P = t / h = {t / (a.root_job_us * 1e-6):.0f} ranks")
    for cores in a.cores:
        total = a.serial_s + sum(math.ceil(n / cores) * t + a.latency_us * 1e-6 for n in sizes) + jobs * a.root_job_us * 1e-6 * (cores > 1)
        print(f"{cores:5d} cores: {total:9.1f} s   speed-up {one / total:6.1f}")


if __name__ == "__main__":
    main()
