"""Ctrl-C for real. `tuner robustness`, `tuner run` and `tuner estimation` are
started as a terminal starts them (a session of their own) and sent SIGINT, to
the whole process group as a terminal sends it, once some work is saved: exit
status 130, one line saying how to resume and no traceback, no process left
behind (local workers, or runs on the Dask cluster), and the same command then
finishes the job with nothing lost, doubled or changed.

Short runs (15 or 30 simulated minutes) keep each test to seconds; a stage has
tens of runs left when it is interrupted after its first, so it is still running.
"""

import re
import signal
import subprocess
import sys

import pandas as pd
import pytest

from tests.checks import assert_interrupted, fingerprint
from tests.processes import (
    alive_in_session,
    ignores_ctrl_c,
    interrupt,
    killed_at_exit,
    run_tuner,
    start_tuner,
    wait_for,
    wait_while_running,
)
from tests.stage_files import (
    assert_exactly_once,
    load_experiment,
    saved_runs,
    stored_rows,
    write_experiment,
)
from tuner.errors import workers_ignore_ctrl_c
from tuner.simulation.saturation import saturation_flow_veh_h
from tuner.stages import estimation, results
from tuner.stages.robustness import is_complete
from tuner.stages.robustness_plan import plan

# Ctrl-C must reach the tuner started here even when this test process inherited
# SIGINT ignored (a background job, nohup): an ignored signal stays ignored in children.
pytestmark = pytest.mark.usefixtures("default_ctrl_c")


def runs_left(client) -> int:
    """The tuner runs the Dask cluster still holds."""

    def count(dask_scheduler) -> int:
        return sum(str(key).startswith("tuner-run-") for key in dask_scheduler.tasks)

    return client.run_on_scheduler(count)


@pytest.mark.sumo
@pytest.mark.parametrize("executor", ["local", "dask"])
@pytest.mark.parametrize("command", ["robustness", "run"])
def test_ctrl_c_in_the_robustness_stage_resumes_exactly(tmp_path, request, command, executor):
    """40 runs (44 with `tuner run`'s paper baseline) on 2 local workers or the
    test's Dask cluster, interrupted once one is saved; rerun, the stage runs the
    others only and keeps the saved rows as they were."""
    path = write_experiment(tmp_path, seeds=2, horizon_s=900.0, arrivals=("random", "platoon"))
    experiment = load_experiment(path)
    db = results.results_path(experiment)
    mode = "paper" if command == "robustness" else "best"  # `tuner run` tunes first
    cluster = request.getfixturevalue("dask_cluster") if executor == "dask" else None
    on = ["--cluster", cluster.scheduler_address] if cluster else ["--jobs", "2"]
    argv = [command, path, "--root", tmp_path, *on]
    argv += ["--params", mode] if command == "robustness" else []

    with killed_at_exit(start_tuner(*argv)) as process:
        wait_while_running(process, lambda: saved_runs(db) >= 1, "a saved run")
        code, _, err = interrupt(process)
    assert_interrupted(code, err)
    wait_for(
        lambda: not alive_in_session(process.pid), timeout=30, what="the stage's processes to end"
    )
    if cluster:
        client = request.getfixturevalue("dask_client")
        wait_for(lambda: not runs_left(client), timeout=30, what="the cluster to drop the runs")
    before = stored_rows(db)
    planned = len(plan(experiment, mode))
    assert 1 <= len(before["run_details"]) < planned  # interrupted mid-stage
    assert not is_complete(experiment, mode)

    rerun = run_tuner(*argv)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    start = re.search(r"robustness: .*?\| (\d+)/(\d+) \[", rerun.stderr)  # the bar's first
    assert start.groups() == (str(len(before["run_details"])), str(planned)), rerun.stderr
    after = stored_rows(db)
    assert before["runs"] <= after["runs"] and before["run_details"] <= after["run_details"]
    assert_exactly_once(experiment, mode)
    assert is_complete(experiment, mode)


def pool_workers(session: int) -> list[int]:
    """The loky workers of a command's session (its pool: not the resource trackers)."""
    return [int(p.split()[0]) for p in alive_in_session(session) if "popen_loky_posix" in p]


