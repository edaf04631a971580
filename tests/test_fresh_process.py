"""A call in a fresh process: another process each time, its result or its error here."""

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.processes import wait_for
from tuner.errors import WorkerError
from tuner.simulation import fresh_process


def test_each_call_runs_in_a_new_child_and_returns_its_result():
    first, second = fresh_process.call(os.getpid), fresh_process.call(os.getpid)
    assert os.getpid() not in (first, second) and first != second
    assert fresh_process.call(sum, (1, 2)) == 3


def test_an_error_in_the_child_is_raised_here_and_the_server_serves_on():
    with pytest.raises(ValueError, match="invalid literal"):
        fresh_process.call(int, "x")
    with pytest.raises(WorkerError, match="a simulation process ended with status 3"):
        fresh_process.call(os._exit, 3)
    assert fresh_process.call(max, 2, 5) == 5


def test_a_server_whose_caller_was_killed_mid_call_ends_without_a_traceback():
    # the caller dies during a call; the child's result then has no reader, the child
    # ends with status 1, and the server, with no one to tell, ends quietly (it printed
    # a BrokenPipeError traceback when `kill` stopped a tuning)
    caller = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import time; from tuner.simulation import fresh_process as f\n"
            "print(f._server('time').process.pid, flush=True); f.call(time.sleep, 1)",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    server = int(caller.stdout.readline())
    time.sleep(0.3)  # the call made
    caller.kill()
    err = caller.stderr.read()  # to its end: when the server, which shares it, ends
    caller.wait()
    wait_for(lambda: not _running(server), timeout=10, what="the server to end")
    assert err == "", err


def _running(pid: int) -> bool:
    """Whether process `pid` runs (a zombie, ended but not reaped, does not)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False
