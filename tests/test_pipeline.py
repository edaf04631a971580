"""tuner.pipeline: `tuner run` on a tiny experiment writes every output under its
root and nowhere else, and a second run is a no-op that says each stage is done."""

import json

import optuna
import pytest

from tests.processes import TIMEOUT_S, killed_at_exit, run_tuner, start_tuner

pytestmark = pytest.mark.sumo

STUDIES = "\n".join(
    f'[[study]]\nprofile = "profile1"\ncontroller = "{c}"\npruner = "none"\n'
    for c in ("typical", "ql")
)


def run(experiment, root, cwd):
    result = run_tuner("run", experiment, "--root", root, "--jobs", "2", cwd=cwd)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def tree(folder) -> dict:
    return {
        str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()
    }


def test_run_writes_under_its_root_only_and_a_rerun_changes_nothing(tmp_path, write_experiment):
    experiment = write_experiment(
        studies=STUDIES,
        seeds=2,
        trials=2,
        horizon_s=300.0,
        name="tiny",
        robustness='seeds = { first = 10000, count = 1 }\narrivals = ["random"]',
        extra="[estimation]\nseeds = 1\nhorizon_s = 300.0",
    )
    root, cwd = tmp_path / "root", tmp_path / "cwd"
    root.mkdir()
    cwd.mkdir()

    first = run(experiment, root, cwd)
    assert "[1/4] tuning 2 of 2 studies" in first and "[3/4] queue-estimator" in first
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cwd", "root", "tiny.toml"]
    assert not list(cwd.iterdir())
    assert sorted(p.name for p in root.iterdir()) == ["reports", "results", "studies"]
    assert sorted(p.name for p in (root / "reports").iterdir()) == ["estimation", "tiny"]
    assert (root / "results" / "tiny" / "robustness.db").is_file()
    assert (root / "reports" / "tiny" / "report.md").is_file()
    assert (root / "reports" / "estimation" / "table3_estimators.csv").is_file()
    storage = f"sqlite:///{root / 'studies' / 'tiny.db'}"
    names = sorted(s.study_name for s in optuna.get_all_study_summaries(storage))
    assert names == ["profile1-ql", "profile1-typical"]
    before = tree(root)

    second = run(experiment, root, cwd)
    for line in (
        "[1/4] tuning: every study is complete",
        "[2/4] robustness: every run is stored",
        "[3/4] queue-estimator experiment: its tables are current",
        "[4/4] report",
    ):
        assert line in second, second
    after = tree(root)
    assert sorted(after) == sorted(before)
    unchanged = [name for name in before if not name.startswith("reports/tiny/")]
    assert {n: after[n] for n in unchanged} == {n: before[n] for n in unchanged}
    tables = [name for name in before if name.startswith("reports/tiny/") and name.endswith(".csv")]
    assert tables and {n: after[n] for n in tables} == {n: before[n] for n in tables}


def test_run_on_many_machines_waits_for_a_trial_running_elsewhere(
    tmp_path, write_experiment, postgres_url, dask_cluster, monkeypatch
):
    """`tuner run --storage postgresql://... --cluster ...` while another machine's
    worker (here a thread of this test, through Optuna as a worker would) still
    runs a trial of one study: the run waits for it, then freezes the complete
    studies, runs the stage on the cluster and reports from PostgreSQL."""
    import threading

    from tuner.experiment.file import load_experiment
    from tuner.stages import results, robustness, robustness_plan, tuning

    monkeypatch.setenv("TUNER_HEARTBEAT_S", "1")
    path = write_experiment(
        studies=STUDIES,
        seeds=2,
        trials=2,
        horizon_s=300.0,
        name="many",
        robustness='seeds = { first = 10000, count = 1 }\narrivals = ["random"]',
        defaults='parallel = "async"',  # the other machine's worker samples as Optuna's do
    )
    experiment = load_experiment(path, tmp_path)
    typical = experiment.study("profile1-typical")
    tuning.tune(experiment, only=typical.name, trials=1, storage=postgres_url)  # the paper's
    elsewhere = tuning.load_study(experiment, typical, postgres_url)
    go = threading.Event()

    def worker_elsewhere(trial):
        go.wait(timeout=300)
        return tuning.Objective(experiment, typical)(trial)

    remote = threading.Thread(
        target=elsewhere.optimize, args=(worker_elsewhere,), kwargs={"n_trials": 1}
    )
    remote.start()
    with open(tmp_path / "stderr.txt", "w") as stderr:
        run = start_tuner(
            "run",
            path,
            "--root",
            tmp_path,
            "--jobs",
            "1",
            "--storage",
            postgres_url,
            "--cluster",
            dask_cluster.scheduler_address,
            stderr=stderr,
        )
        try:
            with killed_at_exit(run):  # and so the lines end, should it hang
                lines = []
                for line in run.stdout:
                    lines.append(line)
                    if "waiting for trials of profile1-typical running elsewhere" in line:
                        assert not (tmp_path / "results").exists()  # no stage before it is done
                        go.set()
                run.wait(timeout=TIMEOUT_S)
        finally:
            go.set()
            remote.join()
    assert run.returncode == 0, (tmp_path / "stderr.txt").read_text()[-2000:]
    out = "".join(lines)
    assert "[1/3] waiting for trials of profile1-typical running elsewhere" in out, out
    assert f"[2/3] robustness stage on {dask_cluster.scheduler_address}" in out, out
    assert (tmp_path / "reports" / "many" / "report.md").is_file()
    assert not (tmp_path / "studies").exists()  # the studies are in PostgreSQL only
    assert tuning.is_complete(experiment, typical, postgres_url)
    frozen = robustness_plan.frozen_params(experiment, "best", postgres_url)
    assert json.loads(results.read_meta(results.results_path(experiment))["frozen"]) == frozen
    assert robustness.is_complete(experiment, "best", postgres_url)