@pytest.mark.sumo
@pytest.mark.parametrize("command", ["robustness", "estimation"])
def test_ctrl_c_while_the_workers_start(tmp_path, command):
    """The pool's workers ignore Ctrl-C from birth: a Ctrl-C while they were still
    starting Python and importing tuner (before their first run) made them print
    'Fatal Python error' and tracebacks. (The stage ignores Ctrl-C itself for the
    milliseconds it takes to start them: the test waits for it to handle it again.)"""
    path = write_experiment(tmp_path, tail="[estimation]\nseeds = 2\nhorizon_s = 1800.0")
    params = ["--params", "paper"] if command == "robustness" else []
    with killed_at_exit(
        start_tuner(command, path, "--root", tmp_path, "--jobs", "2", *params)
    ) as process:
        workers = wait_while_running(
            process,
            lambda: not ignores_ctrl_c(process.pid) and pool_workers(process.pid),
            "the pool's workers, and the stage handling Ctrl-C",
        )
        assert [pid for pid in workers if not ignores_ctrl_c(pid)] == [], "not ignoring Ctrl-C"
        code, _, err = interrupt(process)
    assert_interrupted(code, err)
    wait_for(
        lambda: not alive_in_session(process.pid), timeout=30, what="the stage's processes to end"
    )


def test_workers_started_in_the_block_ignore_ctrl_c_from_birth(default_ctrl_c):
    code = "import signal; print(signal.getsignal(signal.SIGINT) is signal.SIG_IGN)"
    with workers_ignore_ctrl_c():
        child = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=60
        )
    assert child.stdout == "True\n", child.stderr
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # this one handles it
    started_after = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60
    )
    assert started_after.stdout == "False\n", started_after.stderr


ESTIMATION_CSVS = (
    "estimation_cycles.csv",
    "estimation_errors.csv",
    "table3_estimators.csv",
    "estimation_overflow.csv",
)


@pytest.mark.sumo
def test_ctrl_c_in_the_estimator_experiment_resumes_with_the_missing_runs(tmp_path, monkeypatch):
    """Interrupted once some runs are saved, the experiment resumes with the others
    only, and its tables are byte for byte those of an uninterrupted run."""
    path = write_experiment(tmp_path, tail="[estimation]\nseeds = 2\nhorizon_s = 1800.0")
    experiment = load_experiment(path)
    out_dir, runs_dir = experiment.estimation_dir, experiment.estimation_dir / estimation.RUNS_DIR
    every = {(rho, seed) for rho in estimation.RHOS for seed in range(2)}

    with killed_at_exit(start_tuner("estimation", path, "--root", tmp_path, "--jobs", "2")) as p:
        wait_while_running(p, lambda: list(runs_dir.glob("*.csv")), "a saved run")
        code, _, err = interrupt(p)
    assert_interrupted(code, err)
    wait_for(lambda: not alive_in_session(p.pid), timeout=30, what="the workers to end")
    saved = {run: fingerprint(run) for run in runs_dir.glob("*.csv")}
    assert 1 <= len(saved) < len(every)
    assert not estimation.is_current(out_dir, experiment.intersection, 2, 1800.0)

    simulated = []
    observe = estimation.observe

    def counted(intersection, rho, seed, *args):
        simulated.append((rho, seed))
        return observe(intersection, rho, seed, *args)

    monkeypatch.setattr(estimation, "observe", counted)  # one job: runs in this process
    estimation.run_estimation(experiment.intersection, out_dir, 2, 1800.0, jobs=1)
    assert len(simulated) == len(set(simulated)) == len(every) - len(saved)
    assert {estimation._run_path(runs_dir, *run) for run in simulated}.isdisjoint(saved)
    assert {run: fingerprint(run) for run in saved} == saved  # not written again
    assert estimation.is_current(out_dir, experiment.intersection, 2, 1800.0)
    (rho, seed) = simulated[0]  # saved at full precision: as observed
    green_s = estimation.green_for_capacity_s(saturation_flow_veh_h(experiment.intersection))
    fresh = observe(experiment.intersection, rho, seed, green_s, 1800.0)
    pd.testing.assert_frame_equal(
        estimation._read_run(estimation._run_path(runs_dir, rho, seed)), fresh, check_exact=True
    )

    monkeypatch.setattr(estimation, "observe", observe)
    reference = tmp_path / "uninterrupted"
    estimation.run_estimation(experiment.intersection, reference, 2, 1800.0, jobs=2)
    for name in ESTIMATION_CSVS:
        assert (out_dir / name).read_bytes() == (reference / name).read_bytes(), name
