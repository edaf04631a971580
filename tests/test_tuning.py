"""tuner.tuning: studies that create, resume, prune, survive killed workers and run in parallel.

Studies here run on a 10-minute horizon (about 0.1 s a simulation; 20 minutes
where a test acts on a running trial) with 6-8 training seeds, so the whole file
takes about a minute on 2 cores.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import optuna
import pytest

from tuner import tuning
from tuner.cli import main
from tuner.errors import InputError
from tuner.evaluation import evaluate
from tuner.experiment import load_experiment
from tuner.network import Demand

TUNER = [sys.executable, "-m", "tuner.cli"]
# Tests that act on a trial seen running use 20-minute runs: a trial then lasts
# seconds, so it is still running when the test acts (with 10-minute runs a
# trial could finish between two polls and the next ones with it).
LONG_TRIAL_HORIZON_S = 1200.0
ROOT = Path(__file__).resolve().parent.parent

# A 2 x 2 grid around the paper's profile 1 optimum (75, 15): (10, 5) is worse
# than (75, 15) on every early seed, so the Wilcoxon test prunes it after 4.
GRID_SPACE = "{ gmax1 = [10, 75, 65], gmax2 = [5, 15, 10] }"
TPE_SPACE = "{ gmax1 = [20, 120, 1], gmax2 = [5, 60, 1] }"
QL_SPACE = "{ beta = [0.5, 8.0], lb1 = [10, 120, 1], lb2 = [5, 60, 1] }"


def write_experiment(
    tmp_path: Path,
    *,
    studies: str | None = None,
    seeds: int = 6,
    trials: int = 6,
    horizon_s: float = 600.0,
    typical_space: str = TPE_SPACE,
    name: str = "exp",
) -> Path:
    """An experiment file in tmp_path (the paper's scenarios, found by absolute path)."""
    if studies is None:
        studies = '[[study]]\nprofile = "profile1"\ncontroller = "typical"\n'
    path = tmp_path / f"{name}.toml"
    path.write_text(
        f'name = "{name}"\n'
        f'intersection = "{ROOT / "scenarios" / "intersections" / "hcm.toml"}"\n'
        f"horizon_s = {horizon_s}\n"
        f"training_seeds = {{ count = {seeds} }}\n"
        "[defaults]\n"
        f"trials = {trials}\n"
        f"space.typical = {typical_space}\n"
        f"space.ql = {QL_SPACE}\n"
        f"{studies}\n"
        "[robustness]\n"
        "seeds = { first = 10000, count = 2 }\n"
    )
    return path


@pytest.fixture(autouse=True)
def fast_heartbeat(monkeypatch):
    """Dead workers' trials go stale after 6 s instead of 30 s."""
    monkeypatch.setenv("TUNER_HEARTBEAT_S", "2")


def trials_of(path: Path, name: str = "profile1-typical") -> list[optuna.trial.FrozenTrial]:
    experiment = load_experiment(path)
    return tuning.load_study(experiment, name).get_trials()


def run_cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*TUNER, *args], capture_output=True, text=True, timeout=timeout, cwd=ROOT
    )


def assert_accounted_for(trials, target: int) -> None:
    """`target` COMPLETE trials, none RUNNING or WAITING, every FAIL retried with its params."""
    states = optuna.trial.TrialState
    assert [t.number for t in trials] == list(range(len(trials)))
    assert sum(t.state == states.COMPLETE for t in trials) == target
    assert not [t for t in trials if t.state in (states.RUNNING, states.WAITING)]
    for failed in (t for t in trials if t.state == states.FAIL):
        retries = [
            t for t in trials
            if failed.number in t.system_attrs.get("retry_history", [])
            and t.state == states.COMPLETE
        ]  # fmt: skip
        assert retries, f"trial {failed.number} failed and was never retried"
        assert retries[-1].params == failed.params


def wait_for(predicate, timeout: float = 180.0, what: str = "condition"):
    # generous: a poll and the tuner can wait on each other's SQLite lock (60 s timeout)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}")


