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
import hashlib
from typing import TYPE_CHECKING

from tuner.storage import POSTGRES_CONNECT_ARGS, heartbeat_settings, is_postgres

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

TABLES = "<tables>"  # the lock taken to create Optuna's tables (no study has this name)


def lock_key(name: str) -> int:
    """A signed 64-bit key per lock name (advisory locks are keyed by a bigint)."""
    digest = hashlib.sha256(f"tuner-study:{name}".encode()).digest()
    return int.from_bytes(digest[:8], "big", signed=True)


class StudyLock:
    """A PostgreSQL advisory lock with a `multiprocessing.Lock`'s `acquire(timeout)`
    and `release()`. Held by a connection of its own, opened by `acquire` and
    closed by `release`, so it pickles as its URL and key, for worker processes."""

    def __init__(self, url: str, name: str):
        self.url = url
        self.key = lock_key(name)
        self._connection = None

    def __getstate__(self) -> dict:
        return {"url": self.url, "key": self.key, "_connection": None}

    def acquire(self, timeout: float | None = None) -> bool:
        """Wait for the lock, at most `timeout` s (None: for ever); False when that ran out."""
        import sqlalchemy

        engine = sqlalchemy.create_engine(self.url, poolclass=sqlalchemy.pool.NullPool,
                                          connect_args=POSTGRES_CONNECT_ARGS,
                                          isolation_level="AUTOCOMMIT")  # fmt: skip
        connection = engine.connect()
        wait_ms = 0 if timeout is None else max(1, int(timeout * 1000))  # 0: for ever
        try:
            connection.execute(sqlalchemy.text(f"SET lock_timeout = {wait_ms}"))
            connection.execute(sqlalchemy.text("SELECT pg_advisory_lock(:key)"), {"key": self.key})
        except sqlalchemy.exc.OperationalError as error:
            connection.close()
            if getattr(error.orig, "sqlstate", None) == "55P03":  # lock_not_available
                return False
            raise
        self._connection = connection
        return True

    def release(self) -> None:
        """Release the lock (by ending its session)."""
        if self._connection is not None:
            self._connection.close()
            self._connection = None

    def __enter__(self) -> StudyLock:
        self.acquire()
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def workers_lock(url: str, study_name: str, context):
    """The lock that the workers of one round share: a StudyLock on PostgreSQL, else a
    new Lock of the multiprocessing `context` that starts them (one killed while
    holding it leaves it taken: the next round gets another)."""
    return StudyLock(url, study_name) if is_postgres(url) else context.Lock()


def parent_lock(url: str, study_name: str):
    """The lock that the process starting the workers takes while none of them runs:
    a StudyLock on PostgreSQL; on SQLite none, as no other process shares the study."""
    return StudyLock(url, study_name) if is_postgres(url) else contextlib.nullcontext()


def fail_dead(optuna_study: optuna.Study) -> None:
    """Fail the trials of dead workers, and retry their parameters (the storage's
    stale-trial callback): a lapsed heartbeat (Optuna's check), and RUNNING trials
    that never wrote one, started more than a grace period and an interval ago.
    Call it holding the study's lock, so no worker counts between a failure and
    its retry. The second check reads the starting worker's clock: clocks that
    disagree by more than that can fail a live trial in the milliseconds before
    its first heartbeat, and its parameters are then retried."""
    import optuna
    import sqlalchemy

    optuna.storages.fail_stale_trials(optuna_study)
    storage = optuna_study._storage  # Optuna's cache in front of the RDB storage
    interval, grace = heartbeat_settings()
    cutoff = datetime.datetime.now() - datetime.timedelta(seconds=grace + interval)
    query = sqlalchemy.text(
        "SELECT t.trial_id, t.datetime_start FROM trials t LEFT JOIN trial_heartbeats h "
        "ON h.trial_id = t.trial_id WHERE t.study_id = :study AND t.state = 'RUNNING' "
        "AND h.trial_id IS NULL"
    ).columns(trial_id=sqlalchemy.Integer, datetime_start=sqlalchemy.DateTime)
    with storage._backend.engine.connect() as connection:
        rows = connection.execute(query, {"study": optuna_study._study_id}).all()
    failed = []
    for trial_id, started in rows:
        if started is None or started >= cutoff:
            continue
        try:
            if storage.set_trial_state_values(trial_id, optuna.trial.TrialState.FAIL):
                failed.append(trial_id)
        except optuna.exceptions.UpdateFinishedTrialError:
            pass  # it finished, or another process failed it, meanwhile
    retry = storage.get_heartbeat_stale_trial_callback()
    for trial_id in failed:
        retry(optuna_study, copy.deepcopy(storage.get_trial(trial_id)))
