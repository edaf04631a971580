"""The trial engine: one Optuna study searched by worker processes, resumable.

A `Search` (its settings, identity and `TrialObjective`: `tuner.search.objective`)
is created or resumed by `run_search` in a storage (`tuner.search.storage`) and
topped up to its target of finished trials: tuning a controller
(`tuner.stages.tuning`) or calibrating the simulation (`tuner.stages.calibration`).

Parallel work uses worker *processes* (libsumo runs one simulation per process;
Optuna's `n_jobs` uses threads, which return wrong numbers without an error).
Every worker calls `study.optimize(n_trials=1)` in a loop against the shared
storage; the study's lock (`tuner.search.claim`: the local workers' on SQLite, every
process's on every machine on PostgreSQL) serialises "fail the dead, count,
ask, suggest" so the study never overshoots its target and two workers never
sample at once. Trials of a dead worker are failed by their lapsed (or missing)
heartbeat and retried; trials interrupted by Ctrl-C are failed by Optuna and
retried on the next run, so a grid keeps no holes.
"""

from __future__ import annotations

import concurrent.futures
import ctypes
import dataclasses
import json
import math
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Sequence
from contextlib import AbstractContextManager
from typing import TYPE_CHECKING, Any, cast

from tuner.errors import InputError, WorkerError, workers_ignore_ctrl_c
from tuner.paths import shown_url
from tuner.search import batches
from tuner.search.claim import fail_dead, parent_lock, workers_lock
from tuner.search.objective import GridSettings, Parallel, Pruner, Search, Settings, Stop
from tuner.search.progress import Progress
from tuner.search.samplers import PRUNERS, make_pruner, make_sampler
from tuner.search.storage import heartbeat_settings, open_storage
from tuner.search.trials import best_trial, claimed, finished, paper_trial, snapshot, state

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import multiprocessing.process
    from multiprocessing.synchronize import Lock

    import optuna

    from tuner.config import Table
    from tuner.search.postgres import StudyLock

PARALLEL: tuple[Parallel, ...] = ("batches", "async")
STOPS: tuple[Stop, ...] = ("trials", "converged")
BATCH_SIZE = 4
# With n paired seeds the exact Wilcoxon p-value cannot fall below 2**-n, so at
# p = 0.1 nothing is pruned before 4 seeds; below 6 seeds pruning barely bites.
MIN_SEEDS_FOR_PRUNING = 6
POLL_S = 1.0
LOCK_TIMEOUT_S = 60
SPAWN = multiprocessing.get_context("spawn")  # starts the workers (libsumo is not fork-safe)


def search_budget(table: Table, steps: int, what: str, more: str) -> tuple[int, Pruner, float]:
    """(trials, pruner, p_threshold) of a search, read from its file. Wilcoxon
    pruning pairs `steps` (`what`: seeds, or simulations) per trial; `more` says
    how to add some."""
    trials = table.integer("trials", ge=1)
    pruner = table.choice("pruner", PRUNERS, "wilcoxon")
    table.check(
        pruner != "wilcoxon" or steps >= MIN_SEEDS_FOR_PRUNING,
        "pruner",
        f"wilcoxon needs at least {MIN_SEEDS_FOR_PRUNING} {what} (got {steps})",
        f'{more} or set pruner = "none"',
    )
    return trials, pruner, table.number("p_threshold", 0.1, gt=0, lt=1)


def search_mode(table: Table) -> tuple[Parallel, int, Stop]:
    """(parallel, batch_size, stop) of a search, read from its file: `stop` is
    "trials" (run all of them) or "converged" (`tuner.search.stopping`, the trials
    a cap), which batches need, so that every process stops at the same trial."""
    parallel = table.choice("parallel", PARALLEL, "batches")
    batch_size = table.integer("batch_size", BATCH_SIZE, ge=1)
    stop = table.choice("stop", STOPS, "trials")
    table.check(
        stop == "trials" or parallel == "batches",
        "stop",
        'converged needs parallel = "batches"',
        'drop parallel = "async"',
    )
    return parallel, batch_size, stop


