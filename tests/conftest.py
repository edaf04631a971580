"""Shared fixtures: the paper's intersection, a private scenario cache, the raw runs
behind `evaluate`, small experiment files, Ctrl-C's default disposition, a PostgreSQL
server and a Dask cluster started by the tests, and (from report_fakes) the report's
fake inputs; and the order the tests run in, longest first.

`make test` spreads the tests over one process per core (pytest-xdist, `--dist
loadgroup`): each worker has its own PostgreSQL server, Dask cluster and temporary
folders, and they share the scenario cache. Tests that share a module-scoped fixture
carry `pytest.mark.xdist_group(name)`, so one worker runs them and builds it once."""

import itertools
import logging
import os
import shutil
import signal
import tempfile
from pathlib import Path

import pg_server
import pytest

from tests import stage_files
from tests.stage_files import TYPICAL_SPACE
from tuner.site.intersection import INTERSECTIONS_DIR, load_intersection
from tuner.site.profile import load_profile

pytest_plugins = ["report_fakes"]  # the report tests' `fake` fixture


# Temporary files in memory where the machine has it: SQLite fsyncs every commit, about
# 2 ms each on this disk, and a tuning test commits thousands (a toy search of 94 trials
# took 25.7 s with its files on disk, 12.3 s in /dev/shm). Set before xdist starts its
# workers, so theirs and the processes the tests start inherit it. Not where /dev/shm
# is small: a full run leaves about 64 MB there, and a container's default is 64 MB.
MEMORY_TMP = Path("/dev/shm")
MEMORY_TMP_MIN_FREE_B = 2**30


def pytest_configure(config):
    if config.option.basetemp or os.environ.get("PYTEST_XDIST_WORKER"):
        return
    usable = MEMORY_TMP.is_dir() and os.access(MEMORY_TMP, os.W_OK)
    if usable and shutil.disk_usage(MEMORY_TMP).free >= MEMORY_TMP_MIN_FREE_B:
        os.environ["TMPDIR"] = str(MEMORY_TMP)
        tempfile.tempdir = None  # computed again from TMPDIR


# Fixtures whose tests start processes or build a whole report: seconds each.
EXPENSIVE_FIXTURES = frozenset({"fake", "postgres_url", "dask_cluster", "write_experiment"})


def pytest_collection_modifyitems(items):
    """The long tests first: those marked `sumo`, then those of the expensive
    fixtures, then the quick rest. Spread over processes, the quick ones fill in
    at the end, where a long test starting last would keep one process busy and
    the others idle."""
    items.sort(
        key=lambda item: (
            item.get_closest_marker("sumo") is None,
            EXPENSIVE_FIXTURES.isdisjoint(item.fixturenames),
        )
    )


@pytest.fixture(autouse=True, scope="session")
def _scenario_cache(tmp_path_factory):
    """Build SUMO files into a cache private to this test session, shared by its
    xdist workers (a build is atomic: a worker uses another's finished files)."""
    session_tmp = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):  # a worker's basetemp is in the session's
        session_tmp = session_tmp.parent
    cache = session_tmp / "cache"
    cache.mkdir(exist_ok=True)
    mp = pytest.MonkeyPatch()
    mp.setenv("TUNER_CACHE_DIR", str(cache))
    yield
    mp.undo()


@pytest.fixture(scope="session")
def intersection():
    return load_intersection()


@pytest.fixture(scope="session")
def profile1():
    return load_profile("profile1")


@pytest.fixture
def raw_runs(monkeypatch):
    """Every RawRun that `evaluate` gets from the simulation, in order."""
    from tuner.simulation import loop

    seen = []
    real = loop.run

    def recorded(*args, **kwargs):
        seen.append(real(*args, **kwargs))
        return seen[-1]

    monkeypatch.setattr(loop, "run", recorded)
    return seen


@pytest.fixture
def default_ctrl_c():
    """Ctrl-C raises KeyboardInterrupt here, as in an interactive shell, whatever
    this process inherited (a background job or nohup ignores SIGINT); restored
    afterwards. Subprocesses started meanwhile get the default disposition too
    (exec keeps an ignored signal ignored but resets a handled one)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="session")
def postgres_server():
    """A PostgreSQL server for the session (`pg_server`), stopped and deleted at the
    end. Never skips: a server that cannot start fails every test that needs it,
    with the reason and the fix."""
    try:
        server = pg_server.start()
    except (pg_server.ServerError, OSError) as error:
        pytest.fail(f"PostgreSQL test server: {error}", pytrace=False)
    yield server
    pg_server.stop(server)


_databases = itertools.count()


@pytest.fixture
def postgres_url(postgres_server):
    """The URL of a fresh, empty database of this test's own."""
    return pg_server.create_database(postgres_server, f"test_{next(_databases)}")


# Dask's own diagnostics (the event loop's health check every 20 ms, the workers'
# statistical profiler, the system and memory monitors) cost an idle cluster about
# 12 % of a core, and the tests' cluster idles most of the session: 2 % with these.
QUIET_DASK = {
    "distributed.admin.tick.interval": "1s",
    "distributed.worker.profile.enabled": False,
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


@pytest.fixture(scope="session")
def dask_cluster():
    """A Dask cluster of two one-thread worker processes (distributed.LocalCluster)
    for the session; `.scheduler_address` is what `--cluster` takes."""
    import dask
    from distributed import LocalCluster

    with (
        dask.config.set(QUIET_DASK),
        LocalCluster(
            n_workers=2,
            processes=True,
            threads_per_worker=1,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
        ) as cluster,
    ):
        yield cluster


@pytest.fixture(scope="session")
def dask_client(dask_cluster):
    """A client of that cluster, for what a test asks its scheduler (the scheduler
    runs in this process, but its state belongs to its event loop's thread)."""
    from distributed import Client

    with Client(dask_cluster, set_as_default=False) as client:
        yield client


@pytest.fixture
def write_experiment(tmp_path):
    """A factory for experiment files in tmp_path (stage_files.write_experiment):
    studies of the paper's profiles on the `hcm` intersection (by absolute path)
    with short runs. By default one study, profile 1 with typical control; `seeds`
    are the training seeds, `robustness` holds the lines of that table, `extra`
    lines added at the top."""

    def write(
        *,
        studies: str | None = None,
        seeds: int = 6,
        trials: int = 6,
        horizon_s: float = 600.0,
        typical_space: str = TYPICAL_SPACE,
        name: str = "exp",
        robustness: str = "seeds = { first = 10000, count = 2 }",
        extra: str = "",
        defaults: str = "",
    ) -> Path:
        if studies is None:
            studies = '[[study]]\nprofile = "profile1"\ncontroller = "typical"\n'
        return stage_files.write_experiment(
            tmp_path,
            name,
            folder="",
            studies=studies,
            intersection=INTERSECTIONS_DIR / "hcm.toml",
            horizon_s=horizon_s,
            training_seeds=seeds,
            trials=trials,
            pruner=None,
            typical_space=typical_space,
            robustness=robustness,
            extra=extra,
            defaults=defaults,
        )

    return write
