"""Tuning: Optuna studies that replace the paper's grid search (section 2.1, Table 4).

Each `Study` of an experiment file becomes one plain Optuna study in an RDB
storage (SQLite beside the file by default). A trial evaluates one parameter
set seed by seed on the training seeds; each seed's overall average delay is
reported with the seed's index as the step, so a WilcoxonPruner can stop a trial
that is significantly worse than the best. A pruned trial returns the mean over
the seeds it ran and is marked `user_attrs["pruned"] = True` (raising
TrialPruned would make TPE rank it by one arbitrary seed).

Parallel work uses worker *processes* (libsumo runs one simulation per process;
Optuna's `n_jobs` uses threads, which return wrong numbers without an error).
Every worker calls `study.optimize(n_trials=1)` in a loop against the shared
storage; a lock shared by the local workers serialises "count, ask, suggest"
so the study never overshoots its target and two workers never sample at once.
Heartbeats mark trials whose worker died; they are failed and their parameters
retried (RetryHeartbeatStaleTrialCallback). Trials interrupted by Ctrl-C are
failed by Optuna and retried on the next run, so a grid keeps no holes.

Per trial `user_attrs`: `seeds`, `delay_s`, `stops`, `queue_m` (lists, one
entry per simulated seed), `simulations` (kept current while the trial runs),
`wall_s`, `pruned`, and `paper` on the trial enqueued with the paper's Table 4
optimum.
"""

from __future__ import annotations

import abc
import argparse
import ctypes
import dataclasses
import math
import multiprocessing
import os
import signal
import sys
import time
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.errors import InputError, WorkerError
from tuner.experiment import Experiment, Study, load_experiment

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

# Heartbeats: a RUNNING trial whose worker has not written one for GRACE seconds
# is failed and retried. TUNER_HEARTBEAT_S overrides the interval (tests use 1-2).
HEARTBEAT_INTERVAL_S = 10
GRACE_FACTOR = 3
SQLITE_TIMEOUT_S = 60
POLL_S = 1.0
LOCK_TIMEOUT_S = 60


def heartbeat_settings() -> tuple[int, int]:
    """(heartbeat_interval, grace_period) in seconds."""
    text = os.environ.get("TUNER_HEARTBEAT_S", str(HEARTBEAT_INTERVAL_S))
    try:
        interval = int(text)
    except ValueError:
        interval = 0
    if interval < 1:
        raise InputError(f"TUNER_HEARTBEAT_S: must be a whole number of seconds >= 1, got {text!r}")
    return interval, GRACE_FACTOR * interval


def _quiet() -> None:
    """No per-trial log lines (a failed trial re-raises) or experimental-feature warnings."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.ERROR)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    warnings.filterwarnings("ignore", category=FutureWarning, module="optuna")


# ---------------------------------------------------------------- storage


def _sqlite_path(url: str) -> Path | None:
    if not url.startswith("sqlite:///"):
        return None
    rest = url[len("sqlite:///") :].split("?")[0]
    if rest in ("", ":memory:"):
        return None
    return Path(rest)


def open_storage(url: str, must_exist: bool = False) -> optuna.storages.RDBStorage:
    """An RDB storage with a lock timeout (SQLite) and heartbeats that retry dead trials."""
    import optuna
    import sqlalchemy.exc

    _quiet()
    path = _sqlite_path(url)
    if path is not None:
        if must_exist and not path.exists():
            raise InputError(f"--storage: {path} does not exist: run `tuner tune <file>` first")
        if not path.parent.is_dir():
            raise InputError(
                f"--storage: cannot create {path}: directory {path.parent} does not exist"
            )
        engine_kwargs = {"connect_args": {"timeout": SQLITE_TIMEOUT_S}}
    else:
        engine_kwargs = {"pool_pre_ping": True}
    interval, grace = heartbeat_settings()
    try:
        return optuna.storages.RDBStorage(
            url,
            engine_kwargs=engine_kwargs,
            heartbeat_interval=interval,
            grace_period=grace,
            heartbeat_stale_trial_callback=optuna.storages.RetryHeartbeatStaleTrialCallback(),
        )
    except (sqlalchemy.exc.SQLAlchemyError, ImportError, ValueError, OSError) as error:
        reason = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        raise InputError(
            f"--storage: cannot open {url} ({reason}); give a writable sqlite:///path.db "
            "or another Optuna storage URL"
        ) from None


def _url(experiment: Experiment, storage: str | None) -> str:
    return storage or experiment.storage_url


def _study_of(experiment: Experiment, study: Study | str) -> Study:
    return experiment.study(study) if isinstance(study, str) else study


# ---------------------------------------------------------------- the search


def target_trials(study: Study, trials: int | None = None) -> int:
    """Finished trials a study aims at: `trials` or the file's, capped at the grid size."""
    target = study.trials if trials is None else trials
    if study.sampler == "grid":
        target = min(target, math.prod(len(p.grid()) for p in study.space))
    return target


