"""tuner.search.engine: the trial engine. A toy search (no SUMO) for creating, resuming,
topping up and refusing a changed study, and a trial whose worker died before
its first heartbeat; tuning studies for what needs real processes: killed
workers, a killed run, Ctrl-C, two jobs on one storage, and two `tuner tune`
processes on one PostgreSQL study (as on two machines).

Tuning studies here run on a 10-minute horizon (about 0.1 s a simulation; 20
minutes where a test acts on a running trial) with 6 training seeds.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import signal
import sqlite3
import subprocess
import sys
from pathlib import Path

import optuna
import pytest

from tests.checks import assert_interrupted, assert_one_line_error
from tests.processes import (
    TIMEOUT_S,
    alive_in_session,
    interrupt,
    killed_at_exit,
    run_tuner,
    start_tuner,
    wait_for,
    wait_while_running,
    worker_pids,
)
from tuner.errors import InputError
from tuner.experiment.file import load_experiment
from tuner.search.engine import run_search
from tuner.search.objective import Search, TrialObjective
from tuner.search.postgres import StudyLock
from tuner.search.storage import heartbeat_settings, open_storage
from tuner.stages import tuning

# Tests that act on a trial seen running use 20-minute runs: a trial then lasts
# seconds, so it is still running when the test acts (with 10-minute runs a
# trial could finish between two polls and the next ones with it).
LONG_TRIAL_HORIZON_S = 1200.0
# The asynchronous workers: their failed and retried trials (batches: test_batches.py).
ASYNC = 'parallel = "async"'


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its tmp_path, the root of its experiments' outputs."""
    monkeypatch.chdir(tmp_path)


@pytest.fixture(autouse=True)
def fast_heartbeat(monkeypatch):
    """Dead workers' trials go stale after 6 s instead of 30 s."""
    monkeypatch.setenv("TUNER_HEARTBEAT_S", "2")


# ---------------------------------------------------------------- a toy search


@dataclasses.dataclass(frozen=True)
class ToySettings:
    name: str = "toy"
    trials: int = 4
    sampler: str = "random"
    sampler_seed: int = 0
    pruner: str = "none"
    p_threshold: float = 0.1
    parallel: str = "async"  # these tests are of the asynchronous workers (batches: test_batches)
    batch_size: int = 4
    stop: str = "trials"


class ToyObjective(TrialObjective):
    """(x - 3)^2 + i on instances i = 0, 1, 2: the trial's value is their mean."""

    def __init__(self, pruner, lock=None):
        super().__init__(pruner, lock)
        self.values: dict[int, float] = {}

    def suggest(self, trial):
        return {"x": trial.suggest_float("x", 0.0, 10.0)}

    def instances(self):
        return [0, 1, 2]

    def run(self, params, instance):
        self.values[instance] = (params["x"] - 3.0) ** 2 + instance
        return self.values[instance], 1

    def value(self, trial, done):
        return sum(self.values[i] for i in done) / len(done)


@dataclasses.dataclass(frozen=True)
class ToySearch(Search):
    study: ToySettings = ToySettings()
    offset: float = 0.0  # part of the identity: a study made with another is refused
    owner = "toy.toml"
    unit = "units"

    def config(self) -> dict:
        return {"offset": self.offset}

    def objective(self, lock=None) -> ToyObjective:
        return ToyObjective(self.study.pruner, lock)

    def enqueue(self, optuna_study) -> None:
        if not any(t.user_attrs.get("paper") for t in optuna_study.get_trials()):
            optuna_study.enqueue_trial({"x": 3.0}, user_attrs={"paper": True})

    @property
    def reference_params(self) -> dict:
        return {"x": 3.0}


class FewPointsToy(ToyObjective):
    """ToyObjective on x in {2, 3, 4}, recalling what an earlier trial at its point ran."""

    def suggest(self, trial):
        return {"x": trial.suggest_int("x", 2, 4)}

    def recall(self, earlier, instance):
        self.values[instance] = earlier.intermediate_values[instance]  # steps are instances
        return self.values[instance]


@dataclasses.dataclass(frozen=True)
class FewPointsSearch(ToySearch):
    def objective(self, lock=None) -> FewPointsToy:
        return FewPointsToy(self.study.pruner, lock)


