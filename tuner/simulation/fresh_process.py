"""Run one simulation in a process of its own, for sites whose SUMO results depend
on what the process ran before.

On RESCO's cologne1 (its demand is `<trip>`s that SUMO routes at insertion) the same
seed gives a different delay once other runs have happened in the same process,
started or loaded, and two processes with the same history need not agree.
`--thread-rngs 1`, `--device.rerouting.probability 0`,
`--device.rerouting.adaptation-interval 0` and routing the trips beforehand with
duarouter leave it; nor does a fresh process always agree across machines
(docs/benchmarks.md has the figures). The paper's site (flows on fixed routes)
repeats.

So each such run is forked from a server process that imported libsumo and never
simulated: every run starts from the same process state, whatever ran before.
The server is started (`python -m tuner.simulation.fresh_process`) on the first
call, imports that call's module (`tuner.simulation.loop`: libsumo) once for
every child, and ends with its parent. It is a subprocess, not multiprocessing's fork
server, so that it also works in loky workers and in daemonic (Dask) ones; its
children read their request and write their result on two pipes of their own,
so what SUMO prints goes to the parent's terminal as usual.
"""

from __future__ import annotations

import atexit
import importlib
import os
import pickle
import signal
import struct
import subprocess
import sys
import threading
from collections.abc import Callable
from typing import Any, TypeVar

from tuner.errors import WorkerError

Result = TypeVar("Result")
_LENGTH = struct.Struct("<Q")  # the byte length of a pickled message, before it


def call(function: Callable[..., Result], *args: Any) -> Result:
    """`function(*args)` in a fresh child process (both pickled); its exception,
    if any, is raised here."""
    return _server(function.__module__).call(function, args)


class _Server:
    """The parent's end: a request pipe and a result pipe to the server."""

    def __init__(self, module: str) -> None:
        request_r, self.request_w = os.pipe()
        self.result_r, result_w = os.pipe()
        self.process = subprocess.Popen(
            [sys.executable, "-m", __name__, module, str(request_r), str(result_w)],
            pass_fds=(request_r, result_w),
        )
        os.close(request_r)
        os.close(result_w)
        self.pid = os.getpid()
        self.lock = threading.Lock()  # one request at a time

    def call(self, function: Callable[..., Result], args: tuple[Any, ...]) -> Result:
        message = pickle.dumps((function, args))
        with self.lock:
            _write(self.request_w, b"\x01" + _LENGTH.pack(len(message)) + message)
            ok, value = pickle.loads(_read_message(self.result_r))
        if not ok:
            raise value
        return value

    def close(self) -> None:
        os.close(self.request_w)  # the server ends at the end of its request pipe
        self.process.wait()
        os.close(self.result_r)


_started: _Server | None = None  # this process's server, once started


def _server(module: str) -> _Server:
    """This process's server, started with `module` loaded (a forked copy of a
    process starts its own)."""
    global _started
    if _started is None or _started.pid != os.getpid():
        _started = _Server(module)
        atexit.register(_started.close)
    return _started


def _serve(request_fd: int, result_fd: int) -> None:
    """Fork a child per request; report a child that ended without its result."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    while os.read(request_fd, 1):
        pid = os.fork()
        if pid == 0:
            code = 1  # also when the request or the result does not pickle
            try:
                code = _child(request_fd, result_fd)
            finally:
                os._exit(code)
        _, status = os.waitpid(pid, 0)
        if status != 0:
            code = os.waitstatus_to_exitcode(status)
            error = WorkerError(f"a simulation process ended with status {code}")
            try:
                _write_message(result_fd, pickle.dumps((False, error)))
            except BrokenPipeError:  # the caller is gone (stopped): no one to tell
                return


def _child(request_fd: int, result_fd: int) -> int:
    function, args = pickle.loads(_read_message(request_fd))
    try:
        result = (True, function(*args))
    except Exception as error:  # raised in the parent
        result = (False, error)
    _write_message(result_fd, pickle.dumps(result))
    return 0


def _write_message(fd: int, message: bytes) -> None:
    _write(fd, _LENGTH.pack(len(message)) + message)


def _write(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _read_message(fd: int) -> bytes:
    return _read(fd, _LENGTH.unpack(_read(fd, _LENGTH.size))[0])


def _read(fd: int, size: int) -> bytes:
    chunks, left = [], size
    while left:
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            raise WorkerError("the simulation server ended; see the messages above")
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


if __name__ == "__main__":
    importlib.import_module(sys.argv[1])  # loaded once, for every child
    _serve(int(sys.argv[2]), int(sys.argv[3]))
