"""tuner.report.claims: each of the paper's claims, its side read from tuner.report.paper_values."""

from __future__ import annotations

import pandas as pd

from tuner.report import claims
from tuner.report import paper_values as pv
from tuner.report.build import build_report


def evidence(**tables) -> claims.Evidence:
    empty = pd.DataFrame()
    found = {"scenario_tables": {}, "table8": empty, "table4": empty, "vs_paper": empty,
             "max_outs": empty, "peaks_m": {}, "paper_params": {}}  # fmt: skip
    return claims.Evidence(**{**found, **tables})


def table8(random_overall, platoon_overall=(3.0, 3.0, 3.0)) -> pd.DataFrame:
    rows = []
    for k, measure in enumerate(pv.MEASURES):
        row = {"measure": measure}
        for arrivals, values in (("random", random_overall), ("platoon", platoon_overall)):
            row[f"{arrivals}_overall_pct"] = values[k]
            row[f"{arrivals}_major_pct"], row[f"{arrivals}_minor_pct"] = 2.0, 6.0
        rows.append(row)
    return pd.DataFrame(rows)


def test_abstract_claim_follows_the_papers_table8(monkeypatch):
    ev = evidence(table8=table8((8.0, 7.0, 9.0)))
    claim = claims.abstract(ev, "random")
    assert claim.verdict is True
    assert "paper 6 %, 9 %, 10 %" in claim.text and "ours 8.0 %, 7.0 %, 9.0 %" in claim.numbers
    # Had the paper found QL-B worse on delay, our improvement would contradict it.
    monkeypatch.setitem(pv.TABLE8_AVERAGE["random"]["delay_s"], "overall", -6)
    claim = claims.abstract(ev, "random")
    assert claim.verdict is False and "paper -6 %, 9 %, 10 %" in claim.text


def test_largest_improvement_is_looked_for_where_the_paper_has_it(monkeypatch):
    table = pd.DataFrame({"scenario": ["1-1", "2-3", "3-1"], "paper_scenario": ["1-1", "2-3",
                          "3-1"], "delay_imp_pct": [30.0, 12.0, 5.0]})  # fmt: skip
    ev = evidence(scenario_tables={"random": table})
    claim = claims.largest(ev)
    assert claim.verdict is True and "scenario 1-1" in claim.text and "45 %" in claim.text
    row = pv.TABLE5_RANDOM["2-3"]
    monkeypatch.setitem(pv.TABLE5_RANDOM, "2-3", ((row[0][0], row[0][1], 60), *row[1:]))
    claim = claims.largest(ev)
    assert claim.verdict is False and "scenario 2-3" in claim.text and "60 %" in claim.text


def test_gmax_gap_is_measured_against_the_papers_largest():
    t4 = pd.DataFrame([
        {"profile": "profile1", "controller": "typical", "source": "tuned", "gmax1": 70.0,
         "gmax2": 20.0, "beta": float("nan"), "lb1": float("nan"), "lb2": float("nan")},
        {"profile": "profile1", "controller": "ql", "source": "tuned", "gmax1": float("nan"),
         "gmax2": float("nan"), "beta": 2.0, "lb1": 55.0, "lb2": 10.0},
    ])  # fmt: skip
    paper = {"profile1": {"typical": {"gmax1": 75, "gmax2": 15},
                          "ql": {"beta": 2.5, "lb1": 55, "lb2": 10}}}  # fmt: skip
    claim = claims.gmax_close_lb(evidence(table4=t4, paper_params=paper))
    assert claim.verdict is True and "largest gap: 20 s" in claim.text  # ours: 15 s
    paper["profile1"]["typical"]["gmax1"] = 65  # the paper's largest gap: 10 s
    claim = claims.gmax_close_lb(evidence(table4=t4, paper_params=paper))
    assert claim.verdict is False and "largest gap: 10 s" in claim.text


def test_estimator_claims_use_the_papers_table3(monkeypatch):
    t3 = pd.DataFrame([{"rho": 0.5, "true_mean_veh": 6.0, "est1_rmse_veh": 1.5,
                        "est2_rmse_veh": 0.9, "est3_rmse_veh": 1.4, "est2_rmse_pct": 15.0}])
    best, rmse = claims.estimators(evidence(table3=t3))
    assert best.verdict is True and rmse.verdict is True
    assert "12 % to 19 %" in rmse.text
    # A paper whose Est. 2 is within 14 % everywhere, and whose Est. 1 is best at rho 0.5.
    for rho, (true, means, rmses, pcts) in list(pv.TABLE3_ESTIMATORS.items()):
        monkeypatch.setitem(pv.TABLE3_ESTIMATORS, rho, (true, means, (0.1, *rmses[1:]),
                                                        (pcts[0], 10, pcts[2])))  # fmt: skip
    best, rmse = claims.estimators(evidence(table3=t3))
    assert best.verdict is False and rmse.verdict is False
    assert "10 % to 10 %" in rmse.text


def test_max_outs_claim_follows_the_papers_counts(monkeypatch):
    mo = pd.DataFrame([{"profile": "profile1", "scenario": "1-1", "arrivals": a, "street": s,
                        "typical": t} for a in ("random", "platoon")
                       for s, t in (("major", 4.0), ("minor", 12.0))])  # fmt: skip
    claim = claims.max_outs_minor(evidence(max_outs=mo))
    assert claim.verdict is True and "major 17 / minor 30 random" in claim.text
    monkeypatch.setitem(pv.TEXT_MAX_OUTS, ("1-1", "random"), {"major": 30, "minor": 17})
    claim = claims.max_outs_minor(evidence(max_outs=mo))
    assert claim.verdict is False and "major 30 / minor 17 random" in claim.text


def test_the_report_prints_the_papers_side_from_paper_values(fake, monkeypatch):
    experiment = fake()
    text = build_report(experiment).read_text()
    assert "(random arrivals; paper 6 %, 9 %, 10 %) | **holds** |" in text
    monkeypatch.setitem(pv.TABLE8_AVERAGE["random"]["stops"], "overall", -9)
    text = build_report(experiment).read_text()
    assert "(random arrivals; paper 6 %, -9 %, 10 %) | **does not hold** |" in text


def test_a_measure_with_no_numbers_is_shown_as_a_dash(fake, monkeypatch):
    """Typical control delays no random-arrival vehicle (QL-B some): no delay
    improvement can be computed (NaN), and the claim about the largest says so."""
    from tuner.stages import results as results_db

    experiment = fake()
    results = results_db.load_results(experiment)
    typical_random = (results["arrivals"] == "random") & (results["controller"] == "typical")
    results.loc[typical_random, "delay_s"] = 0.0
    monkeypatch.setattr(results_db, "load_results", lambda e: results.copy())
    text = build_report(experiment).read_text()
    claim = next(line for line in text.splitlines() if "largest delay improvement" in line)
    assert "not testable here" in claim and "–" in claim


def test_claims_that_need_what_is_absent_are_left_out_or_not_testable():
    found = claims.check(evidence(), estimation=False)
    assert [c.verdict for c in found] == [None, None]  # largest, cv_ignorable
    assert len(claims.check(evidence(), estimation=True)) == 3
