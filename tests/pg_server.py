"""A throw-away PostgreSQL server for the tests and benchmarks: initdb and pg_ctl
in a temporary folder.

Uses the server binaries of Debian's `postgresql` package (`make test` installs
it when missing), any `initdb` on PATH, or those in TUNER_PG_BIN. PostgreSQL
refuses to run as root, so as root the server runs as the `postgres` system user
that the package creates. It listens on a unix socket in its own folder (trust)
and on 127.0.0.1 at a free port (password), so tests can use both kinds of URL.
"""

from __future__ import annotations

import contextlib
import dataclasses
import glob
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
from pathlib import Path

PASSWORD = "tuner-test"
DATABASE = "tuner"
# Durability off: a test server loses nothing it needs when it crashes.
SETTINGS = {
    "fsync": "off",
    "synchronous_commit": "off",
    "full_page_writes": "off",
    "max_connections": "200",
    "shared_buffers": "32MB",
}


class ServerError(RuntimeError):
    """The test server could not be started; the message says why and how to fix it."""


@dataclasses.dataclass(frozen=True)
class Server:
    """A running test server."""

    folder: Path  # data in folder/data, the socket in folder
    port: int

    def url(self, database: str = DATABASE) -> str:
        """A unix-socket URL (trust auth)."""
        return f"postgresql://postgres@/{database}?host={self.folder}&port={self.port}"

    def tcp_url(self, database: str = DATABASE, password: str = PASSWORD) -> str:
        """A TCP URL to 127.0.0.1 with password auth."""
        return f"postgresql://postgres:{password}@127.0.0.1:{self.port}/{database}"


def bin_dir() -> Path:
    """The folder holding initdb and pg_ctl; ServerError naming the fix when none."""
    if os.environ.get("TUNER_PG_BIN"):
        folder = Path(os.environ["TUNER_PG_BIN"])
        if not (folder / "initdb").is_file():
            raise ServerError(f"TUNER_PG_BIN: no initdb in {folder}; give the folder of pg_ctl")
        return folder
    found = shutil.which("initdb")
    if found:  # the real folder, with createdb beside it (not a symlink's folder)
        return Path(found).resolve().parent
    # Debian keeps server binaries off PATH, one folder per major version.
    versions = sorted(
        glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=lambda p: int(Path(p).parts[-3])
    )
    if versions:
        return Path(versions[-1]).parent
    raise ServerError(
        "PostgreSQL server binaries (initdb, pg_ctl) not found: run `make test` (it installs "
        "Debian's postgresql package) or `apt-get install postgresql`, or set TUNER_PG_BIN"
    )


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _as_server_user() -> dict:
    """subprocess kwargs that drop root to the `postgres` user (postgres refuses root)."""
    if os.geteuid() != 0:
        return {}
    try:
        user = pwd.getpwnam("postgres")
    except KeyError:
        raise ServerError(
            "running as root and there is no `postgres` user to run the server as: "
            "`apt-get install postgresql` creates it (or `useradd --system postgres`)"
        ) from None
    return {"user": user.pw_uid, "group": user.pw_gid, "extra_groups": []}


def _run(args: list, drop: dict, what: str, timeout_s: float = 120, **kwargs) -> None:
    try:
        done = subprocess.run(
            args, capture_output=True, text=True, timeout=timeout_s, **drop, **kwargs
        )
    except subprocess.TimeoutExpired:
        raise ServerError(f"{what} did not finish within {timeout_s:g} s") from None
    if done.returncode != 0:
        lines = (done.stderr or done.stdout).strip().splitlines() or ["(no output)"]
        raise ServerError(f"{what} failed (exit {done.returncode}): {lines[-1]}")


def start(folder: Path | None = None, attempts: int = 3) -> Server:
    """initdb, start and create the test database; ServerError on failure."""
    binaries = bin_dir()
    drop = _as_server_user()
    # Not pytest's tmp_path: /tmp/pytest-of-root is 0700, the postgres user cannot enter it.
    # Short path: a unix socket path must stay under 108 bytes.
    folder = Path(folder or tempfile.mkdtemp(prefix="tuner-pg-"))
    data = folder / "data"
    if drop:
        os.chown(folder, drop["user"], drop["group"])
    with tempfile.NamedTemporaryFile("w", dir=folder, delete=False) as pw:
        pw.write(PASSWORD)
    if drop:
        os.chown(pw.name, drop["user"], drop["group"])
    _run(
        [
            binaries / "initdb",
            "-D",
            data,
            "-U",
            "postgres",
            "--pwfile",
            pw.name,
            "--auth-local=trust",
            "--auth-host=scram-sha-256",
            "-E",
            "UTF8",
            "--locale=C",
            "--no-sync",
        ],
        drop,
        "initdb",
    )
    os.unlink(pw.name)
    options = " ".join(f"-c {k}={v}" for k, v in SETTINGS.items())
    for attempt in range(attempts):  # another program may take the free port first
        port = free_port()
        try:
            _run(
                [
                    binaries / "pg_ctl",
                    "-D",
                    data,
                    "-l",
                    folder / "server.log",
                    "-w",
                    "-t",
                    "30",
                    "-o",
                    f"-p {port} -k {folder} -c listen_addresses=127.0.0.1 {options}",
                    "start",
                ],
                drop,
                "pg_ctl start",
            )
            break
        except ServerError as error:
            log = (folder / "server.log").read_text(errors="replace")
            if "could not bind" not in log or attempt == attempts - 1:
                raise ServerError(f"{error}; see {folder / 'server.log'}") from None
    server = Server(folder, port)
    try:
        create_database(server, DATABASE)
    except BaseException:
        stop(server)
        raise
    return server


def stop(server: Server) -> None:
    """Stop the server (fast shutdown) and delete its folder."""
    with contextlib.suppress(ServerError):
        _run(
            [bin_dir() / "pg_ctl", "-D", server.folder / "data", "-m", "immediate", "-w", "stop"],
            _as_server_user(),
            "pg_ctl stop",
        )
    shutil.rmtree(server.folder, ignore_errors=True)


@contextlib.contextmanager
def running():
    """A server for a block, stopped and deleted after it."""
    server = start()
    try:
        yield server
    finally:
        stop(server)


def create_database(server: Server, name: str) -> str:
    """A fresh database on the server (one per test keeps tests independent); its URL."""
    _run(
        [
            bin_dir() / "createdb",
            "-h",
            server.folder,
            "-p",
            str(server.port),
            "-U",
            "postgres",
            name,
        ],
        _as_server_user(),
        "createdb",
    )
    return server.url(name)
