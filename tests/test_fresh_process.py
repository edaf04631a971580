"""A call in a fresh process: another process each time, its result or its error here."""

import os

import pytest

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