def mode_config(study: Settings) -> dict[str, Any]:
    """How a study's trials are sampled in parallel and when it stops, for its
    identity: batches of another size sample other trials."""
    if study.parallel != "batches":
        return {}  # asynchronous, as every study was before batches
    stop = {"stop": study.stop} if study.stop != "trials" else {}
    return {"parallel": "batches", "batch_size": study.batch_size, **stop}


def target_trials(study: Settings, trials: int | None = None) -> int:
    """Finished trials a study aims at: `trials` or the file's, capped at the grid size."""
    target = study.trials if trials is None else trials
    if study.sampler == "grid":
        space = cast(GridSettings, study).space
        target = min(target, math.prod(len(p.grid()) for p in space))
    return target


def _create(search: Search, url: str) -> tuple[optuna.Study, optuna.storages.RDBStorage]:
    """The search's study in the storage at `url` (created, or resumed if its identity
    matches), and that storage."""
    import optuna

    study = search.study
    storage = open_storage(url)
    try:
        optuna_study = optuna.create_study(
            storage=storage,
            study_name=study.name,
            direction="minimize",
            sampler=make_sampler(study),
            pruner=make_pruner(study),
            load_if_exists=True,
        )
    except Exception as error:  # noqa: BLE001 - a storage that cannot be written to
        import sqlalchemy.exc

        if not isinstance(error, sqlalchemy.exc.SQLAlchemyError):
            raise
        reason = str(error).strip().splitlines()[0]
        raise InputError(f"--storage: cannot write to {shown_url(url)} ({reason})") from None
    # as the storage gives it back (JSON: tuples become lists)
    config = json.loads(json.dumps({**search.config(), **mode_config(study)}))
    stored = optuna_study.user_attrs.get("config")
    if stored is None:
        optuna_study.set_user_attr("config", config)
        optuna_study.set_user_attr("experiment", search.owner)
    elif stored != config:
        changed = ", ".join(k for k in {**stored, **config} if stored.get(k) != config.get(k))
        raise InputError(
            f"study {study.name!r} in {shown_url(url)} was tuned with different settings "
            f"({changed}); delete that study (`optuna delete-study`) or pass another --storage"
        )
    return optuna_study, storage


def _retry_interrupted(optuna_study: optuna.Study) -> None:
    """Re-enqueue the parameters of trials failed by Ctrl-C that have no retry yet."""
    import optuna

    every = optuna_study.get_trials(deepcopy=False)
    retried = {n for t in every for n in t.system_attrs.get("retry_history", [])}
    retry = optuna.storages.RetryHeartbeatStaleTrialCallback()
    for t in every:
        interrupted = t.user_attrs.get("interrupted", False)
        if t.state == state().FAIL and interrupted and t.number not in retried and t.params:
            retry(optuna_study, t)


# ---------------------------------------------------------------- workers


