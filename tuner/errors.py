"""The exception types that the command line turns into a one-line message,
how pool workers leave Ctrl-C to the parent, how the parent never loses one,
and how SIGTERM stops a command as Ctrl-C does."""

from __future__ import annotations

import _thread
import contextlib
import multiprocessing
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator


class InputError(ValueError):
    """Bad user input: a malformed file, an out-of-range value, a missing study.

    The message names the field and the fix; `tuner` prints it on one line and
    exits with status 2.
    """


class WorkerError(RuntimeError):
    """A worker process ended with an error (its traceback went to stderr);
    `tuner` prints one line and exits with status 1."""


@contextlib.contextmanager
def workers_ignore_ctrl_c() -> Iterator[None]:
    """Start a pool's worker processes in this block: they ignore Ctrl-C from birth.
    Ctrl-C reaches the whole process group, and only the parent should handle it
    (it stops the pool and reports one line; finished work is already saved); a
    worker that got it while starting printed a traceback. An ignored signal stays
    ignored through fork and exec, and Python then leaves it so: this process
    ignores Ctrl-C for the block (the pool starting, milliseconds) and handles it
    again after. Outside the main thread, where signals cannot be set, it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def sigterm_as_ctrl_c() -> Iterator[None]:
    """In the block, SIGTERM (`kill`, a batch scheduler's time limit, a container
    stopping) stops this process as Ctrl-C does: finished work saved, one line, exit
    130. By default it ended the process at once and its workers printed tracebacks.
    Outside the main thread it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_keyboard_interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _raise_keyboard_interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def ignore_ctrl_c_in_worker() -> None:
    """Call at the start of a pool task: in a worker process, ignore Ctrl-C, for a
    worker the pool started outside `workers_ignore_ctrl_c` (one replacing a dead
    worker). A task run in the main process (one job) leaves Ctrl-C alone, and so
    does one in a thread (a Dask worker's: the worker handles its signals)."""
    in_worker = multiprocessing.current_process().name != "MainProcess"
    if in_worker and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


# loky's resource tracker, a process of its own, warns of "leaked semlock objects" when
# a Ctrl-C stops a pool mid-task; it removes them itself, so the warning is only noise
# after the one line a Ctrl-C prints. A filter reaches that process by the environment.
POOL_TRACKER_WARNINGS = "ignore:resource_tracker:UserWarning"


def quiet_pool_tracker() -> None:
    """Keep loky's resource tracker (started later, with this environment) from warning
    of what it cleans up; call before any pool starts."""
    current = os.environ.get("PYTHONWARNINGS", "")
    if POOL_TRACKER_WARNINGS not in current.split(","):
        os.environ["PYTHONWARNINGS"] = ",".join(filter(None, [current, POOL_TRACKER_WARNINGS]))


def deliver_swallowed_interrupts() -> None:
    """A Ctrl-C whose KeyboardInterrupt is raised inside a finalizer (a weakref
    callback of SQLAlchemy's, a `__del__`) is swallowed there: Python prints
    "Exception ignored in ..." and carries on, so the command went on running. Raise
    it again in the main thread 10 ms later instead, without that message. Call
    once per process, as the command line starts."""
    if isinstance(sys.unraisablehook, _InterruptDeliveringHook):
        return
    sys.unraisablehook = _InterruptDeliveringHook(sys.unraisablehook)


class _InterruptDeliveringHook:
    """A `sys.unraisablehook` that raises a swallowed KeyboardInterrupt again in the
    main thread and hands anything else to the hook it replaced."""

    def __init__(self, default: Callable[[sys.UnraisableHookArgs], object]) -> None:
        self.default = default

    def __call__(self, unraisable: sys.UnraisableHookArgs) -> None:
        if isinstance(unraisable.exc_value, KeyboardInterrupt):
            threading.Timer(0.01, _thread.interrupt_main).start()
        else:
            self.default(unraisable)
