"""tuner.search.storage and tuner.search.claim against a real PostgreSQL server (started by the
tests, `pg_server`): one-line errors that never show the password, Optuna's
tables created by many processes at once, and the study lock."""

import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pg_server
import pytest

from tests.checks import assert_one_line_error
from tests.processes import killed_at_exit
from tuner import cli
from tuner.errors import InputError
from tuner.search import storage
from tuner.search.postgres import StudyLock
from tuner.search.storage import open_storage

BAD_PASSWORD = "not-the-password"
CALIBRATION = Path(__file__).resolve().parents[1] / "scenarios" / "calibration" / "paper.toml"


def error_of(url: str) -> str:
    with pytest.raises(InputError) as caught:
        open_storage(url)
    message = str(caught.value)
    assert "\n" not in message
    assert pg_server.PASSWORD not in message and BAD_PASSWORD not in message
    return message


def test_opens_by_socket_and_by_tcp(postgres_server):
    for url in (postgres_server.url(), postgres_server.tcp_url()):
        assert open_storage(url).get_all_studies() == []


def test_wrong_password(postgres_server):
    message = error_of(postgres_server.tcp_url(password=BAD_PASSWORD))
    assert message == (
        f"--storage: cannot open postgresql://postgres:***@127.0.0.1:"
        f"{postgres_server.port}/tuner: wrong user name or password"
    )


def test_missing_database(postgres_server):
    message = error_of(postgres_server.tcp_url(database="nosuch"))
    assert message.endswith(': database "nosuch" does not exist')


def test_server_down():
    port = pg_server.free_port()  # nothing listens there
    message = error_of(f"postgresql://postgres:{BAD_PASSWORD}@127.0.0.1:{port}/tuner")
    assert message.endswith(": no server is listening there (is PostgreSQL running?)")


def test_server_that_never_answers(monkeypatch):
    monkeypatch.setitem(storage.POSTGRES_CONNECT_ARGS, "connect_timeout", 2)
    with socket.socket() as silent:  # accepts connections and says nothing
        silent.bind(("127.0.0.1", 0))
        silent.listen()
        message = error_of(f"postgresql://postgres@127.0.0.1:{silent.getsockname()[1]}/tuner")
    assert "no answer within" in message


def test_driver_not_installed():
    message = error_of("postgresql+pg8000://postgres@127.0.0.1:1/tuner")
    assert "No module named 'pg8000'" in message and "pip install -e '.[cluster]'" in message


def test_each_command_says_one_line_and_exits_2(postgres_server, write_experiment, capsys):
    url = postgres_server.tcp_url(password=BAD_PASSWORD)
    experiment = str(write_experiment())
    commands = (
        ["tune", experiment],
        ["run", experiment],
        ["robustness", experiment],
        ["report", experiment],
        ["calibrate", str(CALIBRATION)],
    )
    for command in commands:
        code = cli.main([*command, "--storage", url])
        err = capsys.readouterr().err
        assert_one_line_error(code, err, "wrong user name or password")
        assert BAD_PASSWORD not in err


def test_processes_create_the_tables_at_once(postgres_url):
    """Without a lock around it, 1 to 3 of 4 processes fail (UniqueViolation)."""
    code = f"from tuner.search.storage import open_storage; open_storage({postgres_url!r})"
    processes = [
        subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE, text=True)
        for _ in range(4)
    ]
    errors = [p.communicate(timeout=120)[1] for p in processes]
    assert [p.returncode for p in processes] == [0] * 4, errors
    assert open_storage(postgres_url).get_all_studies() == []


def test_the_study_lock_excludes_and_dies_with_its_holder(postgres_url):
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys; from tuner.search.claim import StudyLock; "
            f"StudyLock({postgres_url!r}, 's').acquire(); print('held', flush=True); "
            "sys.stdin.read()",
        ],  # holds it until killed
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    with killed_at_exit(holder):
        assert holder.stdout.readline() == "held\n"
        lock = StudyLock(postgres_url, "s")
        assert not lock.acquire(timeout=0.2)
        other = StudyLock(postgres_url, "another study")
        assert other.acquire(timeout=0.2)
        other.release()
        os.kill(holder.pid, signal.SIGKILL)
        # The server drops the dead holder's lock with its connection, not after the
        # keepalive timeouts (a minute): 10 s is the deadline of that wait, no speed.
        assert lock.acquire(timeout=10)
        lock.release()
