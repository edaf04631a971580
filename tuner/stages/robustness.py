"""The robustness stage (paper section 4, Tables 5, 6 and 8): frozen optima under
+-20 % demand, random and platoon arrivals, on held-out seeds, run and resumed.

What the stage runs is planned in `tuner.stages.robustness_plan`; its command line,
`tuner robustness`, is `tuner.stages.robustness_command`.

The stage also stores the intersection's stop-line saturation flow, once per
results database: the value `tuner calibrate` recorded when it was measured by
this SUMO version, else measured (`tuner.simulation.saturation`).

Results go to one SQLite database (`tuner.stages.results`, which also reads them).
Worker processes (joblib, loky) simulate, or the workers of a Dask cluster
(`--cluster`, `tuner.stages.cluster`); the parent writes each finished run in one
transaction as it arrives, so a killed stage keeps every finished run and a
rerun computes only what is missing.
"""

from __future__ import annotations

import functools
import json
import os
import sqlite3
import sys
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from tuner.errors import InputError, ignore_ctrl_c_in_worker, workers_ignore_ctrl_c
from tuner.experiment.file import Experiment
from tuner.simulation.outcome import Evaluation
from tuner.simulation.saturation import saturation_flow
from tuner.site.network_site import NetworkSite
from tuner.site.profile import Profile
from tuner.site.site import Site
from tuner.stages import cluster as dask_cluster
from tuner.stages import results, robustness_plan
from tuner.stages.planned_run import Run

# a run's result as it arrives: (run, its measures, wall_s, cpu_s)
OnResult = Callable[[Run, Evaluation, float, float], None]


@dataclass(frozen=True)
class StageSummary:
    """What one call of `run_robustness` did."""

    path: Path
    planned: int
    already_done: int
    ran: int  # runs saved now
    simulated: int  # simulations for them (fewer when the tuned optimum is the paper's)
    wall_s: float
    jobs: int
    sweep_planned: int = 0  # of `planned`: runs of the penetration sweep


def run_robustness(
    experiment: Experiment,
    params: str = "best",
    seeds: int | None = None,
    jobs: int | None = None,
    *,
    storage: str | None = None,
    cluster: str | None = None,
    callback: Callable[[Run, Evaluation], None] | None = None,
    progress: bool = True,
) -> StageSummary:
    """Run (or resume) the robustness stage; return what was done.

    The tuned parameters are read from `storage` (default: the experiment's);
    the runs are simulated by `jobs` local processes, or by the workers of the
    Dask scheduler at `cluster` ("tcp://HOST:8786"). `callback(run, evaluation)`
    is called after each run is saved (tests use it to interrupt the stage).
    All input is checked, and the cluster reached, before the results database
    is created or opened for writing. The saturation flow is stored first, when
    the database has none.
    """
    robustness_plan.check_params_mode(params)
    if jobs is not None and jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    adaptive = experiment.robustness.until == "decided"
    if adaptive and seeds is not None:
        raise InputError(
            '--seeds: robustness.seeds.until = "decided" picks the seeds itself; leave --seeds out'
        )
    frozen = robustness_plan.frozen_params(experiment, params, storage)
    runs = robustness_plan.plan(experiment, params, seeds, frozen)
    config = robustness_plan.config(experiment)
    path = results.results_path(experiment)
    initialised = results.check_identity(path, experiment.name, config, frozen)
    client = None
    if cluster is not None:
        client = dask_cluster.connect(cluster)
    conn = results.open_for_writing(path, experiment.name, config, frozen, initialised)
    start = time.perf_counter()
    try:
        # the paper's template stores its saturation flow; a network site has none measured
        if experiment.intersection.paper_template and not results.has_saturation_flow(conn):
            results.save_saturation_flow(conn, saturation_flow(experiment.template))
        done = results.done(conn)
        if adaptive:
            runs = robustness_plan.needed(experiment, params, frozen, done)
        pending = [r for r in runs if r.key not in done]
        if client is None:
            n_jobs = max(1, min(jobs or os.cpu_count() or 1, len(pending)))
            simulate = functools.partial(execute, jobs=n_jobs)
        else:
            n_jobs = dask_cluster.workers(client)
            simulate = functools.partial(dask_cluster.execute, client, _simulate)
        simulated, already = 0, len(runs) - len(pending)
        while pending:
            simulated += _run_pending(
                conn, experiment, len(runs), pending, simulate, callback, progress
            )
            if not adaptive:
                break
            done = results.done(conn)
            runs = robustness_plan.needed(experiment, params, frozen, done)
            pending = [r for r in runs if r.key not in done]
    finally:
        conn.close()
        if client is not None:
            client.close()
    return StageSummary(
        path,
        len(runs),
        already,
        len(runs) - already,
        simulated,
        time.perf_counter() - start,
        n_jobs,
        sum(r.is_sweep for r in runs),
    )


class Execute(Protocol):
    """`execute`'s shape, its jobs (or the cluster) bound: simulate `runs`, calling
    `on_result` with each as it finishes."""

    def __call__(self, experiment: Experiment, runs: list[Run], *, on_result: OnResult) -> None: ...


