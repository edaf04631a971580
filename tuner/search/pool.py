"""Ending a process pool's workers at once: the one place tuner uses a private name.

`concurrent.futures.ProcessPoolExecutor.shutdown` cancels the calls that have not
started but lets the running ones finish: a batch trial's simulations after
Ctrl-C, or beside a killed worker, would run on for minutes. Before Python 3.14
(`ProcessPoolExecutor.terminate_workers`) no public API ends them, so this reads
the executor's private `_processes` (pid -> `multiprocessing.Process`, the pool's
live workers; None once it is shut down). tests/test_pool.py fails when that
name changes; tests/test_private_names.py fails on a private name anywhere else
in tuner.
"""

from __future__ import annotations

import concurrent.futures

JOIN_S = 5  # how long to wait for each terminated worker to exit


def terminate_workers(pool: concurrent.futures.Executor) -> None:
    """Cancel what has not started and, in a process pool, end the workers now."""
    workers = []
    if isinstance(pool, concurrent.futures.ProcessPoolExecutor):
        workers = list((pool._processes or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for worker in workers:
        if worker.is_alive():
            worker.terminate()
    for worker in workers:
        worker.join(JOIN_S)
