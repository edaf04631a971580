"""`tuner` in subprocesses, as a terminal runs it: every call with a timeout,
waiting on a state with a deadline (never on speed), Ctrl-C sent to the whole
process group, and the processes a command leaves behind."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

TUNER = [sys.executable, "-m", "tuner.cli"]
TIMEOUT_S = 600  # a subprocess that runs longer than this has hung


def run_tuner(*args, timeout: float = TIMEOUT_S, **kwargs) -> subprocess.CompletedProcess:
    """`tuner ARGS` to its end, output captured as text."""
    return subprocess.run(
        [*TUNER, *map(str, args)], capture_output=True, text=True, timeout=timeout, **kwargs
    )


def start_tuner(*args, **kwargs) -> subprocess.Popen:
    """`tuner ARGS` in a session of its own, as a terminal starts a command: Ctrl-C
    (`interrupt`) reaches it and every process it starts, and nothing else."""
    kwargs = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, **kwargs}
    return subprocess.Popen([*TUNER, *map(str, args)], text=True, start_new_session=True, **kwargs)


@contextlib.contextmanager
def killed_at_exit(process: subprocess.Popen, timeout: float = TIMEOUT_S):
    """Kill `process` (and its process group, when it leads one) when the block ends,
    or once it has run `timeout` s, so that reading its pipes cannot hang the test."""
    timer = threading.Timer(timeout, _kill, (process,))
    timer.start()
    try:
        yield process
    finally:
        timer.cancel()
        _kill(process)
        process.wait(timeout=60)


def _kill(process: subprocess.Popen) -> None:
    with contextlib.suppress(ProcessLookupError):
        if os.getpgid(process.pid) == process.pid:
            os.killpg(process.pid, signal.SIGKILL)
        else:
            process.kill()


def wait_while_running(
    process: subprocess.Popen, predicate: Callable, what: str, timeout: float = 180.0
):
    """`wait_for(predicate)` while `process` runs; AssertionError with its stderr
    when it ends first. A predicate reading /proc may find the process gone."""

    def ready():
        if process.poll() is not None:
            err = process.stderr.read() if process.stderr else ""
            raise AssertionError(f"exit status {process.returncode} before {what}: {err[-3000:]}")
        try:
            return predicate()
        except FileNotFoundError:
            return False

    return wait_for(ready, timeout, what)


def interrupt(process: subprocess.Popen, timeout: float = 120) -> tuple[int, str, str]:
    """Ctrl-C as a terminal sends it, SIGINT to the process group; then its exit
    status, stdout and stderr."""
    os.killpg(process.pid, signal.SIGINT)
    out, err = process.communicate(timeout=timeout)
    return process.returncode, out or "", err or ""


def wait_for(predicate: Callable, timeout: float = 180.0, what: str = "condition"):
    """Poll `predicate` until it returns something true (returned) or the deadline
    passes (AssertionError naming `what`). Generous: a poll and the tuner can wait
    on each other's SQLite lock."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")


def alive_in_session(session: int) -> list[str]:
    """'pid cmdline' of every process of `session` that has not exited (a zombie,
    dead but not yet reaped, does not count)."""
    alive = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            cmdline = (entry / "cmdline").read_bytes()
        except (FileNotFoundError, ProcessLookupError):
            continue
        state, _, _, sid = stat[stat.rindex(")") + 2 :].split()[:4]
        if int(sid) == session and state not in "ZX":
            command = cmdline.replace(b"\0", b" ").decode(errors="replace")
            alive.append(f"{entry.name} {command[:200]}")
    return alive


def ignores_ctrl_c(pid: int) -> bool:
    """Whether process `pid` ignores SIGINT now (its SigIgn mask in /proc)."""
    status = Path(f"/proc/{pid}/status").read_text()
    ignored = next(line for line in status.splitlines() if line.startswith("SigIgn:"))
    return bool(int(ignored.split()[1], 16) & (1 << (signal.SIGINT - 1)))


def worker_pids(parent: int) -> list[int]:
    """The parent's multiprocessing workers (not its resource tracker)."""
    children = [
        pid
        for task in Path(f"/proc/{parent}/task").iterdir()  # any thread's children
        for pid in (task / "children").read_text().split()
    ]
    pids = []
    for pid in children:
        try:
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
        except FileNotFoundError:
            continue
        if b"spawn_main" in cmdline:
            pids.append(int(pid))
    return pids