def _die_with_parent() -> None:
    """Linux: SIGTERM this worker when the tuning process dies (best effort)."""
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _worker(
    search: Search,
    url: str,
    target: int,
    index: int,
    first: int,
    lock: Lock | StudyLock,
    parent: int,
) -> None:
    """One worker process: trial after trial until the study has `target` claimed trials.

    It gets the search itself (pickled), not its file's path, so a caller's
    in-memory changes (a shorter horizon, say) reach the simulations.
    """
    import numpy as np
    import optuna

    _die_with_parent()
    if os.getppid() != parent:
        return
    try:
        study = search.study
        # Distinct, reproducible sampler streams per worker and per resume.
        seed = int(np.random.SeedSequence([study.sampler_seed, index, first]).generate_state(1)[0])
        storage = open_storage(url)
        optuna_study = optuna.load_study(
            study_name=study.name,
            storage=storage,
            sampler=make_sampler(study, seed),
            pruner=make_pruner(study),
        )
        objective = search.objective(lock)
        for _ in range(target):  # a cap: never more trials than the whole target
            # A worker killed while sampling leaves the lock taken: go on without it.
            objective.lock_held = lock.acquire(timeout=LOCK_TIMEOUT_S)
            try:
                fail_dead(optuna_study, storage)
                if claimed(optuna_study) >= target:
                    break
                optuna_study.optimize(objective, n_trials=1, gc_after_trial=False)
            except optuna.exceptions.UpdateFinishedTrialError:
                # Another process judged this trial stale (a heartbeat came too late)
                # and failed it; its parameters are being retried, so go on.
                continue
            finally:
                objective.release()
    except InputError as error:
        print(f"tuner: error: {error}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        sys.exit(130)


def _stop_workers(workers: Sequence[multiprocessing.process.BaseProcess]) -> None:
    """After Ctrl-C: let workers fail their trial themselves, then insist."""
    for wait_s, action in ((5, signal.SIGINT), (10, signal.SIGTERM), (5, None)):
        deadline = time.monotonic() + wait_s
        for w in workers:
            w.join(max(0.0, deadline - time.monotonic()))
        alive = [w for w in workers if w.is_alive()]
        if not alive or action is None:
            break
        for w in alive:
            if w.pid is not None:
                os.kill(w.pid, action)
    for w in workers:
        if w.is_alive():
            w.kill()


def _run_workers(
    search: Search, url: str, target: int, jobs: int, optuna_study: optuna.Study, progress: Progress
) -> list[int | None]:
    """Start up to `jobs` worker processes and watch them; their exit codes."""
    lock = workers_lock(url, search.study.name, SPAWN)
    first = len(optuna_study.get_trials(deepcopy=False))
    workers = [
        SPAWN.Process(
            target=_worker,
            args=(search, url, target, i, first, lock, os.getpid()),
            name=f"tuner-worker-{i}",
        )
        for i in range(jobs)
    ]
    for w in workers:
        w.start()
    try:
        while any(w.is_alive() for w in workers):
            for w in workers:
                w.join(POLL_S / len(workers))
            progress.update(snapshot(optuna_study))
    except KeyboardInterrupt:
        _stop_workers(workers)
        raise
    return [w.exitcode for w in workers]


def _wait_for_stale(
    optuna_study: optuna.Study,
    storage: optuna.storages.RDBStorage,
    lock: AbstractContextManager[object],
    progress: Progress,
) -> bool:
    """Trials RUNNING with no local worker: wait for their heartbeats to lapse.

    True when they were failed (and retried); False when they are still alive
    after a grace period, i.e. run by a worker elsewhere.
    """
    interval, grace = heartbeat_settings()
    running = optuna_study.get_trials(deepcopy=False, states=(state().RUNNING,))
    numbers = ", ".join(str(t.number) for t in running)
    progress.note(
        f"trial(s) {numbers} RUNNING with no worker here: a dead worker's are failed "
        f"and retried once their heartbeat lapses (<= {grace} s)"
    )
    deadline = time.monotonic() + grace + 2 * interval + 5
    while time.monotonic() < deadline:
        with lock:
            fail_dead(optuna_study, storage)
        if not optuna_study.get_trials(deepcopy=False, states=(state().RUNNING,)):
            return True
        time.sleep(POLL_S)
    progress.note(f"trial(s) {numbers} are still running elsewhere; leaving them")
    return False


@dataclasses.dataclass
class Outcome:
    """What one `run_search` did to one study."""

    name: str
    target: int
    complete: int
    pruned: int
    failed: int
    simulations: int
    wall_s: float
    best_value: float | None
    best_params: dict[str, Any] | None
    paper_value: float | None
    unit: str
    converged: bool = False  # stopped before its target (`stop = "converged"`)

    def line(self) -> str:
        stopped = ", converged" if self.converged else ""
        parts = [
            f"{self.name}: {self.complete}/{self.target} trials{stopped} ({self.pruned} "
            f"pruned, {self.failed} failed), {self.simulations} simulations, "
            f"{self.wall_s:.0f} s"
        ]
        if self.best_params is not None:
            params = ", ".join(f"{k}={v:g}" for k, v in self.best_params.items())
            parts.append(f"best {self.best_value:.4g} {self.unit} at {params}")
        if self.paper_value is not None:
            parts.append(f"paper's Table 4 parameters {self.paper_value:.2f} s/veh")
        return "; ".join(parts)


def _run_async(
    search: Search,
    url: str,
    target: int,
    jobs: int,
    optuna_study: optuna.Study,
    storage: optuna.storages.RDBStorage,
    lock: AbstractContextManager[object],
    progress: Progress,
) -> None:
    """Workers that each sample as soon as they are free, until the target."""
    study = search.study
    for _ in range(3 * target + 3):  # each round makes progress or stops
        if len(finished(optuna_study.get_trials(deepcopy=False))) >= target:
            break
        free = target - claimed(optuna_study)
        if free <= 0:  # RUNNING trials, none of them ours
            if _wait_for_stale(optuna_study, storage, lock, progress):
                continue
            break
        codes = _run_workers(search, url, target, min(jobs, free), optuna_study, progress)
        errors = [c for c in codes if c is not None and c > 0]
        if errors:
            raise WorkerError(
                f"{study.name}: a worker exited with status {errors[0]} (see above); "
                "finished trials are saved, rerun to resume"
            )
        if any(c is not None and c < 0 for c in codes):
            progress.note("a worker was killed; its trial will be retried")
        with lock:
            fail_dead(optuna_study, storage)


def _start_pool(jobs: int) -> concurrent.futures.ProcessPoolExecutor:
    """Worker processes for batch trials (spawned: libsumo is not fork-safe), every
    one started now, ignoring Ctrl-C from birth: the pool starts one per `submit`
    until it has `jobs`, and starting them on demand inside the trials' submits left
    this process ignoring Ctrl-C there, so one that came then was lost."""
    pool = concurrent.futures.ProcessPoolExecutor(
        jobs, mp_context=SPAWN, initializer=_die_with_parent
    )
    with workers_ignore_ctrl_c():
        for _ in range(jobs):
            pool.submit(int)
    return pool


def run_search(search: Search, url: str, jobs: int = 1, trials: int | None = None) -> Outcome:
    """Create or resume one study and top it up to its target of finished trials."""
    study = search.study
    target = target_trials(study, trials)
    started = time.monotonic()
    optuna_study, storage = _create(search, url)
    lock = parent_lock(url, study.name)
    with lock:  # once, whatever other processes do meanwhile
        if study.parallel == "async":  # batch trials are never failed: they are claimed again
            fail_dead(optuna_study, storage)
            _retry_interrupted(optuna_study)
        search.enqueue(optuna_study)
    progress = Progress(study.name, target, snapshot(optuna_study), search.unit)
    try:
        if study.parallel == "batches":
            batches.run_batches(
                search,
                optuna_study,
                storage,
                lock,
                _start_pool,
                target,
                study.batch_size,
                jobs,
                progress,
                POLL_S,
            )
        else:
            _run_async(search, url, target, jobs, optuna_study, storage, lock, progress)
        progress.update(snapshot(optuna_study))
    finally:
        progress.close()
    snap = snapshot(optuna_study)
    best = best_trial(optuna_study)
    paper = paper_trial(optuna_study, search.reference_params)
    return Outcome(
        name=study.name,
        target=target,
        complete=snap.complete,
        pruned=snap.pruned,
        failed=snap.failed,
        simulations=snap.simulations,
        wall_s=time.monotonic() - started,
        best_value=best.value if best else None,
        best_params=dict(best.params) if best else None,
        paper_value=paper.value if paper is not None and paper.state == state().COMPLETE else None,
        unit=search.unit,
        converged=snap.complete < target and batches.stopped(study, optuna_study, target),
    )