class Search(abc.ABC):
    """One Optuna study as the trial engine sees it: settings, identity, objective.

    `study` holds the settings the engine reads (name, trials, sampler,
    sampler_seed, pruner, p_threshold, space); `owner` names the file it
    belongs to. Tuning a controller and calibrating the simulation are two
    kinds of search run by the same engine (workers, resume, heartbeats).
    """

    study: Study
    owner: str
    unit = "s/veh"  # of the objective's value

    @abc.abstractmethod
    def config(self) -> dict:
        """What the trials' values depend on; a resumed study must match it."""

    @abc.abstractmethod
    def objective(self, lock=None) -> TrialObjective:
        """The objective a worker runs, releasing `lock` once it has sampled."""

    @abc.abstractmethod
    def check(self) -> None:
        """Checks to make before any work, each naming its field."""

    @abc.abstractmethod
    def enqueue(self, optuna_study: optuna.Study) -> None:
        """Enqueue known points (once, across resumes)."""

    @property
    def reference_params(self) -> dict | None:
        """Published parameters to report beside the best (the paper's optimum)."""
        return None


@dataclasses.dataclass(frozen=True)
class ControllerSearch(Search):
    """Tune one controller's parameters on one profile (a `[[study]]`)."""

    experiment: Experiment
    study: Study

    @property
    def owner(self) -> str:
        return self.experiment.name

    def config(self) -> dict:
        study = self.study
        return {
            "profile": study.profile.name,
            "controller": study.controller,
            "arrivals": study.arrivals,
            "training_seeds": list(study.training_seeds),
            "horizon_s": self.experiment.horizon_s,
            "space": {p.name: [p.low, p.high, p.step] for p in study.space},
        }

    def objective(self, lock=None) -> Objective:
        return Objective(self.experiment, self.study, lock)

    def check(self) -> None:
        validate(self.experiment, self.study)

    def enqueue(self, optuna_study: optuna.Study) -> None:
        _enqueue_paper(optuna_study, self.study)

    @property
    def reference_params(self) -> dict | None:
        return self.study.paper_params if self.study.enqueue_paper else None


def _on_step(p, value: float) -> bool:
    if not p.low - 1e-9 <= value <= p.high + 1e-9:
        return False
    if p.step is None:
        return True
    k = (value - p.low) / p.step
    return abs(k - round(k)) < 1e-9


def validate(experiment: Experiment, study: Study) -> None:
    """Checks that the experiment loader leaves to tuning, each naming its field."""
    from tuner.controller import make_policy

    where = f"{experiment.path.name}: study {study.name}"
    for p in study.space:
        if study.sampler == "grid" and p.step is None:
            raise InputError(
                f"{where}: space.{study.controller}.{p.name}: the grid sampler needs a step; "
                "write [low, high, step]"
            )
        if p.integer and p.step is not None and not float(p.step).is_integer():
            raise InputError(
                f"{where}: space.{study.controller}.{p.name}: step {p.step:g} must be whole seconds"
            )
    for bound in ("low", "high"):
        params = {p.name: getattr(p, bound) for p in study.space}
        try:
            make_policy(study.controller, params, experiment.intersection.timing)
        except InputError as error:
            raise InputError(f"{where}: space {bound} bound: {error}") from None


def suggest(trial: optuna.Trial, study: Study) -> dict:
    """Ints with a step for whole-second parameters, floats for beta."""
    params = {}
    for p in study.space:
        if p.integer:
            step = int(p.step) if p.step is not None else 1
            params[p.name] = trial.suggest_int(p.name, int(p.low), int(p.high), step=step)
        else:
            params[p.name] = trial.suggest_float(p.name, p.low, p.high, step=p.step)
    return params


