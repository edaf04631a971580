"""The robustness stage on a Dask cluster (`--cluster`, tuner.stages.cluster): a real
LocalCluster of two one-thread worker processes, started by the tests
(conftest's `dask_cluster`). Results as the local run's, a killed worker loses
and doubles nothing, libsumo's errors arrive readable, and a crowded or absent
cluster is refused on one line. (Ctrl-C on the cluster: test_interrupts.)
"""

import logging
import os
import signal

import pg_server
import pytest

from tests.checks import assert_one_line_error
from tests.processes import wait_for
from tests.stage_files import assert_exactly_once, load_experiment, write_experiment
from tuner import cli
from tuner.stages import cluster, results
from tuner.stages.robustness import run_robustness
from tuner.stages.robustness_plan import plan

pytestmark = pytest.mark.sumo


def stage(tmp_path, name: str, horizon_s: float = 300.0):
    """A stage of 40 runs (5 demand levels, 2 arrival types, 2 seeds, 2 controllers)
    in a root of its own."""
    root = tmp_path / name
    return load_experiment(
        write_experiment(root, arrivals=("random", "platoon"), horizon_s=horizon_s)
    )


def table(experiment):
    frame = results.load_results(experiment)
    return frame.sort_values(
        ["scenario", "arrivals", "seed", "controller", "street"], ignore_index=True
    )


def test_the_cluster_gives_the_local_results(tmp_path, dask_cluster):
    local, remote = stage(tmp_path, "local"), stage(tmp_path, "remote")
    run_robustness(local, "paper", jobs=2, progress=False)
    summary = run_robustness(
        remote, "paper", cluster=dask_cluster.scheduler_address, progress=False
    )
    assert (summary.ran, summary.jobs) == (len(plan(remote, "paper")), 2)
    assert_exactly_once(remote)
    assert table(remote).equals(table(local))


def test_a_killed_worker_loses_and_doubles_nothing(tmp_path, dask_cluster, dask_client):
    experiment = stage(tmp_path, "killed", horizon_s=900.0)  # runs long enough to kill one
    saved, killed = [], []

    def kill_a_busy_worker(run, details):
        saved.append(run.key)
        if len(saved) == 2:  # 38 runs to go: both workers have some
            busy = next(address for address, keys in dask_client.processing().items() if keys)
            os.kill(dask_client.run(os.getpid, workers=[busy])[busy], signal.SIGKILL)
            killed.append(busy)

    run_robustness(
        experiment,
        "paper",
        cluster=dask_cluster.scheduler_address,
        callback=kill_a_busy_worker,
        progress=False,
    )
    assert sorted(saved) == sorted({r.key for r in plan(experiment, "paper")})
    assert_exactly_once(experiment)

    def replaced():  # by its nanny, under another address
        workers = dask_client.scheduler_info()["workers"]
        return len(workers) == 2 and killed[0] not in workers

    wait_for(replaced, timeout=60, what="the nanny to replace the killed worker")


def unknown_vehicle(intersection, profile) -> None:
    """A task that makes libsumo raise its (unpicklable) TraCIException mid-simulation."""
    import libsumo

    from tuner.simulation import loop
    from tuner.simulation.network import build_scenario
    from tuner.site.demand import Demand

    files = build_scenario(intersection, Demand(profile, horizon_s=60.0))
    with loop.running(files, seed=1):
        libsumo.simulationStep()
        libsumo.vehicle.getSpeed("no-such-vehicle")


def test_libsumo_errors_arrive_readable(dask_cluster, intersection, profile1):
    with cluster.connect(dask_cluster.scheduler_address) as client:
        future = client.submit(
            cluster.plain_errors(unknown_vehicle), intersection, profile1, pure=False
        )
        with pytest.raises(
            cluster.TaskError, match="^TraCIException: Vehicle 'no-such-vehicle' is not known"
        ):
            future.result()


def test_workers_with_two_threads_are_refused(tmp_path, capsys):
    from distributed import LocalCluster

    experiment = stage(tmp_path, "crowded")
    with LocalCluster(
        n_workers=1,
        processes=True,
        threads_per_worker=2,
        dashboard_address=":0",
        silence_logs=logging.ERROR,
    ) as crowded:
        code = cli.main(
            [
                "robustness",
                str(experiment.path),
                "--params",
                "paper",
                "--root",
                str(experiment.root),
                "--cluster",
                crowded.scheduler_address,
            ]
        )
    assert_one_line_error(code, capsys.readouterr().err, "runs 2 threads", "--nthreads 1")
    assert not experiment.results_dir.exists()


def test_no_scheduler_there(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 1)
    experiment = stage(tmp_path, "alone")
    address = f"tcp://127.0.0.1:{pg_server.free_port()}"  # nothing listens there
    code = cli.main(
        [
            "robustness",
            str(experiment.path),
            "--params",
            "paper",
            "--root",
            str(experiment.root),
            "--cluster",
            address,
        ]
    )
    assert_one_line_error(code, capsys.readouterr().err, f"no Dask scheduler at {address}")
    assert not experiment.results_dir.exists()
