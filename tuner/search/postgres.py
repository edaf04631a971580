"""PostgreSQL, the storage that serves many machines: its connection settings,
and `StudyLock`, an advisory lock held by the server for every process on every
machine and dropped by it when its holder dies."""

from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # imported lazily
    import sqlalchemy

CONNECT_TIMEOUT_S = 10  # libpq waits for ever on a host that drops packets
# libpq parameters. Keepalives on both ends: a connection to a machine that vanished
# (and the study lock it held, `tuner.search.claim`) is dropped within about a minute.
_KEEPALIVES = {"idle": 30, "interval": 10, "count": 3}  # s, s, unanswered probes
POSTGRES_CONNECT_ARGS = {
    "connect_timeout": CONNECT_TIMEOUT_S,
    "keepalives": 1,
    **{f"keepalives_{k}": v for k, v in _KEEPALIVES.items()},
    "options": " ".join(f"-c tcp_keepalives_{k}={v}" for k, v in _KEEPALIVES.items()),
}
TABLES = "<tables>"  # the lock taken to create Optuna's tables (no study has this name)


def is_postgres(url: str) -> bool:
    return url.startswith("postgresql")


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
        self._connection: sqlalchemy.Connection | None = None

    def __getstate__(self) -> dict:
        return {"url": self.url, "key": self.key, "_connection": None}

    def acquire(self, timeout: float | None = None) -> bool:
        """Wait for the lock, at most `timeout` s (None: for ever); False when that ran out."""
        import sqlalchemy

        engine = sqlalchemy.create_engine(
            self.url,
            poolclass=sqlalchemy.pool.NullPool,
            connect_args=POSTGRES_CONNECT_ARGS,
            isolation_level="AUTOCOMMIT",
        )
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

    def __exit__(self, *exc: object) -> None:
        self.release()
