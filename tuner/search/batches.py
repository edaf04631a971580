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
  (Optuna's `WilcoxonPruner` rule, with that trial frozen as the reference),
  never against a result that another worker happened to finish first;
- a trial is evaluated by whichever process claims it, away from Optuna (a
  `BatchTrial` in a worker process), and its values, user attrs and pruning
  steps are written back when it finishes. A trial whose claimant stopped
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
from types import SimpleNamespace
from typing import TYPE_CHECKING

import numpy as np

from tuner.search.samplers import make_pruner, make_sampler
from tuner.search.storage import heartbeat_settings
from tuner.search.trials import finished, repeat_of, snapshot, state

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

BATCH = "batch"  # user attr: the batch a trial belongs to
CLAIM = "claim"  # user attr: [claimant token, unix time of its last renewal]
REFERENCE = "pruning_reference"  # user attr: the trial a batch trial is pruned against
REPEATS = "repeats"  # user attr: an earlier batch's trial at the same parameters, recalled


def batch_seed(sampler_seed: int, batch: int) -> int:
    """The sampler's seed for one batch: a function of the file's seed and the batch only."""
    return int(np.random.SeedSequence([sampler_seed, batch]).generate_state(1)[0])


class BatchTrial:
    """A trial run in a worker process for a batch: `optuna.trial.FixedTrial`'s
    fixed parameters and user attrs, its reported steps kept, and pruning judged
    by `pruner` against a frozen reference trial (None: no pruning)."""

    def __init__(self, number: int, params: dict, pruner, reference):
        import optuna

        self._fixed = optuna.trial.FixedTrial(params, number)
        self.number = number
        self.intermediate_values: dict[int, float] = {}
        self._pruner, self._reference = pruner, reference

    def __getattr__(self, name: str):  # suggest_*, params, user_attrs, set_user_attr
        return getattr(self._fixed, name)

    def report(self, value: float, step: int) -> None:
        self.intermediate_values[step] = float(value)

    def should_prune(self) -> bool:
        import optuna

        if self._pruner is None or self._reference is None:
            return False
        study = SimpleNamespace(
            best_trial=self._reference, direction=optuna.study.StudyDirection.MINIMIZE
        )
        return self._pruner.prune(study, self)


def evaluate(search, number: int, params: dict, reference, earlier=None) -> tuple:
    """Run one trial of `search` (a `tuner.search.engine.Search`) in a worker, recalling
    the instances `earlier` ran at the same parameters: (number, value, user attrs, steps)."""
    pruner = make_pruner(search.study) if search.study.pruner != "none" else None
    trial = BatchTrial(number, params, pruner, reference)
    value = search.objective()(trial, earlier)
    return number, value, dict(trial.user_attrs), trial.intermediate_values


def _batch_of(trial) -> int | None:
    return trial.user_attrs.get(BATCH)


def _claimable(trial, now_s: float, grace_s: float) -> bool:
    claim = trial.user_attrs.get(CLAIM)
    return claim is None or now_s - claim[1] > grace_s


def _open_trials(optuna_study: optuna.Study) -> list:
    """The RUNNING trials of the latest batch, by number."""
    running = optuna_study.get_trials(deepcopy=False, states=(state().RUNNING,))
    return sorted((t for t in running if _batch_of(t) is not None), key=lambda t: t.number)


def _reference(optuna_study: optuna.Study):
    """The best finished trial of the earlier batches (pruned ones included, as
    Optuna's pruner takes the study's best), or None."""
    done = finished(optuna_study.get_trials(deepcopy=False))
    return min(done, key=lambda t: t.value) if done else None


def _new_batch(search, optuna_study: optuna.Study, target: int, size: int) -> list:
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


def _claim(optuna_study, lock, search, target, size, token, slots) -> tuple[list, int]:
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
        for t in mine:
            optuna_study._storage.set_trial_user_attr(t._trial_id, CLAIM, [token, now_s])
    return mine, len(open_trials) - len(free)


def stopped(study, optuna_study, target: int) -> bool:
    """Whether the study has `target` finished trials or (`stop = "converged"`) has
    converged, judged from the finished trials alone."""
    if len(finished(optuna_study.get_trials(deepcopy=False))) >= target:
        return True
    from tuner.search.stopping import converged, minimum_trials  # imports optuna

    return study.stop == "converged" and converged(optuna_study, min_trials=minimum_trials(target))


def _set_claims(optuna_study, trials, claim) -> None:
    for t in trials:
        optuna_study._storage.set_trial_user_attr(t._trial_id, CLAIM, claim)


def _save(optuna_study, lock, trial, value, user_attrs, steps) -> None:
    """Write a finished trial back. Under the lock, so that no process claims it
    between its claim's release and its end; a trial that another process
    finished meanwhile (its claim had lapsed) is left as it is: it has the same values."""
    import optuna

    storage = optuna_study._storage
    try:
        for step, step_value in sorted(steps.items()):
            storage.set_trial_intermediate_value(trial._trial_id, step, step_value)
        for key, attr in user_attrs.items():
            storage.set_trial_user_attr(trial._trial_id, key, attr)
        with lock:
            if storage.get_trial(trial._trial_id).state.is_finished():
                return
            storage.set_trial_user_attr(trial._trial_id, CLAIM, None)
            # Straight to the storage, not `tell`: the sampler's after-trial hook is for
            # optimize loops (BruteForceSampler stops one on an exhausted grid, which the
            # target already counts).
            storage.set_trial_state_values(
                trial._trial_id, optuna.trial.TrialState.COMPLETE, [float(value)]
            )
    except optuna.exceptions.UpdateFinishedTrialError:
        pass


def _stop(pool) -> None:
    """Cancel what has not started and end the workers now (their trials are
    released and run again)."""
    processes = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(5)


def run_batches(
    search,
    optuna_study,
    lock,
    start_pool,
    target: int,
    size: int,
    jobs: int,
    progress,
    poll_s: float,
) -> None:
    """Claim, evaluate and save batch trials, `jobs` at a time in processes from
    `start_pool(jobs)`, until the study has `target` finished trials."""
    token = uuid.uuid4().hex
    renew_s = heartbeat_settings()[0]
    broken = 0
    while True:
        pool, running = start_pool(jobs), {}
        last_renewal = time.monotonic()
        try:
            while True:
                elsewhere = 0
                if len(running) < jobs:
                    mine, elsewhere = _claim(
                        optuna_study, lock, search, target, size, token, jobs - len(running)
                    )
                    frozen = {
                        n: optuna_study.trials[n]
                        for t in mine
                        for key in (REFERENCE, REPEATS)
                        if (n := t.user_attrs.get(key)) is not None
                    }
                    for t in mine:
                        reference = frozen.get(t.user_attrs.get(REFERENCE))
                        earlier = frozen.get(t.user_attrs.get(REPEATS))
                        running[
                            pool.submit(
                                evaluate, search, t.number, dict(t.params), reference, earlier
                            )
                        ] = t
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
                    trial = running.pop(future)
                    _save(optuna_study, lock, trial, *future.result()[1:])
                    broken = 0
                if time.monotonic() - last_renewal >= renew_s:
                    _set_claims(optuna_study, running.values(), [token, time.time()])
                    last_renewal = time.monotonic()
                progress.update(snapshot(optuna_study))
        except concurrent.futures.process.BrokenProcessPool:
            broken += 1
            _stop(pool)
            _set_claims(optuna_study, running.values(), None)
            if broken > 3:
                raise
            progress.note("a worker was killed; its trial runs again")
        except BaseException:
            _stop(pool)
            try:
                _set_claims(optuna_study, running.values(), None)
            except Exception:  # noqa: BLE001 - the storage itself may be what failed
                pass
            raise
