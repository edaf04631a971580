"""Deterministic parallel search: trials sampled and judged in synchronous batches.

A study searched in batches of B trials gets the same trials (numbers,
parameters, states, values) whatever the number of worker processes, the
number of `tuner tune` processes sharing a PostgreSQL study, or the machines'
speed:
- batch k is sampled by one process, holding the study's lock, from the
  trials of batches 0 .. k-1 only (all finished by then), with a sampler
  seeded by (sampler_seed, k); the trials of batch k are asked in turn, so
  TPE's constant liar sees the same running trials every time;
- a trial is pruned only against the best trial of the earlier batches
  (Optuna's `WilcoxonPruner` rule, judged in an in-memory study holding that
  trial alone), never against a result that another worker happened to finish
  first;
- a trial is evaluated by whichever process claims it, away from Optuna (a
  `BatchTrial` in a worker process); its values, user attrs and pruning steps
  are written back when it finishes, and it is told (`Study.tell`) through a
  study whose sampler does nothing after a trial. A trial whose claimant stopped
  (Ctrl-C releases its claims; a killed process's claim lapses after the
  heartbeat grace period) stays RUNNING with its parameters and is claimed
  again, so an interrupted study resumes with the very trials it would have run;
- a trial sampled at the parameters of an earlier batch's trial recalls that
  trial's instances instead of simulating them again (`REPEATS`): the same
  values, no simulations.

The price is stragglers: a batch's last trial holds up the next batch's
sampling while the other workers wait.
"""

from __future__ import annotations

import concurrent.futures
import time
import uuid
import warnings
from collections.abc import Callable, Collection, Sequence
from contextlib import AbstractContextManager
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from tuner.search.objective import Search, Settings
from tuner.search.pool import terminate_workers
from tuner.search.progress import Progress
from tuner.search.samplers import make_pruner, make_sampler
from tuner.search.storage import heartbeat_settings
from tuner.search.trials import finished, repeat_of, snapshot, state, value_of

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna
    from optuna.trial import FrozenTrial

BATCH = "batch"  # user attr: the batch a trial belongs to
CLAIM = "claim"  # user attr: [claimant token, unix time of its last renewal]
REFERENCE = "pruning_reference"  # user attr: the trial a batch trial is pruned against
REPEATS = "repeats"  # user attr: an earlier batch's trial at the same parameters, recalled
BROKEN_POOLS = 3  # a killed worker breaks the pool: the search gives up after more in a row


def batch_seed(sampler_seed: int, batch: int) -> int:
    """The sampler's seed for one batch: a function of the file's seed and the batch only."""
    return int(np.random.SeedSequence([sampler_seed, batch]).generate_state(1)[0])


def _judging_study(reference: FrozenTrial) -> optuna.Study:
    """An in-memory study whose one trial is `reference`: its best, for a pruner."""
    import optuna

    verbosity = optuna.logging.get_verbosity()
    optuna.logging.set_verbosity(optuna.logging.WARNING)  # not "A new study created in memory"
    try:
        study = optuna.create_study(direction="minimize", sampler=optuna.samplers.RandomSampler())
    finally:
        optuna.logging.set_verbosity(verbosity)
    study.add_trial(reference)
    return study


class BatchTrial:
    """A trial run in a worker process for a batch (an `ObjectiveTrial`): the fixed
    parameters and user attrs of an `optuna.trial.FixedTrial`, its reported steps
    kept, and pruning judged by `pruner` against the frozen `reference` trial alone
    (None: no pruning)."""

    def __init__(
        self,
        number: int,
        params: dict[str, Any],
        pruner: optuna.pruners.BasePruner | None,
        reference: FrozenTrial | None,
    ):
        import optuna

        self._fixed = optuna.trial.FixedTrial(params, number)
        self.number = number
        self.intermediate_values: dict[int, float] = {}
        self._pruner = pruner
        self._judge = None if pruner is None or reference is None else _judging_study(reference)

    @property
    def params(self) -> dict[str, Any]:
        return self._fixed.params

    @property
    def user_attrs(self) -> dict[str, Any]:
        return self._fixed.user_attrs

    def set_user_attr(self, key: str, value: Any) -> None:
        self._fixed.set_user_attr(key, value)

    def suggest_float(
        self, name: str, low: float, high: float, *, step: float | None = None, log: bool = False
    ) -> float:
        return self._fixed.suggest_float(name, low, high, step=step, log=log)

    def suggest_int(
        self, name: str, low: int, high: int, *, step: int = 1, log: bool = False
    ) -> int:
        return self._fixed.suggest_int(name, low, high, step=step, log=log)

    def suggest_categorical(self, name: str, choices: Sequence[float]) -> float:
        return self._fixed.suggest_categorical(name, choices)

    def report(self, value: float, step: int) -> None:
        self.intermediate_values[step] = float(value)

    def should_prune(self) -> bool:
        import optuna

        if self._pruner is None or self._judge is None:
            return False
        current = optuna.trial.create_trial(
            state=optuna.trial.TrialState.RUNNING, intermediate_values=self.intermediate_values
        )
        current.number = self.number
        return self._pruner.prune(self._judge, current)


