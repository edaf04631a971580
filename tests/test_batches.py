"""tuner.search.batches: the same trials whatever the workers, the processes
sharing a study, or an interrupt in between."""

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

from tests.processes import TUNER, run_tuner, wait_for, worker_pids
from tests.test_search import (
    ToyObjective,
    ToySearch,
    ToySettings,
    finish,
    start_tuners,
    trials_of,
)
from tuner.experiment.file import load_experiment
from tuner.search.batches import BatchTrial, batch_seed
from tuner.search.engine import run_search
from tuner.search.objective import TrialObjective
from tuner.search.stopping import PATIENCE, minimum_trials


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its tmp_path, the root of its experiments' outputs."""
    monkeypatch.chdir(tmp_path)


LONG_HORIZON_S = 1200.0  # trials long enough to interrupt mid-batch
STEPS = 8  # enough paired steps for the Wilcoxon pruner to prune (2**-8 < 0.1)


class NoisyObjective(ToyObjective):
    """(x - 3)^2 plus a fixed wobble per step: clearly worse trials get pruned."""

    def instances(self):
        return list(range(STEPS))

    def run(self, params, instance):
        self.values[instance] = (params["x"] - 3.0) ** 2 + 0.3 * ((instance * 7) % 5)
        return self.values[instance], 1


class InterruptedObjective(NoisyObjective):
    """Ctrl-C in the middle of trial `STOP_AT` the first time it runs (a marker
    file, given by $TOY_MARKER, records that it happened)."""

    STOP_AT = 5

    def __call__(self, trial, earlier=None):
        marker = Path(os.environ["TOY_MARKER"])
        if trial.number == self.STOP_AT and not marker.exists():
            marker.write_text("interrupted")
            raise KeyboardInterrupt
        return super().__call__(trial, earlier)


class FewPointsObjective(NoisyObjective):
    """NoisyObjective on the integers 0 .. 5: the sampler comes back to points it ran."""

    def suggest(self, trial):
        return {"x": trial.suggest_int("x", 0, 5)}


class RecallingObjective(FewPointsObjective):
    """FewPointsObjective recalling the steps an earlier trial at its point ran."""

    def recall(self, earlier, instance):
        if instance not in earlier.intermediate_values:  # the toy's steps are its instances
            return None
        self.values[instance] = earlier.intermediate_values[instance]
        return self.values[instance]


@dataclasses.dataclass(frozen=True)
class NoisySearch(ToySearch):
    study: ToySettings = ToySettings(
        trials=14, sampler="tpe", pruner="wilcoxon", parallel="batches", batch_size=3
    )
    objective_class: type = NoisyObjective

    def objective(self, lock=None) -> TrialObjective:
        return self.objective_class(self.study.pruner, lock)


def fingerprint(url: str, name: str = "toy") -> list[tuple]:
    """What must not depend on the workers: numbers, parameters, states, values,
    pruning, steps and batches."""
    return fingerprint_of(optuna.load_study(study_name=name, storage=url).trials)


def fingerprint_of(trials: list) -> list[tuple]:
    return [
        (
            t.number,
            t.params,
            t.state.name,
            t.value,
            t.user_attrs.get("pruned"),
            t.intermediate_values,
            t.user_attrs.get("batch"),
        )
        for t in trials
    ]


def test_the_trials_do_not_depend_on_the_number_of_workers(tmp_path):
    runs = {}
    for jobs in (1, 2, 3):
        url = f"sqlite:///{tmp_path / f'jobs{jobs}.db'}"
        run_search(NoisySearch(), url, jobs=jobs)
        runs[jobs] = fingerprint(url)
    assert runs[1] == runs[2] == runs[3]
    trials = runs[1]
    assert len(trials) == 14 and {t[2] for t in trials} == {"COMPLETE"}
    assert [t[6] for t in trials] == [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4]
    assert any(t[4] for t in trials), "the toy must prune, or pruning goes untested"
    assert trials[0][1] == {"x": 3.0}  # the enqueued point is the first trial


def test_another_batch_size_or_seed_samples_other_trials_and_is_refused_on_resume(tmp_path):
    url = f"sqlite:///{tmp_path / 'toy.db'}"
    run_search(NoisySearch(), url, jobs=2)
    other = dataclasses.replace(NoisySearch().study, batch_size=2)
    with pytest.raises(Exception, match=r"different settings \(batch_size\)"):
        run_search(NoisySearch(study=other), url)
    assert batch_seed(0, 1) != batch_seed(0, 2) and batch_seed(0, 1) != batch_seed(1, 1)


