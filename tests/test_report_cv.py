"""tuner.report.cv: the estimator experiment beside the paper's Table 3, and the
penetration sweep."""

from __future__ import annotations

import pandas as pd
import pytest
from report_fakes import read, write_estimation

from tuner.report import paper_values as pv
from tuner.report.build import build_report

SWEEP = 'penetration_rates = [0.1, 0.5, 1.0]\nsweep_scenarios = ["1-1", "3-1"]'


def test_cv_section_with_estimation_and_sweep(fake, tmp_path):
    experiment = fake(sweep=SWEEP, estimation=True)
    write_estimation(tmp_path)
    path = build_report(experiment)
    out, text = path.parent, path.read_text()
    section = text.split("## Queue lengths from connected vehicles")[1].split("\n## ")[0]
    # (a) Table 3 beside the paper's, every column of the paper's table.
    t3 = read(out / "table3_estimators.csv")
    assert list(t3["rho"]) == [0.5, 0.6, 0.7, 0.8, 0.88, 0.985]
    for column in ["true_mean_veh"] + [
        f"est{i}_{part}" for i in (1, 2, 3) for part in ("mean_veh", "rmse_veh", "rmse_pct")
    ]:
        assert column in t3.columns and f"paper_{column}" in t3.columns
    paper = t3.set_index("rho")
    for rho, (true, means, rmses, pcts) in pv.TABLE3_ESTIMATORS.items():
        row = paper.loc[rho]
        assert row["paper_true_mean_veh"] == true
        assert [row[f"paper_est{i}_mean_veh"] for i in (1, 2, 3)] == list(means)
        assert [row[f"paper_est{i}_rmse_veh"] for i in (1, 2, 3)] == list(rmses)
        assert [row[f"paper_est{i}_rmse_pct"] for i in (1, 2, 3)] == list(pcts)
    assert paper.loc[0.5, "true_mean_veh"] == 6.0 and paper.loc[0.5, "cycles"] == 195
    for head in (
        "True QL",
        "Est. 1",
        "Est. 2",
        "Est. 3",
        "RMSE 1",
        "RMSE 2",
        "RMSE 3",
        "%RMSE 1",
        "%RMSE 2",
        "%RMSE 3",
    ):
        assert f"| {head} |" in section
    assert "| 0.985 | 195 | 21.00 (18.01) |" in section
    errors = read(out / "estimation_errors_vs_p.csv")
    assert list(errors["penetration"].unique()) == [0.1, 0.5, 1.0] and len(errors) == 18
    assert "![estimation.png](estimation.png)" in section and (out / "estimation.png").exists()
    # (b) The sweep: per scenario and arrival type, the rates then true queues.
    sweep = read(out / "penetration_sweep.csv")
    assert list(sweep["scenario"].unique()) == ["1-1", "3-1"]
    block = sweep[(sweep["scenario"] == "1-1") & (sweep["arrivals"] == "random")]
    assert list(block["estimator"]) == ["est2"] * 3 + ["true"]
    assert list(block["penetration"]) == [0.1, 0.5, 1.0, 1.0]
    for column in (
        "delay_imp_pct",
        "delay_imp_ci_low",
        "delay_imp_ci_high",
        "delay_p",
        "delay_loss",
        "delay_loss_ci_low",
        "stops_imp_pct",
        "queue_imp_pct",
    ):
        assert column in sweep.columns
    # The fake QL-B is 10 % better than typical with true queues, and 9 % worse than that
    # at p = 0.1: 0.9 x 1.09 = 0.981 of typical, a 1.9 % improvement.
    assert block["delay_imp_pct"].iloc[-1] == pytest.approx(10, abs=0.01)
    assert block["delay_imp_pct"].iloc[0] == pytest.approx(1.9, abs=0.01)
    assert block["delay_imp_pct"].is_monotonic_increasing
    assert (block["delay_loss"].iloc[:2] > 0).all() and block["delay_loss"].iloc[2] == 0
    assert "### QL control from CV estimates: the penetration sweep" in section
    assert "| 1-1 | random | est2 | 0.1 | 3 |" in section
    assert "| 1-1 | random | true queues | – | 3 |" in section
    assert "![penetration_sweep.png](penetration_sweep.png)" in section
    assert "penetration_sweep.csv" in text.split("## Summary")[0]  # listed in the header
    # The paper's claims about estimation, checked in the summary.
    assert "Est. 2 has the lowest RMSE" in text and "at p >= 50 %" in text
    assert "delay, QL-B from estimates minus from true queues: shown within the margin in" in text
    # Rebuilt from the same inputs: the same bytes.
    first = {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))}
    build_report(experiment)
    assert {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))} == first
    assert path.read_text() == text


def test_cv_section_without_estimation_or_sweep(fake):
    """An [estimation] section but no reports/estimation/, and no sweep in the
    experiment: the section says what to run, and the rest of the report is as before."""
    experiment = fake(estimation=True)
    path = build_report(experiment)
    text = path.read_text()
    section = text.split("## Queue lengths from connected vehicles")[1].split("\n## ")[0]
    assert "run `tuner estimation` first" in section
    assert "No penetration sweep in this experiment: set `robustness.penetration_rates`" in section
    assert not (path.parent / "table3_estimators.csv").exists()
    assert not (path.parent / "penetration_sweep.csv").exists()
    assert "| Est. 2 has the lowest RMSE of the three estimators at every rho" in text
    assert "**not testable here** | run `tuner estimation` first" in text


def test_cv_section_sweep_set_but_not_run(fake, tmp_path, monkeypatch):
    """Rates set but no sweep runs stored (an older stage): say to rerun the stage;
    Table 3 without the errors file still shows."""
    from tuner.stages import results as results_db

    experiment = fake(sweep=SWEEP, estimation=True)
    monkeypatch.setattr(
        results_db, "load_sweep", lambda e: pd.DataFrame(columns=list(results_db.SWEEP_COLUMNS))
    )
    write_estimation(tmp_path, with_errors=False)
    path = build_report(experiment)
    section = path.read_text().split("## Queue lengths from connected vehicles")[1]
    assert "No sweep runs stored yet: run `tuner robustness" in section
    assert "Errors against the penetration rate" not in section
    assert (path.parent / "table3_estimators.csv").exists()


def test_no_estimation_section_no_estimator_experiment(fake, tmp_path):
    """Without [estimation] the report neither reads reports/estimation/ (another
    experiment's, perhaps) nor checks the estimator claims."""
    experiment = fake(sweep=SWEEP)
    write_estimation(tmp_path)
    path = build_report(experiment)
    text = path.read_text()
    assert not (path.parent / "table3_estimators.csv").exists()
    assert not (path.parent / "estimation.png").exists()
    section = text.split("## Queue lengths from connected vehicles")[1].split("\n## ")[0]
    assert "Table 3" not in section and "Est. 2 has the lowest RMSE" not in text
    assert "tuner estimation" not in text
    assert "### QL control from CV estimates: the penetration sweep" in text
    assert "at p >= 50 %" in text  # the sweep's claim stays


def test_own_profile_with_a_sweep_gets_the_sweep_only(fake):
    experiment = fake(
        profiles=("own",), sweep='penetration_rates = [0.5, 1.0]\nsweep_scenarios = ["1-1"]'
    )
    text = build_report(experiment).read_text()
    section = text.split("## Queue lengths from connected vehicles")[1].split("\n## ")[0]
    assert "| 1-1 | random | est2 | 0.5 | 3 |" in section
    assert "Table 3" not in text and "paper's claim" not in text.lower()