class Evaluated(NamedTuple):
    """What a worker sends back of a batch trial it ran."""

    number: int
    value: float
    user_attrs: dict[str, Any]
    steps: dict[int, float]  # the reported intermediate values, by step


def evaluate(
    search: Search,
    number: int,
    params: dict[str, Any],
    reference: FrozenTrial | None,
    earlier: FrozenTrial | None = None,
) -> Evaluated:
    """Run one trial of `search` in a worker, recalling the instances `earlier` ran at
    the same parameters."""
    pruner = make_pruner(search.study) if search.study.pruner != "none" else None
    trial = BatchTrial(number, params, pruner, reference)
    value = search.objective()(trial, earlier)
    return Evaluated(number, value, dict(trial.user_attrs), trial.intermediate_values)


def _batch_of(trial: FrozenTrial) -> int | None:
    return trial.user_attrs.get(BATCH)


def _claimable(trial: FrozenTrial, now_s: float, grace_s: float) -> bool:
    claim = trial.user_attrs.get(CLAIM)
    return claim is None or now_s - claim[1] > grace_s


def _trial_id(storage: optuna.storages.BaseStorage, optuna_study: optuna.Study, number: int) -> int:
    """The storage's id of the study's trial `number`."""
    study_id = storage.get_study_id_from_name(optuna_study.study_name)
    return storage.get_trial_id_from_study_id_trial_number(study_id, number)


def _named_trial(trials: Sequence[FrozenTrial], trial: FrozenTrial, key: str) -> FrozenTrial | None:
    """The trial whose number `trial`'s user attr `key` holds (of `trials`, by number), or None."""
    number = trial.user_attrs.get(key)
    return None if number is None else trials[number]


def _open_trials(optuna_study: optuna.Study) -> list[FrozenTrial]:
    """The RUNNING trials of the latest batch, by number."""
    running = optuna_study.get_trials(deepcopy=False, states=(state().RUNNING,))
    return sorted((t for t in running if _batch_of(t) is not None), key=lambda t: t.number)


def _reference(optuna_study: optuna.Study) -> FrozenTrial | None:
    """The best finished trial of the earlier batches (pruned ones included, as
    Optuna's pruner takes the study's best), or None."""
    done = finished(optuna_study.get_trials(deepcopy=False))
    return min(done, key=value_of) if done else None


def _new_batch(
    search: Search, optuna_study: optuna.Study, target: int, size: int
) -> list[FrozenTrial]:
    """Ask the next batch's trials (at most the target's remainder), in turn."""
    every = optuna_study.get_trials(deepcopy=False)
    batches = [b for b in map(_batch_of, every) if b is not None]
    batch = max(batches) + 1 if batches else 0
    count = min(size, target - len(finished(every)))
    optuna_study.sampler = make_sampler(search.study, batch_seed(search.study.sampler_seed, batch))
    objective = search.objective()
    reference = _reference(optuna_study)
    for _ in range(count):
        with warnings.catch_warnings():  # heartbeats are ours here (claims), not optimize's
            warnings.filterwarnings("ignore", "Heartbeat of storage", UserWarning)
            trial = optuna_study.ask()
        objective.suggest(trial)
        trial.set_user_attr(BATCH, batch)
        trial.set_user_attr(REFERENCE, None if reference is None else reference.number)
        repeated = repeat_of(every, trial.params)  # earlier batches only: all finished
        trial.set_user_attr(REPEATS, None if repeated is None else repeated.number)
    return _open_trials(optuna_study)


def _set_claims(
    storage: optuna.storages.BaseStorage,
    optuna_study: optuna.Study,
    trials: Collection[FrozenTrial],
    claim: list[Any] | None,
) -> None:
    for t in trials:
        storage.set_trial_user_attr(_trial_id(storage, optuna_study, t.number), CLAIM, claim)


def _release_claims(
    storage: optuna.storages.BaseStorage, optuna_study: optuna.Study, token: str
) -> None:
    """Release every claim `token` holds, read back from the storage: also those of
    trials claimed a moment before an interrupt, not yet submitted."""
    mine = [
        t for t in _open_trials(optuna_study) if (t.user_attrs.get(CLAIM) or [None])[0] == token
    ]
    _set_claims(storage, optuna_study, mine, None)


def _claim(
    optuna_study: optuna.Study,
    storage: optuna.storages.BaseStorage,
    lock: AbstractContextManager[object],
    search: Search,
    target: int,
    size: int,
    token: str,
    slots: int,
) -> tuple[list[FrozenTrial], int]:
    """Under the study's lock: claim up to `slots` free trials of the open batch,
    asking a new batch when none is open. (claimed trials, trials of the open
    batch running under another claim)."""
    grace_s = heartbeat_settings()[1]
    with lock:
        open_trials = _open_trials(optuna_study)
        if not open_trials and not stopped(search.study, optuna_study, target):
            open_trials = _new_batch(search, optuna_study, target, size)
        now_s = time.time()
        free = [t for t in open_trials if _claimable(t, now_s, grace_s)]
        mine = free[:slots]
        _set_claims(storage, optuna_study, mine, [token, now_s])
    return mine, len(open_trials) - len(free)


