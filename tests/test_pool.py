"""tuner.search.pool: a process pool's workers ended at once, through the executor's
private `_processes` (no public API before Python 3.14): this fails when that changes."""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import time
from pathlib import Path

import pytest

from tuner.search.pool import terminate_workers

SLEEP_S = 120.0  # far longer than the test: a worker still alive was not ended


def _sleep(seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def _exited(pid: int) -> bool:
    """Whether process `pid` has ended: gone, or a zombie not yet reaped."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return True
    return stat[stat.rindex(")") + 2] in "ZX"


def test_terminate_workers_ends_a_running_call_at_once():
    pool = concurrent.futures.ProcessPoolExecutor(
        1, mp_context=multiprocessing.get_context("spawn")
    )
    running = pool.submit(_sleep, SLEEP_S)
    deadline = time.monotonic() + 60
    while not running.running() and time.monotonic() < deadline:
        time.sleep(0.05)
    workers = list(pool._processes.values())  # what terminate_workers reads
    assert running.running() and [w.is_alive() for w in workers] == [True]
    started = time.monotonic()
    terminate_workers(pool)
    assert time.monotonic() - started < 10
    # by its pid: `is_alive` can say True of a worker the pool's own thread has just
    # reaped (both wait for it; the loser's waitpid fails, read as "still running")
    assert _exited(workers[0].pid)


def test_terminate_workers_shuts_down_a_pool_without_processes():
    pool = concurrent.futures.ThreadPoolExecutor(1)
    assert pool.submit(_sleep, 0.0).result() == 0.0
    terminate_workers(pool)
    with pytest.raises(RuntimeError, match="after shutdown"):
        pool.submit(_sleep, 0.0)