def test_an_asynchronous_trial_at_a_point_already_run_recalls_it(tmp_path):
    url = f"sqlite:///{tmp_path / 'toy.db'}"
    outcome = run_search(FewPointsSearch(study=ToySettings(trials=8)), url, jobs=1)
    trials = optuna.load_study(study_name="toy", storage=url).trials
    repeats = 0
    for t in trials:
        assert t.value == pytest.approx((t.params["x"] - 3) ** 2 + 1)
        if any(e.params == t.params for e in trials[: t.number]):  # one worker: all finished
            repeats += 1
            assert t.user_attrs["simulations"] == 0 and t.user_attrs["recalled"] == 3
        else:
            assert t.user_attrs["simulations"] == 3 and "recalled" not in t.user_attrs
    assert repeats >= 5  # 8 trials on 3 points
    assert outcome.simulations == 3 * (8 - repeats)


def test_a_search_is_created_topped_up_and_a_changed_one_refused(tmp_path):
    url = f"sqlite:///{tmp_path / 'toy.db'}"
    first = run_search(ToySearch(), url, jobs=2)
    assert (first.target, first.complete, first.pruned, first.failed) == (4, 4, 0, 0)
    assert first.simulations == 4 * 3 and first.paper_value == pytest.approx(1.0)
    assert first.best_value == pytest.approx(1.0) and first.best_params == {"x": 3.0}
    assert "4/4 trials" in first.line() and "best 1 units at x=3" in first.line()
    study = optuna.load_study(study_name="toy", storage=url)
    assert study.user_attrs == {"config": {"offset": 0.0}, "experiment": "toy.toml"}
    before = [(t.params, t.value) for t in study.trials]

    again = run_search(ToySearch(), url, jobs=1, trials=6)
    trials = optuna.load_study(study_name="toy", storage=url).trials
    assert again.complete == 6 and len(trials) == 6
    assert [(t.params, t.value) for t in trials[:4]] == before  # resumed, nothing redone
    assert sum(bool(t.user_attrs.get("paper")) for t in trials) == 1
    for t in trials:
        x = t.params["x"]
        assert t.value == pytest.approx((x - 3) ** 2 + 1)
        assert t.user_attrs["simulations"] == 3 and not t.user_attrs["pruned"]

    with pytest.raises(InputError, match=r"study 'toy' in .* with different settings \(offset\)"):
        run_search(ToySearch(offset=1.0), url)


@pytest.mark.filterwarnings("ignore:Heartbeat of storage is supposed to be used")
def test_a_trial_whose_worker_died_before_its_first_heartbeat_is_retried(tmp_path, monkeypatch):
    """Optuna never judges a trial without a heartbeat stale: killed between ask()
    and its first heartbeat, it would hold its slot for ever."""
    monkeypatch.setenv("TUNER_HEARTBEAT_S", "1")
    url = f"sqlite:///{tmp_path / 'toy.db'}"
    run_search(ToySearch(), url, trials=2)
    study = optuna.load_study(study_name="toy", storage=open_storage(url))
    orphan = study.ask()  # RUNNING, and no heartbeat thread: as if killed right after
    x = orphan.suggest_float("x", 0.0, 10.0)

    outcome = run_search(ToySearch(), url, trials=4)
    trials = optuna.load_study(study_name="toy", storage=url).get_trials()
    assert outcome.complete == 4
    assert_accounted_for(trials, 4)
    assert [t.number for t in trials if t.state == optuna.trial.TrialState.FAIL] == [orphan.number]
    assert [
        t.params for t in trials if orphan.number in t.system_attrs.get("retry_history", [])
    ] == [{"x": x}]


def test_storage_and_heartbeat_errors_name_the_fix(tmp_path, monkeypatch):
    with pytest.raises(InputError, match=r"--storage: cannot create .*: directory .* does not"):
        open_storage(f"sqlite:///{tmp_path / 'missing' / 'x.db'}")
    with pytest.raises(InputError, match=r"--storage: .* does not exist: run `tuner tune"):
        open_storage(f"sqlite:///{tmp_path / 'x.db'}", must_exist=True)
    with pytest.raises(InputError, match=r"--storage: cannot open nosuchdb://x"):
        open_storage("nosuchdb://x")
    assert not (tmp_path / "x.db").exists()
    monkeypatch.setenv("TUNER_HEARTBEAT_S", "0")
    with pytest.raises(InputError, match="TUNER_HEARTBEAT_S: must be a whole number"):
        heartbeat_settings()


# ---------------------------------------------------------------- worker processes