def make_sampler(study: Study, seed: int | None = None) -> optuna.samplers.BaseSampler:
    import optuna

    seed = study.sampler_seed if seed is None else seed
    if study.sampler == "tpe":  # Optuna 5: multivariate and constant_liar by default
        return optuna.samplers.TPESampler(seed=seed)
    if study.sampler == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if study.sampler == "grid":  # deduplicates an enqueued on-grid point; GridSampler does not
        return optuna.samplers.BruteForceSampler(seed=seed)
    raise InputError(f"sampler: unknown {study.sampler!r}; choose tpe, grid, random")


def make_pruner(study: Study) -> optuna.pruners.BasePruner:
    import optuna

    if study.pruner == "wilcoxon":
        return optuna.pruners.WilcoxonPruner(p_threshold=study.p_threshold)
    return optuna.pruners.NopPruner()


class TrialObjective(abc.ABC):
    """A trial run instance by instance, each instance's value reported as a
    pruning step (WilcoxonPruner pairs steps across trials), so a trial
    significantly worse than the best stops early."""

    def __init__(self, pruner: str, lock=None):
        self.pruning = pruner != "none"
        self.lock = lock
        self.lock_held = False

    def release(self) -> None:
        if self.lock is not None and self.lock_held:
            self.lock_held = False
            self.lock.release()

    @abc.abstractmethod
    def suggest(self, trial: optuna.Trial) -> dict:
        """Sample the trial's parameters."""

    @abc.abstractmethod
    def instances(self) -> list:
        """The pruning steps, in order (e.g. training seeds)."""

    @abc.abstractmethod
    def run(self, params: dict, instance) -> tuple[float, int]:
        """Evaluate one instance: (the value to report, simulations it took)."""

    @abc.abstractmethod
    def value(self, trial: optuna.Trial, done: list) -> float:
        """The trial's value from the instances run so far; sets its user attrs."""

    def __call__(self, trial: optuna.Trial) -> float:
        try:
            params = self.suggest(trial)
        finally:
            self.release()  # sampled: the next worker may ask now
        started = time.perf_counter()
        # A retried trial starts with its failed original's attrs: reset the counters.
        for key, value in (("interrupted", False), ("simulations", 0)):
            if key in trial.user_attrs:
                trial.set_user_attr(key, value)
        instances = self.instances()
        done, simulations, pruned = [], 0, False
        try:
            for index, instance in enumerate(instances):
                reported, used = self.run(params, instance)
                done.append(instance)
                simulations += used
                trial.set_user_attr("simulations", simulations)
                trial.report(reported, step=index)
                last = index == len(instances) - 1
                if self.pruning and not last and trial.should_prune():
                    pruned = True
                    break
        except KeyboardInterrupt:
            trial.set_user_attr("interrupted", True)  # failed by Optuna, retried on resume
            raise
        value = self.value(trial, done)
        trial.set_user_attr("pruned", pruned)
        trial.set_user_attr("wall_s", round(time.perf_counter() - started, 3))
        return value


class Objective(TrialObjective):
    """Mean overall delay over the training seeds, evaluated and reported seed by seed."""

    def __init__(self, experiment: Experiment, study: Study, lock=None):
        from tuner.network import Demand

        super().__init__(study.pruner, lock)
        self.experiment = experiment
        self.study = study
        self.demand = Demand(study.profile, study.arrivals, 1.0, 1.0, experiment.horizon_s)
        self.measures: dict[int, object] = {}

    def suggest(self, trial: optuna.Trial) -> dict:
        return suggest(trial, self.study)

    def instances(self) -> list[int]:
        return list(self.study.training_seeds)

    def run(self, params: dict, seed: int) -> tuple[float, int]:
        from tuner.evaluation import evaluate

        result = evaluate(
            self.experiment.intersection, self.demand, self.study.controller, params, seed
        )
        self.measures[seed] = result.overall
        return result.overall.delay_s, 1

    def value(self, trial: optuna.Trial, done: list[int]) -> float:
        overall = [self.measures[seed] for seed in done]
        trial.set_user_attr("seeds", done)
        for name in ("delay_s", "stops", "queue_m"):
            trial.set_user_attr(name, [getattr(m, name) for m in overall])
        return sum(m.delay_s for m in overall) / len(overall)