def stopped(study: Settings, optuna_study: optuna.Study, target: int) -> bool:
    """Whether the study has `target` finished trials or (`stop = "converged"`) has
    converged, judged from the finished trials alone."""
    if len(finished(optuna_study.get_trials(deepcopy=False))) >= target:
        return True
    from tuner.search.stopping import converged, minimum_trials  # imports optuna

    return study.stop == "converged" and converged(optuna_study, min_trials=minimum_trials(target))


def _telling_study(
    optuna_study: optuna.Study, storage: optuna.storages.BaseStorage
) -> optuna.Study:
    """`optuna_study` once more, to tell finished trials through: its sampler's
    `after_trial` does nothing. The batch samplers' hooks are for optimize loops:
    BruteForceSampler's stops the study on an exhausted grid (`Study.stop`, which
    raises outside one), and the target already counts the grid."""
    import optuna

    return optuna.load_study(
        study_name=optuna_study.study_name,
        storage=storage,
        sampler=optuna.samplers.RandomSampler(),  # never asked to sample
    )


def _save(
    telling: optuna.Study,
    storage: optuna.storages.BaseStorage,
    lock: AbstractContextManager[object],
    evaluated: Evaluated,
) -> None:
    """Write a finished trial back. Under the lock, so that no process claims it
    between its claim's release and its end; a trial that another process
    finished meanwhile (its claim had lapsed) is left as it is: it has the same values."""
    import optuna

    trial_id = _trial_id(storage, telling, evaluated.number)
    try:
        for step, step_value in sorted(evaluated.steps.items()):
            storage.set_trial_intermediate_value(trial_id, step, step_value)
        for key, attr in evaluated.user_attrs.items():
            storage.set_trial_user_attr(trial_id, key, attr)
        with lock:
            if storage.get_trial(trial_id).state.is_finished():
                return
            storage.set_trial_user_attr(trial_id, CLAIM, None)
            telling.tell(evaluated.number, evaluated.value)
    except optuna.exceptions.UpdateFinishedTrialError:
        pass


def run_batches(
    search: Search,
    optuna_study: optuna.Study,
    storage: optuna.storages.BaseStorage,
    lock: AbstractContextManager[object],
    start_pool: Callable[[int], concurrent.futures.Executor],
    target: int,
    size: int,
    jobs: int,
    progress: Progress,
    poll_s: float,
) -> None:
    """Claim, evaluate and save batch trials, `jobs` at a time in processes from
    `start_pool(jobs)`, until the study (opened on `storage`) has `target` finished trials."""
    token = uuid.uuid4().hex
    renew_s = heartbeat_settings()[0]
    telling = _telling_study(optuna_study, storage)
    broken = 0
    while True:
        pool = start_pool(jobs)
        running: dict[concurrent.futures.Future[Evaluated], FrozenTrial] = {}
        last_renewal = time.monotonic()
        try:
            while True:
                elsewhere = 0
                if len(running) < jobs:
                    mine, elsewhere = _claim(
                        optuna_study,
                        storage,
                        lock,
                        search,
                        target,
                        size,
                        token,
                        jobs - len(running),
                    )
                    trials = optuna_study.get_trials(deepcopy=False)
                    for t in mine:
                        reference = _named_trial(trials, t, REFERENCE)
                        earlier = _named_trial(trials, t, REPEATS)
                        future = pool.submit(
                            evaluate, search, t.number, dict(t.params), reference, earlier
                        )
                        running[future] = t
                if not running:
                    if elsewhere:  # the batch's last trials run in another process
                        progress.update(snapshot(optuna_study))
                        time.sleep(poll_s)
                        continue
                    pool.shutdown()
                    return
                done, _ = concurrent.futures.wait(
                    running, timeout=poll_s, return_when="FIRST_COMPLETED"
                )
                for future in done:
                    running.pop(future)
                    _save(telling, storage, lock, future.result())
                    broken = 0
                if time.monotonic() - last_renewal >= renew_s:
                    _set_claims(storage, optuna_study, running.values(), [token, time.time()])
                    last_renewal = time.monotonic()
                progress.update(snapshot(optuna_study))
        except concurrent.futures.process.BrokenProcessPool:
            broken += 1
            terminate_workers(pool)
            _release_claims(storage, optuna_study, token)
            if broken > BROKEN_POOLS:
                raise
            progress.note("a worker was killed; its trial runs again")
        except BaseException:
            terminate_workers(pool)
            try:
                _release_claims(storage, optuna_study, token)
            except Exception:  # noqa: BLE001 - the storage itself may be what failed
                pass
            raise