def test_an_interrupted_search_resumes_with_the_very_trials_it_would_have_run(
    tmp_path, monkeypatch
):
    whole = f"sqlite:///{tmp_path / 'whole.db'}"
    run_search(NoisySearch(), whole, jobs=2)
    monkeypatch.setenv("TOY_MARKER", str(tmp_path / "marker"))
    broken = f"sqlite:///{tmp_path / 'broken.db'}"
    search = NoisySearch(objective_class=InterruptedObjective)
    with pytest.raises(KeyboardInterrupt):
        run_search(search, broken, jobs=2)
    left = optuna.load_study(study_name="toy", storage=broken).trials
    assert left[InterruptedObjective.STOP_AT].state.name == "RUNNING"  # kept, not failed
    run_search(search, broken, jobs=2)
    assert fingerprint(broken) == fingerprint(whole)


def test_a_trial_at_a_point_an_earlier_batch_ran_recalls_its_steps_and_changes_nothing(tmp_path):
    trials = {}
    for objective in (FewPointsObjective, RecallingObjective):
        url = f"sqlite:///{tmp_path / f'{objective.__name__}.db'}"
        run_search(NoisySearch(objective_class=objective), url, jobs=2)
        trials[objective] = optuna.load_study(study_name="toy", storage=url).trials
    assert fingerprint_of(trials[RecallingObjective]) == fingerprint_of(trials[FewPointsObjective])
    recalled = 0
    for t in trials[RecallingObjective]:
        earlier = [
            e
            for e in trials[RecallingObjective]
            if e.params == t.params and e.user_attrs["batch"] < t.user_attrs["batch"]
        ]
        ran = max((len(e.intermediate_values) for e in earlier), default=0)
        assert t.user_attrs.get("recalled", 0) == min(ran, len(t.intermediate_values))
        assert t.user_attrs["simulations"] == len(t.intermediate_values) - min(
            ran, len(t.intermediate_values)
        )
        recalled += t.user_attrs.get("recalled", 0)
    assert recalled >= STEPS, "14 trials on 6 points must come back to some"
    assert all("recalled" not in t.user_attrs for t in trials[FewPointsObjective])


def test_a_batch_trial_is_pruned_only_against_its_frozen_reference():
    reference = optuna.trial.create_trial(
        params={"x": 3.0},
        distributions={"x": optuna.distributions.FloatDistribution(0, 10)},
        value=0.0,
        intermediate_values=dict.fromkeys(range(STEPS), 0.0),
    )
    pruner = optuna.pruners.WilcoxonPruner(p_threshold=0.1)
    worse = BatchTrial(7, {"x": 6.0}, pruner, reference)
    for step in range(STEPS):
        worse.report(9.0, step)
    assert worse.should_prune()
    assert not BatchTrial(7, {"x": 6.0}, pruner, None).should_prune()  # batch 0: no reference
    better = BatchTrial(8, {"x": 3.0}, pruner, reference)
    for step in range(STEPS):
        better.report(0.0, step)
    assert not better.should_prune()
    assert worse.suggest_float("x", 0.0, 10.0) == 6.0 and worse.intermediate_values[3] == 9.0