def trials_of(
    path: Path, name: str = "profile1-typical", storage: str | None = None
) -> list[optuna.trial.FrozenTrial]:
    experiment = load_experiment(path)
    return tuning.load_study(experiment, name, storage).get_trials()


def assert_accounted_for(trials, target: int) -> None:
    """`target` COMPLETE trials, none RUNNING or WAITING, every FAIL retried with its params."""
    states = optuna.trial.TrialState
    assert [t.number for t in trials] == list(range(len(trials)))
    assert sum(t.state == states.COMPLETE for t in trials) == target
    assert not [t for t in trials if t.state in (states.RUNNING, states.WAITING)]
    for failed in (t for t in trials if t.state == states.FAIL):
        retries = [
            t
            for t in trials
            if failed.number in t.system_attrs.get("retry_history", [])
            and t.state == states.COMPLETE
        ]
        assert retries, f"trial {failed.number} failed and was never retried"
        assert retries[-1].params == failed.params


def study_created(path: Path, name: str = "profile1-typical") -> bool:
    """Whether the tuner has created the study in the experiment's SQLite file, read
    read-only with sqlite3: opening the file with Optuna while the tuner creates it
    makes both create Optuna's tables, and the tuner can lose (exit 2, "UNIQUE
    constraint failed: alembic_version")."""
    db = load_experiment(path).storage_url.removeprefix("sqlite:///")
    try:
        with contextlib.closing(sqlite3.connect(f"file:{db}?mode=ro", uri=True)) as conn:
            query = "SELECT count(*) FROM studies WHERE study_name = ?"
            return conn.execute(query, (name,)).fetchone()[0] > 0
    except sqlite3.OperationalError:  # no file or no table yet, or locked for a moment
        return False


def mid_trial(path: Path, done: int, running: int = 1, storage: str | None = None):
    """True once `done` trials finished and `running` others have run at least one seed.
    The study is opened once, at the first look that finds it: an opening costs 60 ms
    of CPU, which looks 50 ms apart would take from the tuner they wait for."""
    opened = []

    def check():
        if not opened:
            if storage is None and not study_created(path):
                return False
            try:
                opened.append(tuning.load_study(load_experiment(path), "profile1-typical", storage))
            except InputError:
                return False
        try:
            trials = opened[0].get_trials()
        except optuna.exceptions.StorageInternalError:  # a stopped worker holds SQLite's lock
            return False
        states = optuna.trial.TrialState
        complete = sum(t.state == states.COMPLETE for t in trials)
        started = [
            t for t in trials if t.state == states.RUNNING and t.user_attrs.get("simulations", 0)
        ]
        return complete >= done and len(started) >= running

    return check


def stopped_mid_trial(proc: subprocess.Popen, path: Path, done: int) -> int:
    """The tuner's one worker, stopped (SIGSTOP) while `done` trials have finished and
    another is running: a trial cannot then finish between the look and what the test
    does next (a kill), as it could while the worker ran on. Its pid."""

    looks_mid_trial = mid_trial(path, done)

    def stopped() -> int | None:
        pids = worker_pids(proc.pid)
        if len(pids) != 1:
            return None  # a worker starting or gone
        (pid,) = pids
        os.kill(pid, signal.SIGSTOP)
        if looks_mid_trial():
            return pid
        os.kill(pid, signal.SIGCONT)  # between two trials: look again
        return None

    what = f"{done} finished trials and another running"
    wait_while_running(proc, looks_mid_trial, what)
    return wait_while_running(proc, stopped, f"{what}, its worker stopped")


def stopped_mid_trials(processes: list[subprocess.Popen], path: Path, storage: str) -> list[int]:
    """Each tuner's one worker, stopped (SIGSTOP) while a trial has finished and each
    worker is running another: the look cannot miss that state, as it can while they
    run on (a trial ends between two looks). Their pids, in the order of `processes`."""
    looks_mid_trial = mid_trial(path, 1, running=len(processes), storage=storage)

    def stopped() -> list[int] | None:
        pids = [worker_pids(p.pid) for p in processes]
        if any(len(p) != 1 for p in pids):
            return None  # a worker starting or gone
        workers = [pid for (pid,) in pids]
        for pid in workers:
            os.kill(pid, signal.SIGSTOP)
        if looks_mid_trial():
            return workers
        for pid in workers:
            os.kill(pid, signal.SIGCONT)  # a worker between two trials: look again
        return None

    return wait_for(stopped, what="a finished trial and one running in each process, stopped")


