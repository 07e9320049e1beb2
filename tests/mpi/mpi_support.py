"""What the MPI tests share: running gnplab with and without mpirun, and the outputs of two runs
compared as the documentation promises (everything but how it ran: wall times, threads, ranks)."""
import csv
import io
import json
import os
import subprocess
from pathlib import Path

GNPLAB = os.environ["GNPLAB_EXE"]
MPIEXEC = os.environ.get("GNPLAB_MPIEXEC", "mpirun")
SOURCE = Path(os.environ["GNPLAB_SOURCE_DIR"])
SHORT_EVOLUTION = SOURCE / "python/tests/data/short_evolution.yaml"
# This machine may have fewer cores than ranks, and CI runs as root.
MPI_FLAGS = ["--oversubscribe", "--allow-run-as-root", "--mca", "btl_vader_single_copy_mechanism", "none"]


def gnplab(*args, timeout=300, **kw):
    return subprocess.run([GNPLAB, *map(str, args)], capture_output=True, text=True, timeout=timeout, **kw)


def mpirun(ranks, *args, timeout=300, mpi_args=(), **kw):
    command = [MPIEXEC, *MPI_FLAGS, *mpi_args, "-np", str(ranks), GNPLAB, *map(str, args)]
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, **kw)


def check(result):
    assert result.returncode == 0, f"exit {result.returncode}\n{result.stdout}\n{result.stderr}"
    return result


def _without_wall_time(text):
    """generations.csv without how the run ran: wall times, and the evaluation cache's hits (a
    resumed run starts with an empty cache)."""
    rows = list(csv.reader(io.StringIO(text)))
    keep = [i for i, name in enumerate(rows[0]) if name not in ("wall_time_s", "cache_hits")]
    return [[r[i] for i in keep] for r in rows]


def _sweep_without_times(text):
    rows = list(csv.reader(io.StringIO(text)))
    keep = [i for i, name in enumerate(rows[0]) if "wall_time" not in name]
    return [[r[i] for i in keep] for r in rows]


def _tables_without_times(text):
    """A Markdown report with the columns that time a run ("training (s)") dropped."""
    out, drop = [], []
    for line in text.splitlines():
        if not line.startswith("|"):
            out.append(line)
            drop = []
            continue
        cells = line.split(" | ")
        if not drop and "(s)" in line:
            drop = [i for i, c in enumerate(cells) if "(s)" in c]
        out.append(" | ".join(c for i, c in enumerate(cells) if i not in drop))
    return out


def comparable(folder):
    """Every file of an output folder, as the same experiment must reproduce it: generations.csv
    without its wall-time and cache-hit columns, summary.json and sweep.json without their `execution`, `threads`,
    `mpi_ranks` and wall times, the tables without their wall-time columns, every other file (PNG
    pictures included) byte for byte."""
    out = {}
    for path in sorted(Path(folder).rglob("*")):
        if path.is_dir():
            continue
        name = str(path.relative_to(folder))
        if path.name == "generations.csv":
            out[name] = _without_wall_time(path.read_text())
        elif path.name in ("summary.json", "sweep.json"):
            data = json.loads(path.read_text())
            for key in ("execution", "threads", "mpi_ranks", "wall_time_s"):
                data.pop(key, None)
            out[name] = data
        elif path.name in ("sweep.csv", "methods.csv", "transfer.csv"):
            out[name] = _sweep_without_times(path.read_text())
        elif path.suffix == ".md":
            out[name] = _tables_without_times(path.read_text())
        else:
            out[name] = path.read_bytes()
    return out


def assert_same_outputs(a, b):
    ca, cb = comparable(a), comparable(b)
    assert sorted(ca) == sorted(cb), f"files differ: {sorted(set(ca) ^ set(cb))}"
    differing = [name for name in ca if ca[name] != cb[name]]
    assert not differing, f"{a} and {b} differ in {differing}"