def _run_pending(
    conn: sqlite3.Connection,
    experiment: Experiment,
    planned: int,
    pending: list[Run],
    simulate: Execute,
    callback: Callable[[Run, Evaluation], None] | None,
    progress: bool,
) -> int:
    """Save the pending runs, simulating each distinct simulation once by
    `simulate(experiment, runs, on_result)` (`execute`'s shape); return how many
    simulations ran. A run identical to a saved or simulated one (same demand,
    seed, controller and parameters, other params_source) is saved as a copy,
    with wall_s = cpu_s = 0."""
    from tqdm import tqdm

    bar = tqdm(
        total=planned,
        initial=planned - len(pending),
        desc="robustness",
        unit="run",
        file=sys.stderr,
        disable=not progress,
        dynamic_ncols=True,
    )
    groups: dict[tuple, list[Run]] = {}
    for run in pending:
        groups.setdefault(run.simulation, []).append(run)

    def save(run: Run, evaluation: Evaluation, wall_s: float, cpu_s: float) -> None:
        for k, twin in enumerate(groups[run.simulation]):
            results.save(
                conn, twin, evaluation, wall_s if k == 0 else 0.0, cpu_s if k == 0 else 0.0
            )
            bar.update(1)
            if callback is not None:
                callback(twin, evaluation)

    try:
        to_simulate = []
        for twins in groups.values():
            saved = results.saved_twin(conn, twins[0])
            if saved is None:
                to_simulate.append(twins[0])
            else:
                save(twins[0], saved, 0.0, 0.0)
        if to_simulate:
            simulate(experiment, to_simulate, on_result=save)
        return len(to_simulate)
    finally:
        bar.close()


def execute(experiment: Experiment, runs: list[Run], jobs: int, on_result: OnResult) -> None:
    """Simulate `runs` in `jobs` worker processes (joblib, loky) and call
    `on_result(run, evaluation, wall_s, cpu_s)` here, in the calling process, as
    each finishes (in any order). An exception from `on_result` (or Ctrl-C)
    cancels the runs not yet started."""
    from joblib import Parallel, delayed

    tasks = (
        delayed(_simulate)(
            experiment.intersection, experiment.profile(run.profile), experiment.horizon_s, run
        )
        for run in runs
    )
    parallel = Parallel(
        n_jobs=min(jobs, len(runs)), backend="loky", batch_size=1, return_as="generator_unordered"
    )
    with workers_ignore_ctrl_c():  # the pool starts here
        finished = parallel(tasks)
    try:
        for run, evaluation, wall_s, cpu_s in finished:
            on_result(run, evaluation, wall_s, cpu_s)
    finally:
        with warnings.catch_warnings():  # "N tasks ... have been cancelled" after Ctrl-C
            warnings.simplefilter("ignore", UserWarning)
            finished.close()


def _simulate(
    intersection: Site,
    profile: Profile | None,
    horizon_s: float | None,
    run: Run,
) -> tuple[Run, Evaluation, float, float]:
    """Worker: one simulation (a separate process under loky); also its wall and
    CPU seconds (CPU time does not grow when other programs share the cores)."""
    from tuner.simulation.estimators import QueueSource
    from tuner.simulation.evaluation import evaluate
    from tuner.simulation.site_demand import scaled_site
    from tuner.site.demand import Demand

    ignore_ctrl_c_in_worker()
    start, cpu = time.perf_counter(), time.process_time()
    demand = None  # a network site's own, its groups scaled with the run's seed
    if profile is not None:
        demand = Demand(profile, run.arrivals, run.major_scale, run.minor_scale, horizon_s)
    elif (run.major_scale, run.minor_scale) != (1.0, 1.0):
        assert isinstance(intersection, NetworkSite), "its own demand is route files to resample"
        major, minor = intersection.groups
        scale = {major: run.major_scale, minor: run.minor_scale}
        intersection = scaled_site(intersection, scale, run.seed)
    source = QueueSource(run.estimator, run.penetration)
    result = evaluate(intersection, demand, run.controller, run.params, run.seed, source)
    return run, result, time.perf_counter() - start, time.process_time() - cpu


def is_complete(experiment: Experiment, params: str = "best", storage: str | None = None) -> bool:
    """True when the results database holds the saturation flow and every run of
    the full stage (all seeds) in this params mode under the current settings
    and parameters. When the database holds runs of this mode,
    ``params="best"`` reads the studies in `storage` (InputError when one is
    missing or has no complete trial)."""
    robustness_plan.check_params_mode(params)
    path = results.results_path(experiment)
    meta = results.read_meta(path)
    if not meta or meta.get("name") != experiment.name:
        return False
    if experiment.intersection.paper_template and "saturation_flow" not in meta:
        return False
    recorded = json.loads(meta.get("frozen", "{}"))
    if not any(params in sources for sources in recorded.values()):
        return False  # no run of this mode yet (and no need to read the studies)
    frozen = robustness_plan.frozen_params(experiment, params, storage)
    try:
        if not results.check_identity(
            path, experiment.name, robustness_plan.config(experiment), frozen
        ):
            return False
    except InputError:
        return False
    conn = results.connect(experiment)
    try:
        done = results.done(conn)
    finally:
        conn.close()
    if experiment.robustness.until == "decided":
        return all(r.key in done for r in robustness_plan.needed(experiment, params, frozen, done))
    return all(r.key in done for r in robustness_plan.plan(experiment, params, None, frozen))