def test_unwritable_storage_via_real_cli(write_experiment):
    path = write_experiment()
    out = run_tuner("tune", path, "--storage", "sqlite:////nonexistent/dir/x.db")
    assert_one_line_error(out.returncode, out.stderr, "--storage")


@pytest.mark.sumo
def test_killed_worker_is_retried_in_the_same_run(write_experiment):
    path = write_experiment(trials=5, horizon_s=LONG_TRIAL_HORIZON_S, defaults=ASYNC)
    with killed_at_exit(start_tuner("tune", path)) as proc:
        os.kill(stopped_mid_trial(proc, path, 2), signal.SIGKILL)
        _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 0, err
    assert "killed" in err and "Traceback" not in err
    trials = trials_of(path)
    assert_accounted_for(trials, 5)
    assert sum(t.state == optuna.trial.TrialState.FAIL for t in trials) == 1


@pytest.mark.sumo
def test_killed_run_resumes_with_every_trial_accounted_for(write_experiment):
    path = write_experiment(trials=5, horizon_s=LONG_TRIAL_HORIZON_S, defaults=ASYNC)
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    with killed_at_exit(start_tuner("tune", path, **quiet)) as proc:
        stopped_mid_trial(proc, path, 2)
        before = {t.number: t.value for t in trials_of(path) if t.value is not None}
        os.killpg(proc.pid, signal.SIGKILL)  # the tuner and its worker, mid-trial
    wait_for(lambda: not alive_in_session(proc.pid), what="the killed worker to be gone")
    states = [t.state for t in trials_of(path)]
    assert optuna.trial.TrialState.RUNNING in states

    out = run_tuner("tune", str(path))
    assert out.returncode == 0, out.stderr
    trials = trials_of(path)
    assert_accounted_for(trials, 5)
    assert sum(t.state == optuna.trial.TrialState.FAIL for t in trials) == 1
    assert all(trials[n].value == value for n, value in before.items())  # none lost
    assert sum(bool(t.user_attrs.get("paper")) for t in trials) == 1


@pytest.mark.sumo
def test_ctrl_c_leaves_a_resumable_study(write_experiment, default_ctrl_c):
    path = write_experiment(trials=4, horizon_s=LONG_TRIAL_HORIZON_S, defaults=ASYNC)
    with killed_at_exit(start_tuner("tune", path)) as proc:
        wait_while_running(proc, mid_trial(path, 1), "a finished trial and a second running")
        code, _, err = interrupt(proc)
    assert_interrupted(code, err)
    interrupted = [t for t in trials_of(path) if t.user_attrs.get("interrupted")]
    assert interrupted and interrupted[0].state == optuna.trial.TrialState.FAIL

    out = run_tuner("tune", str(path))
    assert out.returncode == 0, out.stderr
    assert_accounted_for(trials_of(path), 4)


