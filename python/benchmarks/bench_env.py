#!/usr/bin/env python3
"""What the Python module costs on top of C++: Env.step and VectorEnv.step against the same steps
in C++ (build/gnplab_bench's StepEnv benchmarks, run here in the same session), the GIL released
while a VectorEnv steps (two threads against one), and with --main-job, gnplab.run of the main job
against the CLI (time, and every output file but the wall times).

    PYTHONPATH=build/python python3 python/benchmarks/bench_env.py [--main-job]
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import gnplab

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "ch5_gnp_fuzzy_rl.yaml"


def best_of(repeats, fn):
    return min(fn() for _ in range(repeats))


def env_step_ns(backend, steps, core=False):
    env = gnplab.Env(SCENARIO, backend=backend)
    target = env._core if core else env
    action = np.array([1.0, 1.2], dtype=np.float32)
    env.reset(seed=1)

    def once():
        t = time.perf_counter()
        for _ in range(steps):
            out = target.step(action)
            if out[2] or out[3]:
                target.reset()
        return (time.perf_counter() - t) / steps * 1e9

    return best_of(5, once)


def vector_step_ns(backend, n, calls):
    vec = gnplab.VectorEnv(SCENARIO, n, backend=backend)
    actions = np.tile(np.array([1.0, 1.2]), (n, 1))
    vec.reset(seed=1)

    def once():
        t = time.perf_counter()
        for _ in range(calls):
            vec.step(actions)
        return (time.perf_counter() - t) / (calls * n) * 1e9

    return best_of(5, once)


def threads_speedup(calls):
    """Two VectorEnvs of 64 Box2D worlds stepped by two threads at once, against one after the other."""
    vecs = [gnplab.VectorEnv(SCENARIO, 64, backend="box2d") for _ in range(2)]
    actions = np.tile(np.array([1.0, 1.2]), (64, 1))
    for v in vecs:
        v.reset(seed=1)

    def work(v):
        for _ in range(calls):
            v.step(actions)

    t = time.perf_counter()
    for v in vecs:
        work(v)
    serial = time.perf_counter() - t
    threads = [threading.Thread(target=work, args=(v,)) for v in vecs]
    t = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    parallel = time.perf_counter() - t
    return serial, parallel


def cpp_ns(bench):
    out = subprocess.run([str(bench), "--benchmark_filter=StepEnv", "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"], capture_output=True, text=True, check=True).stdout
    rows = {b["run_name"]: b for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"}
    per_item = {}
    for name, b in rows.items():
        per_item[name] = 1e9 / b["items_per_second"]
    return per_item


def main_job(gnplab_exe):
    scenario = ROOT / "scenarios" / "default.yaml"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        times = {"cli": [], "python": []}
        for k in range(2):  # alternate, so that neither gets the quieter half of the session
            t = time.perf_counter()
            subprocess.run([str(gnplab_exe), "run", str(scenario), "--out", str(tmp / f"cli{k}"), "--quiet"], check=True)
            times["cli"].append(time.perf_counter() - t)
            t = time.perf_counter()
            gnplab.run(scenario, tmp / f"py{k}")
            times["python"].append(time.perf_counter() - t)
        differ = []
        for f in sorted((tmp / "cli0").iterdir()):
            a, b = f.read_bytes(), (tmp / "py0" / f.name).read_bytes()
            if f.name == "summary.json":
                a, b = (json.dumps({k: v for k, v in json.loads(x).items() if k != "execution"}) for x in (a, b))
            if f.name == "generations.csv":
                a, b = ([line.rsplit(b",", 1)[0] for line in x.splitlines()] for x in (a, b))
            if a != b:
                differ.append(f.name)
        files = len(list((tmp / "cli0").iterdir()))
    return times, files, differ


def main():
    parser = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--main-job", action="store_true", help="also gnplab.run of the main job against the CLI (about 3 minutes)")
    args = parser.parse_args()
    build = pathlib.Path(args.build)
    if shutil.which(str(build / "gnplab_bench")) is None:
        sys.exit(f"no {build / 'gnplab_bench'}: build the benchmarks (tools/setup.sh does)")

    cpp = cpp_ns(build / "gnplab_bench")
    rows = []
    for backend, name in (("kinematic", "BM_StepEnvKinematic"), ("box2d", "BM_StepEnvBox2D")):
        steps = 200_000 if backend == "kinematic" else 40_000
        py = env_step_ns(backend, steps)
        core = env_step_ns(backend, steps, core=True)
        rows.append((f"Env.step, {backend}", cpp[name], core, py))
    vec = vector_step_ns("kinematic", 64, 3000)
    print(f"{'per step (ns)':32} {'C++':>8} {'binding':>8} {'Env':>8} {'overhead':>9}")
    for label, c, core, py in rows:
        print(f"{label:32} {c:8.0f} {core:8.0f} {py:8.0f} {py - c:9.0f}")
    c = cpp["BM_StepEnvBatch64Kinematic"]
    print(f"{'VectorEnv(64).step, per env-step':32} {c:8.1f} {'':>8} {vec:8.1f} {vec - c:9.1f}")
    serial, parallel = threads_speedup(1500)
    print(f"two threads each stepping a VectorEnv of 64 Box2D worlds 1500 times: {serial:.2f} s one after the other, "
          f"{parallel:.2f} s at once ({serial / parallel:.2f}x: the GIL is released while C++ steps)")
    if args.main_job:
        times, files, differ = main_job(build / "gnplab")
        print(f"main job: gnplab run {', '.join(f'{t:.1f}' for t in times['cli'])} s; gnplab.run "
              f"{', '.join(f'{t:.1f}' for t in times['python'])} s; {files} files, "
              f"{'all equal but the wall times' if not differ else 'DIFFERENT: ' + ', '.join(differ)}")


if __name__ == "__main__":
    main()
