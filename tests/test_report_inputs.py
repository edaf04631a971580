"""tuner.report.inputs: every input gathered once, nothing simulated."""

from __future__ import annotations

import pytest

from tuner.report import inputs as ri
from tuner.report.build import build_report
from tuner.stages import results as results_db


def test_saturation_flow_is_read_never_simulated(fake, monkeypatch):
    """The report shows what the robustness stage stored, and says so when nothing is."""
    import tuner.simulation.probes

    def simulate(*args, **kwargs):
        raise AssertionError("the report simulated the saturation flow")

    monkeypatch.setattr(tuner.simulation.probes, "measure_saturation_flow", simulate)
    experiment = fake(profiles=("profile1",))
    monkeypatch.setattr(results_db, "saturation_flow_veh_h", lambda e: 2345.0)
    assert ri.gather(experiment).saturation_flow_veh_h == 2345.0
    text = build_report(experiment).read_text()
    assert "| Saturation flow | 2,345 veh/h per lane, measured" in text
    monkeypatch.setattr(results_db, "saturation_flow_veh_h", lambda e: None)
    assert ri.gather(experiment).saturation_flow_veh_h is None


def test_the_shipped_scores_in_both_evaluation_areas_reach_the_report(fake):
    experiment = fake(profiles=("profile1",))  # on the calibrated intersection
    gathered = ri.gather(experiment)
    assert list(gathered.area_scores) == ["route"]
    assert len(gathered.area_scores["route"]) == len(gathered.scores)
    text = build_report(experiment).read_text()
    assert "#### Table 6 in each evaluation area" in text
    assert "| Median |error|, `subject` | Median |error|, `route` |" in text


def test_each_run_is_read_once(fake, monkeypatch):
    """Figs. 7 and 9 and the scenario 1-1 section share scenario 1-1's platoon runs."""
    experiment = fake(profiles=("profile1",))
    calls = []
    load_run = results_db.load_run

    def counted(*args):
        calls.append(args[1:6])
        return load_run(*args)

    monkeypatch.setattr(results_db, "load_run", counted)
    gathered = ri.gather(experiment)
    assert len(calls) == len(set(calls)) == 2 * 2 * 3  # 1-1: arrivals x controllers x seeds
    assert {c[1] for c in calls} == {"1-1"}
    assert set(gathered.cycles_1_1) == {
        (a, c) for a in ("random", "platoon") for c in ("typical", "ql")
    }
    case = next(c for c in gathered.figure_runs if c.label == "1-1")
    assert case.seeds == (10000, 10001, 10002) and len(case.runs["ql"]) == 3
    missing = next(c for c in gathered.figure_runs if c.label == "3-1")
    assert missing.profile is None and missing.seeds == ()


def test_profiles_split_by_paper_values(fake):
    gathered = ri.gather(fake(profiles=("profile1", "own")))
    assert gathered.paper_profiles == ("profile1",)
    assert gathered.own_profiles == ("main-and-5th",)
    assert set(gathered.paper_optimum) == {"profile1", "profile2", "profile3"}
    own = next(c for c in gathered.figure_runs if c.profile == "main-and-5th")
    assert (own.scenario, own.arrivals, own.paper_figures) == ("2-0", "random", None)


def test_scores_are_read_with_numbers(tmp_path):
    (tmp_path / "x.scores.csv").write_text(
        "role,label,observed,simulated,ci_low,ci_high,"
        "error_pct,weight\ncalibration,1-1,2,,x,3,1.5,1\n"
    )
    (row,) = ri.load_scores(tmp_path / "x.toml", {"scores": "x.scores.csv"})
    assert row["area"] == "subject"  # written before the evaluation area was recorded
    assert row["observed"] == 2.0 and row["weight"] == 1.0 and row["error_pct"] == 1.5
    assert row["simulated"] != row["simulated"] and row["ci_low"] != row["ci_low"]  # NaN
    assert ri.load_scores(tmp_path / "x.toml", {}) is None
    assert ri.load_scores(tmp_path / "x.toml", {"scores": "absent.csv"}) is None


@pytest.mark.parametrize(
    "perturbed, expected", [(["best"], "best"), (["paper"], "paper"), ([], "best")]
)
def test_main_source(perturbed, expected):
    import pandas as pd

    rows = [{"scenario": "1-0", "params_source": "paper"}]
    rows += [{"scenario": "1-1", "params_source": s} for s in perturbed]
    assert ri.main_source(pd.DataFrame(rows)) == expected
