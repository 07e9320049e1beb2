#!/usr/bin/env python3
"""Evolve the main job (thesis chapter 5: GNP with trained Fuzzy-RL nodes) from Python, with a
progress bar, and plot its fitness with matplotlib.

    PYTHONPATH=build/python python3 python/examples/evolve_main_job.py --out out/python_main_job

Ctrl-C stops it cleanly (a checkpoint is written); --resume goes on from there.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # headless: the figure goes to a file
import matplotlib.pyplot as plt  # noqa: E402

import gnplab  # noqa: E402


class ProgressBar:
    """A one-line bar on stderr, redrawn after every generation."""

    def __init__(self, width=30):
        self.width = width

    def __call__(self, g):
        done = g["generation"] / g["generations"]
        bar = "#" * int(done * self.width)
        rate = g["generation"] / g["elapsed_s"] if g["elapsed_s"] > 0 else 0.0
        sys.stderr.write(f"\r[{bar:<{self.width}}] generation {g['generation']}/{g['generations']}  best {g['best']:.1f}  "
                         f"mean {g['mean']:.1f}  ({rate:.1f} gen/s)")
        if g["generation"] == g["generations"]:
            sys.stderr.write("\n")
        sys.stderr.flush()


def main():
    parser = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--out", default="out/python_main_job")
    parser.add_argument("--seed", type=int)
    parser.add_argument("--resume", action="store_true", help="go on with the interrupted run in --out")
    args = parser.parse_args()

    try:
        if args.resume:
            result = gnplab.resume(args.out, on_generation=ProgressBar())
        else:
            result = gnplab.run(args.scenario, args.out, seed=args.seed, on_generation=ProgressBar())
    except KeyboardInterrupt:
        sys.stderr.write(f"\nstopped: {args.out} holds what was done; go on with --resume --out {args.out}\n")
        return 130
    except gnplab.GnplabError as e:  # a bad scenario, nothing to resume, a folder gnplab may not replace
        sys.stderr.write(f"{e}\n")
        return 2

    g = result.generations
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(g["generation"], g["best"], label="best")
    ax.plot(g["generation"], g["mean"], label="mean")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness")
    ax.set_title(f"{result.scenario.name}: fitness by generation (seed {result.scenario.seed})")
    ax.legend()
    figure = pathlib.Path(args.out) / "fitness_matplotlib.png"
    fig.savefig(figure, dpi=100)
    chosen = result.summary["chosen"]
    print(f"best fitness {g['best'][-1]:.1f}; chosen individual {chosen['individual']} (fitness rank {chosen['fitness_rank']}), "
          f"test |angle from ball| {result.metrics['test']['mean_abs_ball_angle_deg']:.1f} deg; {figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