def test_processes_sharing_a_postgresql_study_sample_the_same_trials(tmp_path, postgres_url):
    local = f"sqlite:///{tmp_path / 'local.db'}"
    run_search(NoisySearch(), local, jobs=1)
    code = (
        "from tests.test_batches import NoisySearch; "
        "from tuner.search.engine import run_search; "
        f"run_search(NoisySearch(), {postgres_url!r}, jobs=1)"
    )
    processes = [
        subprocess.Popen(
            [sys.executable, "-c", code],
            cwd=Path(__file__).parents[1],
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(2)
    ]
    errors = [p.communicate(timeout=180)[1] for p in processes]
    assert [p.returncode for p in processes] == [0, 0], errors
    assert fingerprint(postgres_url) == fingerprint(local)


@pytest.mark.sumo
def test_tuner_tune_gives_the_same_trials_on_1_or_2_workers_and_2_processes(
    tmp_path, write_experiment, postgres_url
):
    """The experiment's own studies, simulated: --jobs 1, --jobs 2, and two
    `tuner tune` processes sharing a PostgreSQL study, as on two machines."""
    path = write_experiment(trials=7, horizon_s=300.0)  # batches of 4: 4 + 3 trials
    seen = {}
    for jobs in ("1", "2"):
        storage = f"sqlite:///{tmp_path / f'jobs{jobs}.db'}"
        result = subprocess.run(
            [*TUNER, "tune", str(path), "--jobs", jobs, "--storage", storage],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert result.returncode == 0, result.stderr
        seen[jobs] = fingerprint(storage, "profile1-typical")
    finish(start_tuners(path, postgres_url))
    seen["2 processes"] = fingerprint(postgres_url, "profile1-typical")
    assert seen["1"] == seen["2"] == seen["2 processes"]
    assert [t[6] for t in seen["1"]] == [0, 0, 0, 0, 1, 1, 1]


def _complete(path: Path, at_least: int):
    """Whether the experiment's SQLite study holds `at_least` complete trials, read
    read-only with sqlite3: opening it with Optuna at every poll takes locks that can
    keep a loaded tuner from writing its trials."""
    db = Path(load_experiment(path).storage_url.removeprefix("sqlite:///"))

    def check():
        try:
            with contextlib.closing(sqlite3.connect(f"file:{db}?mode=ro", uri=True)) as conn:
                query = "SELECT count(*) FROM trials WHERE state = 'COMPLETE'"
                return conn.execute(query).fetchone()[0] >= at_least
        except sqlite3.OperationalError:  # not created yet, or locked for a moment
            return False

    return check


@pytest.mark.sumo
@pytest.mark.parametrize("interrupt", ["ctrl-c", "sigterm", "killed worker"])
def test_an_interrupted_tuner_tune_ends_with_the_trials_of_an_uninterrupted_one(
    tmp_path, write_experiment, default_ctrl_c, interrupt
):
    path = write_experiment(trials=5, horizon_s=LONG_HORIZON_S)
    whole = f"sqlite:///{tmp_path / 'whole.db'}"
    assert run_tuner("tune", path, "--storage", whole).returncode == 0
    proc = subprocess.Popen(
        [*TUNER, "tune", str(path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        wait_for(_complete(path, 1), what="a finished trial")
        if interrupt == "ctrl-c":
            os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C sends: the whole process group
        elif interrupt == "sigterm":
            os.kill(proc.pid, signal.SIGTERM)  # `kill PID`, a batch scheduler's time limit
        else:
            os.kill(worker_pids(proc.pid)[0], signal.SIGKILL)
        _, err = proc.communicate(timeout=300)
    finally:
        proc.kill()
    trials = trials_of(path)
    assert "FAIL" not in {t.state.name for t in trials} and "Traceback" not in err
    if interrupt != "killed worker":
        assert proc.returncode == 130 and "resume" in err.strip().splitlines()[-1], err
        claims = [t.user_attrs.get("claim") for t in trials if t.state.name == "RUNNING"]
        assert claims == [None] * len(claims), claims  # every claim released
        assert run_tuner("tune", path).returncode == 0
    else:
        assert proc.returncode == 0 and "killed" in err, err
    assert fingerprint(load_experiment(path).storage_url, "profile1-typical") == fingerprint(
        whole, "profile1-typical"
    )


def test_a_converged_study_stops_at_the_same_trial_whatever_the_workers(tmp_path):
    # the enqueued first trial, x = 3, is the toy's optimum: no later trial beats it,
    # so the study has converged at the first batch's end with PATIENCE trials after it
    # (27 of a cap of 40, past its minimum of 20)
    assert PATIENCE == 24 and minimum_trials(40) == 20
    settings = dataclasses.replace(NoisySearch().study, trials=40, stop="converged")
    runs = {}
    for jobs in (1, 2):
        url = f"sqlite:///{tmp_path / f'jobs{jobs}.db'}"
        outcome = run_search(NoisySearch(study=settings), url, jobs=jobs)
        assert outcome.converged and "27/40 trials, converged" in outcome.line()
        runs[jobs] = fingerprint(url)
    assert runs[1] == runs[2] and len(runs[1]) == 27
    again = run_search(NoisySearch(study=settings), url, jobs=2)  # resumed: nothing to add
    assert fingerprint(url) == runs[2] and again.converged
    whole_url = f"sqlite:///{tmp_path / 'whole.db'}"
    whole = run_search(NoisySearch(study=dataclasses.replace(settings, stop="trials")), whole_url)
    assert whole.complete == 40 and not whole.converged
    # the converged study is the whole one's first trials (bench_converged replays the rule
    # on them)
    assert fingerprint(whole_url)[:27] == runs[1]
