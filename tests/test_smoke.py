"""The smoke experiment end to end, as `make test` runs it: tune, robustness,
report, then a rerun that only rebuilds the report."""

import shutil
import sqlite3
from pathlib import Path

import optuna
import pytest

from tests.processes import run_tuner

ROOT = Path(__file__).resolve().parents[1]

# One worker runs them all (`pytest -n`, --dist loadgroup): the experiment runs once.
pytestmark = [pytest.mark.sumo, pytest.mark.xdist_group("smoke")]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """studies/smoke.toml copied into a fresh tree, run once with `tuner run`."""
    root = tmp_path_factory.mktemp("smoke")
    (root / "studies").mkdir()
    shutil.copy(ROOT / "studies" / "smoke.toml", root / "studies" / "smoke.toml")
    first = run_smoke(root)
    return root, first


def run_smoke(root):
    result = run_tuner("run", "studies/smoke.toml", "--jobs", "2", cwd=root)
    assert result.returncode == 0, result.stderr[-2000:]
    return result


def test_studies_are_in_the_sqlite_file(smoke):
    root, _ = smoke
    storage = f"sqlite:///{root / 'studies' / 'smoke.db'}"
    names = sorted(s.study_name for s in optuna.get_all_study_summaries(storage))
    assert names == ["profile1-ql", "profile1-typical"]
    for name in names:
        study = optuna.load_study(study_name=name, storage=storage)
        states = [t.state for t in study.trials]
        assert states.count(optuna.trial.TrialState.COMPLETE) >= 4
        assert optuna.trial.TrialState.RUNNING not in states
        assert any(t.user_attrs.get("paper") for t in study.trials)


def test_robustness_table_has_every_run(smoke):
    root, _ = smoke
    with sqlite3.connect(root / "results" / "smoke" / "robustness.db") as conn:
        rows = conn.execute(
            "SELECT scenario, arrivals, controller, COUNT(DISTINCT seed) FROM runs "
            "WHERE street = 'overall' AND params_source = 'best' "
            "GROUP BY scenario, arrivals, controller"
        ).fetchall()
    scenarios = {r[0] for r in rows}
    assert scenarios == {"1-0", "1-1", "1-2", "1-3", "1-4"}
    assert len(rows) == 5 * 2 * 2 and all(r[3] == 2 for r in rows)


def test_report_has_its_tables_and_figures(smoke):
    root, _ = smoke
    report = root / "reports" / "smoke"
    text = (report / "report.md").read_text()
    for title in ("Table 4", "Table 5", "Table 6", "Table 8"):
        assert title in text
    for csv in (
        "table4_optimum.csv",
        "table5_random.csv",
        "table6_platoon.csv",
        "table8_average.csv",
    ):
        assert (report / csv).stat().st_size > 0
    figures = sorted(p.name for p in report.glob("*.png"))
    assert "tuning_convergence.png" in figures and "fig9_greens_1-1.png" in figures
    for name in figures:
        assert f"({name})" in text  # every figure is linked from the report


def test_rerun_only_rebuilds_the_report(smoke):
    root, _ = smoke
    tables = {p.name: p.read_bytes() for p in (root / "reports" / "smoke").glob("*.csv")}
    second = run_smoke(root)
    assert "every study is complete" in second.stdout
    assert "every run is stored" in second.stdout
    assert tables == {p.name: p.read_bytes() for p in (root / "reports" / "smoke").glob("*.csv")}