# ---------------------------------------------------------------- trials and studies


def _states():
    import optuna

    return optuna.trial.TrialState


def _complete(trials) -> list:
    return [t for t in trials if t.state == _states().COMPLETE]


def _claimed(optuna_study: optuna.Study) -> int:
    states = _states()
    trials = optuna_study.get_trials(deepcopy=False, states=(states.COMPLETE, states.RUNNING))
    return len(trials)


def _simulations(trials) -> int:
    # A WAITING retry carries a copy of its failed original's attrs: not its own work.
    waiting = _states().WAITING
    return sum(int(t.user_attrs.get("simulations", 0)) for t in trials if t.state != waiting)


def simulations_used(optuna_study: optuna.Study) -> int:
    """Simulations run by every trial, finished, failed or running (not waiting)."""
    return _simulations(optuna_study.get_trials(deepcopy=False))


def _chosen(trials) -> list:
    """COMPLETE trials that ran every seed (not pruned)."""
    return [t for t in _complete(trials) if not t.user_attrs.get("pruned", False)]


def best_trial(optuna_study: optuna.Study):
    """The best COMPLETE trial that was not pruned, or None."""
    chosen = _chosen(optuna_study.get_trials(deepcopy=False))
    return min(chosen, key=lambda t: t.value) if chosen else None


def paper_trial(optuna_study: optuna.Study, params: dict | None = None):
    """The trial enqueued with the paper's Table 4 optimum (the latest retry), or None.

    With `params` (a Study's `paper_params`), a COMPLETE trial that the sampler
    happened to run at those parameters before they were enqueued also counts.
    """
    trials = optuna_study.get_trials(deepcopy=False)
    marked = [t for t in trials if t.user_attrs.get("paper")]
    if not marked and params:
        marked = [t for t in trials if _same_params(t.params, params)]
    complete = _complete(marked)
    return (complete or marked or [None])[-1]


def _same_params(values: dict | None, params: dict) -> bool:
    return bool(values) and all(
        name in values and abs(float(values[name]) - float(v)) < 1e-9 for name, v in params.items()
    )


def load_study(
    experiment: Experiment, study: Study | str, storage: str | None = None
) -> optuna.Study:
    """An existing study; InputError when it was never tuned."""
    import optuna

    study = _study_of(experiment, study)
    url = _url(experiment, storage)
    backend = open_storage(url, must_exist=True)
    try:
        return optuna.load_study(
            study_name=study.name, storage=backend, sampler=make_sampler(study),
            pruner=make_pruner(study),
        )  # fmt: skip
    except KeyError:
        raise InputError(
            f"study {study.name!r} not found in {url}: run `tuner tune {experiment.path.name}` "
            "first"
        ) from None


def best_params(experiment: Experiment, study: Study | str, storage: str | None = None) -> dict:
    """Parameters of the best COMPLETE trial that ran every training seed."""
    study = _study_of(experiment, study)
    trial = best_trial(load_study(experiment, study, storage))
    if trial is None:
        raise InputError(
            f"study {study.name!r} has no complete trial yet: run `tuner tune "
            f"{experiment.path.name}`"
        )
    return dict(trial.params)


def is_complete(
    experiment: Experiment,
    study: Study | str,
    storage: str | None = None,
    trials: int | None = None,
) -> bool:
    """Whether the study has its target number of finished trials (False if missing)."""
    study = _study_of(experiment, study)
    try:
        optuna_study = load_study(experiment, study, storage)
    except InputError:
        return False
    done = len(_complete(optuna_study.get_trials(deepcopy=False)))
    return done >= target_trials(study, trials)


