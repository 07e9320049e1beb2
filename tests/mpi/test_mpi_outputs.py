"""Under mpirun, gnplab's outputs are those of one process, whatever the number of ranks: an
evolution (rank 0 hands its evaluations and hill-climbing candidates to the others), a sweep and a
method comparison (their runs are handed out), and a compare of both backends."""
import json

import pytest

from mpi_support import SHORT_EVOLUTION, SOURCE, assert_same_outputs, check, gnplab, mpirun


@pytest.fixture(scope="module")
def single_process_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("single") / "run"
    check(gnplab("run", SHORT_EVOLUTION, "--out", out, "--threads", 1, "--quiet"))
    return out


@pytest.mark.parametrize("ranks", [1, 2, 3, 4])
def test_an_evolution_gives_the_single_process_outputs_on_any_rank_count(single_process_run, tmp_path, ranks):
    out = tmp_path / "run"
    check(mpirun(ranks, "run", SHORT_EVOLUTION, "--out", out, "--threads", 1, "--quiet"))
    assert_same_outputs(single_process_run, out)
    execution = json.loads((out / "summary.json").read_text())["execution"]
    assert execution["mpi_ranks"] == ranks and execution["threads"] == 1
    if ranks > 1:  # the evaluations went out as packets, and came back
        traffic = execution["mpi_traffic"]
        assert traffic["packets"] > 0 and traffic["bytes_received"] > 0
    else:
        assert "mpi_traffic" not in execution


def test_two_threads_on_each_of_two_ranks_give_the_same_outputs(single_process_run, tmp_path):
    out = tmp_path / "run"
    check(mpirun(2, "run", SHORT_EVOLUTION, "--out", out, "--threads", 2, "--quiet"))
    assert_same_outputs(single_process_run, out)


@pytest.fixture(scope="module")
def islands(tmp_path_factory):
    """The short evolution as three islands of 20 with a migration every second generation."""
    text = SHORT_EVOLUTION.read_text().replace("  tournament: 3\n", "  tournament: 3\n  islands: {count: 3, migration_every: 2, migrants: 2}\n")
    text = text.replace("../../../scenarios/trained/", f"{SOURCE}/scenarios/trained/")
    path = tmp_path_factory.mktemp("islands") / "islands.yaml"
    path.write_text(text)
    out = path.parent / "single"
    check(gnplab("run", path, "--out", out, "--threads", 2, "--quiet"))
    return path, out


@pytest.mark.parametrize("ranks", [2, 4])
def test_islands_are_the_same_on_any_rank_count(islands, tmp_path, ranks):
    scenario, single = islands
    assert "islands: {count: 3" in (single / "scenario.resolved.yaml").read_text()
    check(mpirun(ranks, "run", scenario, "--out", tmp_path / "run", "--threads", 1, "--quiet"))
    assert_same_outputs(single, tmp_path / "run")


def test_evolving_node_lists_are_the_same_on_two_ranks(tmp_path):
    """Individuals with their own node lists travel in the jobs (their nodes, functions and
    attributes) and come back to the single process's outputs."""
    text = SHORT_EVOLUTION.read_text().replace("  tournament: 3\n", "  tournament: 3\n  evolve_nodes: {initial_nodes: 4, add_probability: 0.3, "
                                               "delete_probability: 0.2, attribute_probability: 0.1, function_probability: 0.05, "
                                               "size_objective: true, hill_climb_attributes: true}\n")
    text = text.replace("../../../scenarios/trained/", f"{SOURCE}/scenarios/trained/")
    path = tmp_path / "nodes.yaml"
    path.write_text(text)
    check(gnplab("run", path, "--out", tmp_path / "single", "--threads", 1, "--quiet"))
    assert "own_nodes: true" in (tmp_path / "single" / "individual.yaml").read_text()
    check(mpirun(2, "run", path, "--out", tmp_path / "run", "--threads", 1, "--quiet"))
    assert_same_outputs(tmp_path / "single", tmp_path / "run")


def test_a_sweep_with_transfer_is_the_same_on_three_ranks(tmp_path):
    args = ["sweep", SHORT_EVOLUTION, SOURCE / "scenarios/sec3_3_fuzzy_rl.yaml", "--seeds", 2, "--backend", "both", "--transfer",
            "--threads", 1, "--quiet"]
    check(gnplab(*args, "--out", tmp_path / "one"))
    check(mpirun(3, *args, "--out", tmp_path / "three"))
    assert_same_outputs(tmp_path / "one", tmp_path / "three")
    assert json.loads((tmp_path / "three/sweep.json").read_text())["mpi_ranks"] == 3


def test_compare_methods_is_the_same_on_two_ranks(tmp_path):
    args = ["compare-methods", SOURCE / "tests/mpi/data/methods.yaml", "--seeds", 2, "--backend", "kinematic", "--threads", 1, "--quiet"]
    check(gnplab(*args, "--out", tmp_path / "one"))
    check(mpirun(2, *args, "--out", tmp_path / "two"))
    assert_same_outputs(tmp_path / "one", tmp_path / "two")


def test_compare_of_both_backends_is_the_same_on_two_ranks(tmp_path):
    args = ["compare", SHORT_EVOLUTION, "--threads", 1, "--quiet"]
    check(gnplab(*args, "--out", tmp_path / "one"))
    check(mpirun(2, *args, "--out", tmp_path / "two"))
    assert_same_outputs(tmp_path / "one", tmp_path / "two")


def test_a_bad_scenario_is_reported_once_by_rank_0_and_every_rank_ends(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 2\nrun: {steps: 0}\n")
    result = mpirun(3, "run", bad, "--out", tmp_path / "run", timeout=60)
    assert result.returncode != 0
    assert result.stderr.count("bad.yaml:2:") == 1 and "run.steps" in result.stderr, result.stderr
    assert not (tmp_path / "run").exists()
