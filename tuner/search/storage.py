"""Optuna storages: every study of `tuner tune` and `tuner calibrate` is opened here.

`open_storage` opens an RDB storage by URL with heartbeats: a RUNNING trial
whose worker has not written one for a grace period is failed and its
parameters retried (RetryHeartbeatStaleTrialCallback). SQLite files (the
default) serve the workers of one machine; a PostgreSQL database
(`postgresql://user:password@host/db`, the `[cluster]` extra's psycopg driver)
serves processes on any number of machines, their claiming coordinated by
`tuner.search.claim`. Opening one fails on one line that says why and never shows the
password (`shown_url`).
"""

from __future__ import annotations

import contextlib
import os
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tuner.errors import InputError
from tuner.paths import shown_url
from tuner.search.postgres import (
    CONNECT_TIMEOUT_S,
    POSTGRES_CONNECT_ARGS,
    TABLES,
    StudyLock,
    is_postgres,
)

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

# Heartbeats: a RUNNING trial whose worker has not written one for GRACE seconds
# is failed and retried. TUNER_HEARTBEAT_S overrides the interval (tests use 1-2).
HEARTBEAT_INTERVAL_S = 10
GRACE_FACTOR = 3
SQLITE_TIMEOUT_S = 60
# Why a PostgreSQL connection failed, told apart by libpq's text (there is no SQLSTATE
# before the server answers): (words in the message, what to tell the user).
_POSTGRES_REASONS = (
    ("password authentication failed", "wrong user name or password"),
    ("does not exist", None),  # 'database "x" does not exist', 'role "x" does not exist'
    ("Connection refused", "no server is listening there (is PostgreSQL running?)"),
    ("No such file or directory", "no server socket there (is PostgreSQL running?)"),
    ("timeout expired", f"no answer within {CONNECT_TIMEOUT_S} s (host down or firewalled?)"),
    ("translate host name", "unknown host name"),
    ("failed to resolve host", "unknown host name"),
)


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


def _postgres_reason(error: BaseException) -> str:
    text = str(getattr(error, "orig", None) or error).strip()
    for line in text.splitlines():  # libpq: '... failed: FATAL:  database "x" does not exist'
        for words, reason in _POSTGRES_REASONS:
            if words in line:
                return reason or line.split("FATAL:")[-1].strip()
    return text.splitlines()[0] if text else type(error).__name__


def _sqlite_path(url: str) -> Path | None:
    if not url.startswith("sqlite:///"):
        return None
    rest = url[len("sqlite:///") :].split("?")[0]
    if rest in ("", ":memory:"):
        return None
    return Path(rest)


def open_storage(url: str, must_exist: bool = False) -> optuna.storages.RDBStorage:
    """An RDB storage with heartbeats that retry dead trials; InputError naming the
    reason when it cannot be opened."""
    import optuna
    import sqlalchemy.exc

    _quiet()
    path = _sqlite_path(url)
    tables_lock: contextlib.AbstractContextManager[object] = contextlib.nullcontext()
    engine_kwargs: dict[str, Any]
    if path is not None:
        if must_exist and not path.exists():
            raise InputError(f"--storage: {path} does not exist: run `tuner tune <file>` first")
        if not path.parent.is_dir():
            raise InputError(
                f"--storage: cannot create {path}: directory {path.parent} does not exist"
            )
        engine_kwargs = {"connect_args": {"timeout": SQLITE_TIMEOUT_S}}
    elif is_postgres(url):
        engine_kwargs = {"pool_pre_ping": True, "connect_args": POSTGRES_CONNECT_ARGS}
        # Processes creating Optuna's tables in an empty database at once collide
        # (UniqueViolation in PostgreSQL's catalogue): one at a time.
        tables_lock = StudyLock(url, TABLES)
    else:
        engine_kwargs = {"pool_pre_ping": True}
    interval, grace = heartbeat_settings()
    try:
        with tables_lock:
            return optuna.storages.RDBStorage(
                url,
                engine_kwargs=engine_kwargs,
                heartbeat_interval=interval,
                grace_period=grace,
                heartbeat_stale_trial_callback=optuna.storages.RetryHeartbeatStaleTrialCallback(),
            )
    except (sqlalchemy.exc.SQLAlchemyError, ImportError, ValueError, OSError) as error:
        reason = _reason(url, error)
        raise InputError(f"--storage: cannot open {shown_url(url)}: {reason}") from None


def _reason(url: str, error: BaseException) -> str:
    if isinstance(error, ImportError):
        return (
            f"its database driver is missing ({error}); `pip install -e '.[cluster]'` "
            "installs psycopg, the driver of postgresql:// URLs"
        )
    if is_postgres(url):
        return _postgres_reason(error)
    reason = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
    return f"{reason}; give a writable sqlite:///path.db or another Optuna storage URL"