def _create(search: Search, url: str) -> optuna.Study:
    import optuna

    study = search.study
    backend = open_storage(url)
    try:
        optuna_study = optuna.create_study(
            storage=backend, study_name=study.name, direction="minimize",
            sampler=make_sampler(study), pruner=make_pruner(study), load_if_exists=True,
        )  # fmt: skip
    except Exception as error:  # noqa: BLE001 - a storage that cannot be written to
        import sqlalchemy.exc

        if not isinstance(error, sqlalchemy.exc.SQLAlchemyError):
            raise
        reason = str(error).strip().splitlines()[0]
        raise InputError(f"--storage: cannot write to {url} ({reason})") from None
    config = search.config()
    stored = optuna_study.user_attrs.get("config")
    if stored is None:
        optuna_study.set_user_attr("config", config)
        optuna_study.set_user_attr("experiment", search.owner)
    elif stored != config:
        changed = ", ".join(k for k in config if stored.get(k) != config[k])
        raise InputError(
            f"study {study.name!r} in {url} was tuned with different settings ({changed}); "
            "delete that study (`optuna delete-study`) or pass another --storage"
        )
    return optuna_study


def _retry_interrupted(optuna_study: optuna.Study) -> int:
    """Re-enqueue the parameters of trials failed by Ctrl-C that have no retry yet."""
    import optuna

    trials = optuna_study.get_trials(deepcopy=False)
    retried = {n for t in trials for n in t.system_attrs.get("retry_history", [])}
    retry = optuna.storages.RetryHeartbeatStaleTrialCallback()
    count = 0
    for t in trials:
        interrupted = t.user_attrs.get("interrupted", False)
        if t.state == _states().FAIL and interrupted and t.number not in retried and t.params:
            retry(optuna_study, t)
            count += 1
    return count


def _enqueue_paper(optuna_study: optuna.Study, study: Study) -> bool:
    """Enqueue the paper's Table 4 optimum once (a retry or a finished one counts)."""
    params = study.paper_params
    if not (study.enqueue_paper and params):
        return False
    space = {p.name: p for p in study.space}
    for name, value in params.items():
        p = space.get(name)
        if p is None or not _on_step(p, float(value)):
            print(
                f"tuner: note: {study.name}: the paper's {name}={value:g} is outside the search "
                "space or off its step; not enqueued", file=sys.stderr,
            )  # fmt: skip
            return False

    for t in optuna_study.get_trials(deepcopy=False):
        if t.state == _states().FAIL:
            continue
        fixed = t.system_attrs.get("fixed_params")
        if (
            t.user_attrs.get("paper")
            or _same_params(t.params, params)
            or _same_params(fixed, params)
        ):
            return False
    typed = {n: (int(v) if space[n].integer else float(v)) for n, v in params.items()}
    optuna_study.enqueue_trial(typed, user_attrs={"paper": True})
    return True


# ---------------------------------------------------------------- workers


