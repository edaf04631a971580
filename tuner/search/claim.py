"""Claiming trials when many workers share a study: the study lock, and the
trials of dead workers failed so that their parameters are retried.

Every worker holds its study's lock while it fails dead trials, counts the
claimed ones (COMPLETE or RUNNING) and asks for and samples the next, so a
study meets its trial target exactly, and so does every other look-then-write
step (enqueuing the paper's optimum, retrying interrupted trials). On SQLite
the lock is a `multiprocessing.Lock` shared by the workers of one `tuner tune`
(SQLite serves one machine); on PostgreSQL it is a `StudyLock`, an advisory
lock held by the server for every process on every machine and dropped by it
when its holder dies.

A worker killed after Optuna's `ask()` but before its first heartbeat leaves a
RUNNING trial with no heartbeat, which Optuna never judges stale: `fail_dead`
fails those too, once older than a grace period and an interval.
"""

from __future__ import annotations

import contextlib
import copy
import datetime
from typing import TYPE_CHECKING

from tuner.search.postgres import StudyLock, is_postgres
from tuner.search.storage import heartbeat_settings

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import multiprocessing.context
    from multiprocessing.synchronize import Lock

    import optuna


def workers_lock(
    url: str, study_name: str, context: multiprocessing.context.BaseContext
) -> Lock | StudyLock:
    """The lock that the workers of one round share: a StudyLock on PostgreSQL, else a
    new Lock of the multiprocessing `context` that starts them (one killed while
    holding it leaves it taken: the next round gets another)."""
    return StudyLock(url, study_name) if is_postgres(url) else context.Lock()


def parent_lock(url: str, study_name: str) -> contextlib.AbstractContextManager[object]:
    """The lock that the process starting the workers takes while none of them runs:
    a StudyLock on PostgreSQL; on SQLite none, as no other process shares the study."""
    return StudyLock(url, study_name) if is_postgres(url) else contextlib.nullcontext()


def fail_dead(optuna_study: optuna.Study, storage: optuna.storages.RDBStorage) -> None:
    """Fail the trials of dead workers of `optuna_study` (opened on `storage`) and retry
    their parameters, as the storage's stale-trial callback does: a lapsed heartbeat
    (Optuna's check), and RUNNING trials that never wrote one, started more than a
    grace period and an interval ago. Call it holding the study's lock, so no worker
    counts between a failure and its retry. The second check reads the starting
    worker's clock: clocks that disagree by more than that can fail a live trial in
    the milliseconds before its first heartbeat, and its parameters are then retried."""
    import optuna
    import sqlalchemy

    optuna.storages.fail_stale_trials(optuna_study)
    interval, grace = heartbeat_settings()
    cutoff = datetime.datetime.now() - datetime.timedelta(seconds=grace + interval)
    query = sqlalchemy.text(
        "SELECT t.trial_id, t.datetime_start FROM trials t LEFT JOIN trial_heartbeats h "
        "ON h.trial_id = t.trial_id WHERE t.study_id = :study AND t.state = 'RUNNING' "
        "AND h.trial_id IS NULL"
    ).columns(trial_id=sqlalchemy.Integer, datetime_start=sqlalchemy.DateTime)
    study_id = storage.get_study_id_from_name(optuna_study.study_name)
    with storage.engine.connect() as connection:
        rows = connection.execute(query, {"study": study_id}).all()
    failed = []
    for trial_id, started in rows:
        if started is None or started >= cutoff:
            continue
        try:
            if storage.set_trial_state_values(trial_id, optuna.trial.TrialState.FAIL):
                failed.append(trial_id)
        except optuna.exceptions.UpdateFinishedTrialError:
            pass  # it finished, or another process failed it, meanwhile
    retry = optuna.storages.RetryHeartbeatStaleTrialCallback()  # open_storage's callback
    for trial_id in failed:
        retry(optuna_study, copy.deepcopy(storage.get_trial(trial_id)))
