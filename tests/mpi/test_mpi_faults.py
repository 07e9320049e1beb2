"""Faults under mpirun: a worker killed mid-run leaves the last checkpoint whole, and the run resumes
from it on another number of ranks, or without MPI, to the uninterrupted outputs; a worker's error
reaches rank 0 with its job and ends the run; a worker that goes silent ends it after the bounded
wait, with a message naming it, instead of hanging."""
import os
import signal
import subprocess
import time
import uuid
from pathlib import Path

import pytest

from mpi_support import GNPLAB, MPI_FLAGS, MPIEXEC, SHORT_EVOLUTION, SOURCE, assert_same_outputs, check, gnplab, mpirun

GENERATIONS = 120


@pytest.fixture(scope="module")
def long_evolution(tmp_path_factory):
    """The short evolution with more generations: long enough to be interrupted (a few seconds)."""
    text = SHORT_EVOLUTION.read_text()
    text = text.replace("generations: 6", f"generations: {GENERATIONS}")
    text = text.replace("../../../scenarios/trained/", f"{SOURCE}/scenarios/trained/")
    path = tmp_path_factory.mktemp("scenario") / "long_evolution.yaml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def uninterrupted(long_evolution, tmp_path_factory):
    out = tmp_path_factory.mktemp("uninterrupted") / "run"
    check(gnplab("run", long_evolution, "--out", out, "--threads", 1, "--quiet"))
    return out


def rank_pid(mark, rank, timeout=30):
    """The pid of the gnplab process of `rank` in the job started with GNPLAB_TEST_MARK=mark."""
    wanted = {f"GNPLAB_TEST_MARK={mark}".encode(), f"OMPI_COMM_WORLD_RANK={rank}".encode()}
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            try:
                environ = set((entry / "environ").read_bytes().split(b"\0"))
                command = (entry / "cmdline").read_bytes()
            except OSError:
                continue
            if wanted <= environ and command.startswith(GNPLAB.encode()):
                return int(entry.name)
        time.sleep(0.05)
    raise AssertionError(f"no rank {rank} process found")


def start(ranks, args, env=None):
    mark = uuid.uuid4().hex
    command = [MPIEXEC, *MPI_FLAGS, "-x", "GNPLAB_TEST_MARK", *(["-x", "GNPLAB_MPI_TIMEOUT"] if env else []), "-np", str(ranks),
               GNPLAB, *map(str, args)]
    environment = dict(os.environ, GNPLAB_TEST_MARK=mark, **(env or {}))
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=environment), mark


def wait_for(path, process, timeout=60):
    deadline = time.monotonic() + timeout
    while not path.exists():
        assert process.poll() is None, "the run ended before its first checkpoint"
        assert time.monotonic() < deadline, f"no {path}"
        time.sleep(0.01)


def test_a_killed_worker_leaves_the_checkpoint_whole_and_the_run_resumes_on_other_rank_counts(long_evolution, uninterrupted, tmp_path):
    out = tmp_path / "run"
    checkpoint = tmp_path / "run.checkpoint.yaml"
    process, mark = start(2, ["run", long_evolution, "--out", out, "--threads", 1, "--checkpoint-every", 1, "--quiet"])
    wait_for(checkpoint, process)
    os.kill(rank_pid(mark, 1), signal.SIGKILL)
    process.communicate(timeout=60)
    assert process.returncode != 0, "mpirun ended well although a rank was killed"
    assert checkpoint.exists() and not out.exists(), "the killed run left outputs, or no checkpoint"
    saved = checkpoint.read_bytes()
    for name, resume in [("three", lambda o: mpirun(3, "run", "--resume", o, "--threads", 1, "--quiet")),
                         ("none", lambda o: gnplab("run", "--resume", o, "--threads", 1, "--quiet"))]:
        folder = tmp_path / name
        (tmp_path / f"{name}.checkpoint.yaml").write_bytes(saved)
        check(resume(folder))
        assert_same_outputs(uninterrupted, folder)


def test_a_worker_error_reaches_rank_0_with_its_job(tmp_path):
    # GNPLAB_CRASH_TEST=worker-packet:3: a worker fails its third packet of jobs.
    result = mpirun(2, "run", SHORT_EVOLUTION, "--out", tmp_path / "run", "--threads", 1, timeout=120,
                    mpi_args=["-x", "GNPLAB_CRASH_TEST=worker-packet:3"])
    assert result.returncode == 1, result.stderr
    assert "gnplab: error: rank 1 (generation " in result.stderr, result.stderr
    assert "): crash test: this worker's packet fails" in result.stderr, result.stderr
    assert not (tmp_path / "run").exists()


def test_a_silent_worker_ends_the_run_with_a_message_naming_it(long_evolution, tmp_path):
    out = tmp_path / "run"
    checkpoint = tmp_path / "run.checkpoint.yaml"
    process, mark = start(2, ["run", long_evolution, "--out", out, "--threads", 1, "--checkpoint-every", 1, "--quiet"],
                          env={"GNPLAB_MPI_TIMEOUT": "2"})
    wait_for(checkpoint, process)
    worker = rank_pid(mark, 1)
    os.kill(worker, signal.SIGSTOP)
    try:
        _, stderr = process.communicate(timeout=60)  # no hang: the bounded wait ends it
    finally:
        try:
            os.kill(worker, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert process.returncode != 0
    assert "rank 1 has sent nothing for 2 s while holding generation" in stderr, stderr
    assert checkpoint.exists() and not out.exists()