def _die_with_parent() -> None:
    """Linux: SIGTERM this worker when the tuning process dies (best effort)."""
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _worker(
    search: Search, url: str, target: int, index: int, first: int, lock, parent: int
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
        _quiet()
        study = search.study
        # Distinct, reproducible sampler streams per worker and per resume.
        seed = int(np.random.SeedSequence([study.sampler_seed, index, first]).generate_state(1)[0])
        optuna_study = optuna.load_study(
            study_name=study.name, storage=open_storage(url), sampler=make_sampler(study, seed),
            pruner=make_pruner(study),
        )  # fmt: skip
        objective = search.objective(lock)
        for _ in range(target):  # a cap: never more trials than the whole target
            # A worker killed while sampling leaves the lock taken: go on without it.
            objective.lock_held = lock.acquire(timeout=LOCK_TIMEOUT_S)
            try:
                if _claimed(optuna_study) >= target:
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


# ---------------------------------------------------------------- progress


@dataclasses.dataclass
class Snapshot:
    complete: int
    pruned: int
    failed: int
    running: int
    simulations: int
    best: float | None

    @classmethod
    def of(cls, optuna_study: optuna.Study) -> Snapshot:
        states = _states()
        trials = optuna_study.get_trials(deepcopy=False)
        complete = _complete(trials)
        chosen = _chosen(trials)
        return cls(
            complete=len(complete),
            pruned=sum(1 for t in complete if t.user_attrs.get("pruned")),
            failed=sum(1 for t in trials if t.state == states.FAIL),
            running=sum(1 for t in trials if t.state == states.RUNNING),
            simulations=_simulations(trials),
            best=min(t.value for t in chosen) if chosen else None,
        )


def _terminal_width() -> int:
    """Columns of the terminal on stderr; 0 when it is not one (or reports no size)."""
    try:
        if not sys.stderr.isatty():
            return 0
        size = os.get_terminal_size(sys.stderr.fileno())
    except (OSError, ValueError, AttributeError):
        return 0
    return size.columns if size.lines > 0 else 0  # tqdm draws nothing with 0 lines


class Progress:
    """A tqdm bar on a terminal, else one stderr line per finished trial."""

    def __init__(self, name: str, target: int, start: Snapshot, unit: str = "s/veh"):
        self.name = name
        self.unit = unit
        self.target = target
        self.last = start
        self.bar = None
        if _terminal_width() >= 40:
            from tqdm import tqdm

            self.bar = tqdm(
                total=target, initial=min(start.complete, target), desc=name, unit="trial",
                file=sys.stderr, dynamic_ncols=True,
            )  # fmt: skip
            self._postfix(start)

    def _postfix(self, s: Snapshot) -> None:
        best = f"{s.best:.2f}" if s.best is not None else "-"
        self.bar.set_postfix_str(f"best {best} {self.unit}, pruned {s.pruned}, "
                                 f"sims {s.simulations}")  # fmt: skip

    def update(self, s: Snapshot) -> None:
        if s == self.last:
            return
        if self.bar is not None:
            self.bar.update(min(s.complete, self.target) - self.bar.n)
            self._postfix(s)
        elif s.complete != self.last.complete:
            best = f"{s.best:.4g} {self.unit}" if s.best is not None else "-"
            print(
                f"{self.name}: {s.complete}/{self.target} trials, best {best}, "
                f"pruned {s.pruned}, failed {s.failed}, simulations {s.simulations}",
                file=sys.stderr, flush=True,
            )  # fmt: skip
        self.last = s

    def note(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(f"{self.name}: {text}", file=sys.stderr)
        else:
            print(f"{self.name}: {text}", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _stop_workers(workers: list) -> None:
    """After Ctrl-C: let workers fail their trial themselves, then insist."""
    for wait_s, action in ((5, signal.SIGINT), (10, signal.SIGTERM), (5, None)):
        deadline = time.monotonic() + wait_s
        for w in workers:
            w.join(max(0.0, deadline - time.monotonic()))
        alive = [w for w in workers if w.is_alive()]
        if not alive or action is None:
            break
        for w in alive:
            os.kill(w.pid, action)
    for w in workers:
        if w.is_alive():
            w.kill()


def _run_workers(search, url, target, jobs, optuna_study, progress) -> list[int]:
    """Start up to `jobs` worker processes and watch them; their exit codes."""
    ctx = multiprocessing.get_context("spawn")
    lock = ctx.Lock()
    first = len(optuna_study.get_trials(deepcopy=False))
    workers = [
        ctx.Process(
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
            progress.update(Snapshot.of(optuna_study))
    except KeyboardInterrupt:
        _stop_workers(workers)
        raise
    return [w.exitcode for w in workers]


def _wait_for_stale(optuna_study: optuna.Study, progress: Progress) -> bool:
    """Trials RUNNING with no local worker: wait for their heartbeats to lapse.

    True when they were failed (and retried); False when they are still alive
    after a grace period, i.e. run by a worker elsewhere.
    """
    import optuna

    interval, grace = heartbeat_settings()
    running = optuna_study.get_trials(deepcopy=False, states=(_states().RUNNING,))
    numbers = ", ".join(str(t.number) for t in running)
    progress.note(f"trial(s) {numbers} left RUNNING by a dead worker; failing them and retrying "
                  f"their parameters once their heartbeat lapses (<= {grace} s)")  # fmt: skip
    deadline = time.monotonic() + grace + 2 * interval + 5
    while time.monotonic() < deadline:
        optuna.storages.fail_stale_trials(optuna_study)
        if not optuna_study.get_trials(deepcopy=False, states=(_states().RUNNING,)):
            return True
        time.sleep(POLL_S)
    progress.note(f"trial(s) {numbers} are still running elsewhere; leaving them")
    return False


@dataclasses.dataclass
class Outcome:
    """What one `tune` run did to one study."""

    name: str
    target: int
    complete: int
    pruned: int
    failed: int
    simulations: int
    wall_s: float
    best_value: float | None
    best_params: dict | None
    paper_value: float | None
    paper_params: dict | None
    unit: str = "s/veh"

    def line(self) -> str:
        parts = [
            f"{self.name}: {self.complete}/{self.target} trials ({self.pruned} pruned, "
            f"{self.failed} failed), {self.simulations} simulations, {self.wall_s:.0f} s"
        ]
        if self.best_params is not None:
            params = ", ".join(f"{k}={v:g}" for k, v in self.best_params.items())
            parts.append(f"best {self.best_value:.4g} {self.unit} at {params}")
        if self.paper_value is not None:
            parts.append(f"paper's Table 4 parameters {self.paper_value:.2f} s/veh")
        return "; ".join(parts)


def run_search(search: Search, url: str, jobs: int = 1, trials: int | None = None) -> Outcome:
    """Create or resume one study and top it up to its target of finished trials."""
    import optuna

    study = search.study
    search.check()
    target = target_trials(study, trials)
    started = time.monotonic()
    optuna_study = _create(search, url)
    optuna.storages.fail_stale_trials(optuna_study)
    _retry_interrupted(optuna_study)
    search.enqueue(optuna_study)
    progress = Progress(study.name, target, Snapshot.of(optuna_study), search.unit)
    try:
        for _ in range(3 * target + 3):  # each round makes progress or stops
            if len(_complete(optuna_study.get_trials(deepcopy=False))) >= target:
                break
            free = target - _claimed(optuna_study)
            if free <= 0:  # RUNNING trials, none of them ours
                if _wait_for_stale(optuna_study, progress):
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
            optuna.storages.fail_stale_trials(optuna_study)
        progress.update(Snapshot.of(optuna_study))
    finally:
        progress.close()
    snap = Snapshot.of(optuna_study)
    best = best_trial(optuna_study)
    paper = paper_trial(optuna_study, search.reference_params)
    paper_done = paper is not None and paper.state == _states().COMPLETE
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
        paper_value=paper.value if paper_done else None,
        paper_params=dict(paper.params) if paper_done else None,
        unit=search.unit,
    )


def tune(
    experiment: Experiment,
    only: str | None = None,
    jobs: int = 1,
    trials: int | None = None,
    storage: str | None = None,
) -> list[Outcome]:
    """Create or resume every study of an experiment (or the one named `only`)."""
    if jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    if trials is not None and trials < 1:
        raise InputError(f"--trials: must be >= 1, got {trials}")
    studies = [experiment.study(only)] if only is not None else list(experiment.studies)
    for study in studies:
        validate(experiment, study)
    url = _url(experiment, storage)
    open_storage(url)  # fail on a bad storage before any work
    return [run_search(ControllerSearch(experiment, s), url, jobs, trials) for s in studies]


# ---------------------------------------------------------------- command line


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "tune",
        help="create or resume the Optuna studies of an experiment file",
        description="Tune each study of an experiment file with Optuna: every trial is "
        "simulated seed by seed on the training seeds and pruned (Wilcoxon) when significantly "
        "worse than the best. Studies live in SQLite beside the file unless --storage says "
        "otherwise; rerunning the command resumes them up to their trial target.",
        epilog="examples:\n  tuner tune studies/smoke.toml\n"
        "  tuner tune studies/paper.toml --only profile1-ql --jobs 2\n"
        "  optuna studies --storage sqlite:///studies/smoke.db",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="an experiment file, e.g. studies/quick.toml")
    parser.add_argument("--only", metavar="NAME", help="tune only this study (e.g. profile1-ql)")
    parser.add_argument(
        "--jobs", type=int, default=1, metavar="N",
        help="worker processes sharing the storage (default 1; one simulation each)",
    )  # fmt: skip
    parser.add_argument(
        "--trials", type=int, metavar="N",
        help="finished trials to reach per study (default: the file's)",
    )  # fmt: skip
    parser.add_argument(
        "--storage", metavar="URL",
        help="an Optuna storage URL (default: sqlite:///<file>.db beside the experiment file)",
    )  # fmt: skip
    parser.set_defaults(func=_command)


def _command(args) -> None:
    experiment = load_experiment(args.experiment)
    for outcome in tune(experiment, args.only, args.jobs, args.trials, args.storage):
        print(outcome.line())