@pytest.mark.sumo
def test_two_jobs_share_the_storage(write_experiment):
    studies = '[[study]]\nprofile = "profile1"\ncontroller = "ql"\nsampler = "random"\n'
    path = write_experiment(studies=studies, trials=6, defaults=ASYNC)
    with killed_at_exit(start_tuner("tune", path, "--jobs", "2")) as proc:
        wait_while_running(
            proc, lambda: len(worker_pids(proc.pid)) == 2, "both workers running at once"
        )
        out, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 0, err
    assert "locked" not in err and "Traceback" not in err
    assert "profile1-ql: 6/6 trials" in out
    trials = trials_of(path, "profile1-ql")
    assert_accounted_for(trials, 6)
    assert not [t for t in trials if t.state == optuna.trial.TrialState.FAIL]
    assert len({tuple(t.params.values()) for t in trials}) == 6  # workers sample apart
    assert sum(bool(t.user_attrs.get("paper")) for t in trials) == 1

    listed = subprocess.run(
        [
            str(Path(sys.executable).with_name("optuna")),
            "studies",
            "--storage",
            load_experiment(path).storage_url,
            "-f",
            "value",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert listed.returncode == 0 and "profile1-ql" in listed.stdout, listed.stderr


# ---------------------------------------------------------------- many processes, PostgreSQL


def start_tuners(path: Path, url: str, processes: int = 2) -> list[subprocess.Popen]:
    """`tuner tune` processes started at once on one storage, as on as many machines."""
    return [start_tuner("tune", path, "--storage", url) for _ in range(processes)]


def finish(processes: list[subprocess.Popen]) -> list[tuple[str, str]]:
    with contextlib.ExitStack() as stack:
        for p in processes:
            stack.enter_context(killed_at_exit(p))
        outs = [p.communicate(timeout=TIMEOUT_S) for p in processes]
    assert [p.returncode for p in processes] == [0] * len(processes), outs
    return outs


def waiting_for_a_lock(url: str) -> int:
    """How many sessions of the PostgreSQL database at `url` wait for an advisory lock."""
    import sqlalchemy

    engine = sqlalchemy.create_engine(url, poolclass=sqlalchemy.pool.NullPool)
    with engine.connect() as connection:
        return connection.execute(
            sqlalchemy.text(
                "SELECT count(*) FROM pg_locks l JOIN pg_database d ON d.oid = l.database "
                "WHERE l.locktype = 'advisory' AND NOT l.granted AND d.datname = current_database()"
            )
        ).scalar()


def assert_paper_once(trials) -> None:
    complete = [t for t in trials if t.state == optuna.trial.TrialState.COMPLETE]
    assert sum(bool(t.user_attrs.get("paper")) for t in complete) == 1


def test_processes_released_at_once_meet_the_exact_target_on_postgresql(postgres_url):
    """Toy trials take milliseconds, so without the study's lock processes released at
    once overshoot the target and enqueue the paper's point more than once."""
    code = (
        "import sys; from tests.test_search import ToySearch; "
        "from tuner.search.engine import run_search; "
        "print('ready', flush=True); sys.stdin.readline(); "  # imported: wait for the go
        f"run_search(ToySearch(), {postgres_url!r}, jobs=2, trials=30)"
    )
    processes = [
        subprocess.Popen(
            [sys.executable, "-c", code],
            cwd=Path(__file__).parents[1],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(3)
    ]
    with contextlib.ExitStack() as stack:
        for p in processes:
            stack.enter_context(killed_at_exit(p))
        assert [p.stdout.readline() for p in processes] == ["ready\n"] * 3
        for p in processes:  # released at once
            p.stdin.write("go\n")
            p.stdin.flush()
        errors = [p.communicate(timeout=TIMEOUT_S)[1] for p in processes]
    assert [p.returncode for p in processes] == [0, 0, 0], errors
    trials = optuna.load_study(study_name="toy", storage=postgres_url).get_trials()
    assert_accounted_for(trials, 30)
    assert_paper_once(trials)


@pytest.mark.sumo
def test_two_processes_meet_the_exact_target_on_postgresql(write_experiment, postgres_url):
    path = write_experiment(trials=8, horizon_s=300.0, defaults=ASYNC)
    with StudyLock(postgres_url, "profile1-typical"):  # held here: both wait for the study
        processes = start_tuners(path, postgres_url)
        wait_for(
            lambda: (
                waiting_for_a_lock(postgres_url) == 2
                or any(p.poll() is not None for p in processes)
            ),
            what="both processes at the study's lock",
        )
    outs = finish(processes)  # released at once
    trials = trials_of(path, storage=postgres_url)
    assert_accounted_for(trials, 8)
    assert len(trials) == 8 and "Traceback" not in "".join(err for _, err in outs)
    assert_paper_once(trials)


@pytest.mark.sumo
def test_a_killed_worker_on_postgresql_is_retried_by_either_process(write_experiment, postgres_url):
    # Unpruned, each worker is mid-trial for most of its trial: under the median pruner
    # the later trials end at their first seed, and both workers are rarely mid-trial
    # at one look (a full suite under load missed it for 180 s).
    path = write_experiment(trials=6, horizon_s=600.0, defaults=f'{ASYNC}\npruner = "none"')
    processes = start_tuners(path, postgres_url)
    try:
        killed, other = stopped_mid_trials(processes, path, postgres_url)
        os.kill(killed, signal.SIGKILL)  # mid-trial: both processes were running one
        os.kill(other, signal.SIGCONT)
    finally:
        outs = finish(processes)
    assert "killed" in outs[0][1]
    trials = trials_of(path, storage=postgres_url)
    assert_accounted_for(trials, 6)
    assert sum(t.state == optuna.trial.TrialState.FAIL for t in trials) == 1
    assert_paper_once(trials)