def mid_trial(path: Path, done: int):
    """True once `done` trials finished and another has run at least one seed."""

    def check():
        try:
            trials = trials_of(path)
        except InputError:
            return False
        states = optuna.trial.TrialState
        complete = sum(t.state == states.COMPLETE for t in trials)
        running = [
            t for t in trials if t.state == states.RUNNING and t.user_attrs.get("simulations", 0)
        ]
        return complete >= done and bool(running)

    return check


def worker_pids(parent: int) -> list[int]:
    """The parent's multiprocessing workers (not its resource tracker)."""
    children = Path(f"/proc/{parent}/task/{parent}/children").read_text().split()
    pids = []
    for pid in children:
        try:
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
        except FileNotFoundError:
            continue
        if b"spawn_main" in cmdline:
            pids.append(int(pid))
    return pids


# ---------------------------------------------------------------- bad input


def check_error(capsys, argv, *needles: str) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("tuner: error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in err, err
    return err


@pytest.mark.parametrize(
    "change, needle",
    [
        (('profile = "profile1"', 'profile = "profile9"'), "profile"),
        (('controller = "typical"', 'controller = "fancy"'), "controller"),
        (("gmax1 = [20, 120, 1]", "gmax1 = [120, 20, 1]"), "inverted range"),
        (('controller = "typical"', 'controller = "typical"\nsampler = "cma"'), "sampler"),
        (('controller = "typical"', 'controller = "typical"\npruner = "median"'), "pruner"),
        (("count = 6", "count = 3"), "training seeds"),
        (("gmax2 = [5, 60, 1]", "gmax2 = [2, 60, 1]"), "min green"),
        (('controller = "typical"', 'controller = "ql"\nsampler = "grid"'), "needs a step"),
        (("horizon_s = 600.0", "horizon_s = true"), "horizon_s: must be a number > 0, got True"),
    ],
)
def test_bad_experiment_is_one_line_exit_2(tmp_path, capsys, change, needle):
    path = write_experiment(tmp_path)
    path.write_text(path.read_text().replace(*change))
    check_error(capsys, ["tune", str(path)], needle)
    assert not path.with_suffix(".db").exists()


def test_bad_arguments_are_one_line_exit_2(tmp_path, capsys):
    path = write_experiment(tmp_path)
    check_error(capsys, ["tune", str(path), "--storage", "sqlite:////nonexistent/dir/x.db"],
                "--storage", "/nonexistent/dir")  # fmt: skip
    check_error(capsys, ["tune", str(path), "--storage", "nosuchdb://x"], "--storage")
    check_error(capsys, ["tune", str(path), "--only", "profile7-ql"], "--only", "profile7-ql")
    check_error(capsys, ["tune", str(path), "--jobs", "0"], "--jobs")
    check_error(capsys, ["tune", str(path), "--trials", "0"], "--trials")
    assert not path.with_suffix(".db").exists()


def test_unwritable_storage_via_real_cli(tmp_path):
    path = write_experiment(tmp_path)
    out = run_cli("tune", str(path), "--storage", "sqlite:////nonexistent/dir/x.db")
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "--storage" in out.stderr, out.stderr


def test_missing_study_helpers_raise_input_error(tmp_path):
    experiment = load_experiment(write_experiment(tmp_path))
    study = experiment.studies[0]
    with pytest.raises(InputError, match="run `tuner tune"):
        tuning.load_study(experiment, study)
    assert not tuning.is_complete(experiment, study)
    assert not Path(experiment.storage_url.removeprefix("sqlite:///")).exists()
    tuning._create(tuning.ControllerSearch(experiment, study), experiment.storage_url)  # empty
    with pytest.raises(InputError, match="no complete trial"):
        tuning.best_params(experiment, study)


# ---------------------------------------------------------------- tuning


@pytest.mark.sumo
def test_grid_study_prunes_and_enqueues_the_paper_trial(tmp_path, capsys):
    path = write_experiment(
        tmp_path, typical_space=GRID_SPACE, seeds=8,
        studies='[[study]]\nprofile = "profile1"\ncontroller = "typical"\nsampler = "grid"\n',
    )  # fmt: skip
    assert main(["tune", str(path)]) == 0
    out = capsys.readouterr().out
    assert "profile1-typical: 4/4 trials" in out  # 6 asked for, capped at the 2 x 2 grid
    experiment = load_experiment(path)
    study = experiment.studies[0]
    optuna_study = tuning.load_study(experiment, study)
    trials = optuna_study.get_trials()
    assert_accounted_for(trials, 4)
    assert sorted((t.params["gmax1"], t.params["gmax2"]) for t in trials) == [
        (10, 5), (10, 15), (75, 5), (75, 15),
    ]  # fmt: skip

    paper = [t for t in trials if t.user_attrs.get("paper")]
    assert len(paper) == 1 and paper[0].number == 0
    assert paper[0].params == {"gmax1": 75, "gmax2": 15}

    pruned = [t for t in trials if t.user_attrs["pruned"]]
    assert pruned, "the grid's bad corner (10, 5) should be pruned"
    for t in pruned:
        assert t.user_attrs["simulations"] < len(study.training_seeds)
        assert t.value == pytest.approx(sum(t.user_attrs["delay_s"]) / len(t.user_attrs["delay_s"]))
        assert t.value > paper[0].value
    worst = next(t for t in trials if t.params == {"gmax1": 10, "gmax2": 5})
    assert worst.user_attrs["pruned"]

    for t in trials:
        n = t.user_attrs["simulations"]
        assert len(t.user_attrs["delay_s"]) == len(t.user_attrs["stops"]) == n
        assert len(t.user_attrs["queue_m"]) == n and t.user_attrs["wall_s"] > 0
        assert t.user_attrs["seeds"] == list(study.training_seeds[:n])
        assert sorted(t.intermediate_values) == list(range(n))
    assert tuning.simulations_used(optuna_study) == sum(t.user_attrs["simulations"] for t in trials)
    assert tuning.simulations_used(optuna_study) < 4 * len(study.training_seeds)

    best = tuning.best_params(experiment, study)
    full = [t for t in trials if not t.user_attrs["pruned"]]
    assert best == min(full, key=lambda t: t.value).params
    assert tuning.is_complete(experiment, study)

    # The stored delay is what a fresh evaluation in this process gives (common seeds).
    demand = Demand(study.profile, "random", 1.0, 1.0, experiment.horizon_s)
    again = evaluate(experiment.intersection, demand, "typical", paper[0].params, 3)
    assert again.overall.delay_s == pytest.approx(paper[0].user_attrs["delay_s"][3])

    # Resuming a finished study adds nothing, and never a second paper trial.
    assert main(["tune", str(path)]) == 0
    assert len(tuning.load_study(experiment, study).get_trials()) == 4


@pytest.mark.sumo
def test_resume_tops_up_and_a_changed_study_is_refused(tmp_path, capsys):
    path = write_experiment(tmp_path, trials=3)
    assert main(["tune", str(path)]) == 0
    first = trials_of(path)
    assert len(first) == 3 and first[0].user_attrs["paper"]
    assert main(["tune", str(path), "--trials", "5"]) == 0
    second = trials_of(path)
    assert_accounted_for(second, 5)
    assert [(t.params, t.value) for t in second[:3]] == [(t.params, t.value) for t in first]
    assert sum(bool(t.user_attrs.get("paper")) for t in second) == 1
    assert len({tuple(t.params.values()) for t in second}) == 5
    capsys.readouterr()

    path.write_text(path.read_text().replace("count = 6", "count = 7"))
    check_error(capsys, ["tune", str(path)], "different settings", "training_seeds")


@pytest.mark.sumo
def test_killed_worker_is_retried_in_the_same_run(tmp_path):
    path = write_experiment(tmp_path, trials=5, horizon_s=LONG_TRIAL_HORIZON_S)
    proc = subprocess.Popen(
        [*TUNER, "tune", str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        cwd=ROOT,
    )  # fmt: skip
    try:
        wait_for(mid_trial(path, 2), what="two finished trials and a third running")
        (pid,) = worker_pids(proc.pid)
        os.kill(pid, signal.SIGKILL)
        out, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert "killed" in err and "Traceback" not in err
    trials = trials_of(path)
    assert_accounted_for(trials, 5)
    assert sum(t.state == optuna.trial.TrialState.FAIL for t in trials) == 1


@pytest.mark.sumo
def test_killed_run_resumes_with_every_trial_accounted_for(tmp_path):
    path = write_experiment(tmp_path, trials=5, horizon_s=LONG_TRIAL_HORIZON_S)
    proc = subprocess.Popen(
        [*TUNER, "tune", str(path)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        cwd=ROOT, start_new_session=True,
    )  # fmt: skip
    try:
        wait_for(mid_trial(path, 2), what="two finished trials and a third running")
        before = {t.number: t.value for t in trials_of(path) if t.value is not None}
        os.killpg(proc.pid, signal.SIGKILL)  # the tuner and its worker, mid-trial
        proc.wait(timeout=10)
    finally:
        proc.kill()
    time.sleep(0.5)
    states = [t.state for t in trials_of(path)]
    assert optuna.trial.TrialState.RUNNING in states

    out = run_cli("tune", str(path))
    assert out.returncode == 0, out.stderr
    trials = trials_of(path)
    assert_accounted_for(trials, 5)
    assert sum(t.state == optuna.trial.TrialState.FAIL for t in trials) == 1
    assert all(trials[n].value == value for n, value in before.items())  # none lost
    assert sum(bool(t.user_attrs.get("paper")) for t in trials) == 1


@pytest.mark.sumo
def test_ctrl_c_leaves_a_resumable_study(tmp_path, default_ctrl_c):
    path = write_experiment(tmp_path, trials=4, horizon_s=LONG_TRIAL_HORIZON_S)
    proc = subprocess.Popen(
        [*TUNER, "tune", str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        cwd=ROOT, start_new_session=True,
    )  # fmt: skip
    try:
        wait_for(mid_trial(path, 1), what="a finished trial and a second running")
        os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C sends: the whole process group
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    assert "resume" in err and "Traceback" not in err
    interrupted = [t for t in trials_of(path) if t.user_attrs.get("interrupted")]
    assert interrupted and interrupted[0].state == optuna.trial.TrialState.FAIL

    out = run_cli("tune", str(path))
    assert out.returncode == 0, out.stderr
    assert_accounted_for(trials_of(path), 4)


@pytest.mark.sumo
def test_two_jobs_share_the_storage(tmp_path):
    studies = '[[study]]\nprofile = "profile1"\ncontroller = "ql"\nsampler = "random"\n'
    path = write_experiment(tmp_path, studies=studies, trials=6)
    out = run_cli("tune", str(path), "--jobs", "2")
    assert out.returncode == 0, out.stderr
    assert "locked" not in out.stderr and "Traceback" not in out.stderr
    assert "profile1-ql: 6/6 trials" in out.stdout
    trials = trials_of(path, "profile1-ql")
    assert_accounted_for(trials, 6)
    assert not [t for t in trials if t.state == optuna.trial.TrialState.FAIL]
    assert len({tuple(t.params.values()) for t in trials}) == 6  # workers sample apart
    assert sum(bool(t.user_attrs.get("paper")) for t in trials) == 1
    # Both workers ran trials at the same time.
    spans = sorted((t.datetime_start, t.datetime_complete) for t in trials)
    assert any(b[0] < a[1] for a, b in zip(spans, spans[1:]))

    listed = subprocess.run(
        [str(Path(sys.executable).with_name("optuna")), "studies", "--storage",
         f"sqlite:///{path.with_suffix('.db')}", "-f", "value"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert listed.returncode == 0 and "profile1-ql" in listed.stdout, listed.stderr
