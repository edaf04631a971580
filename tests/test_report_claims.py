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


def scenario_table(*improvements_pct, scenarios=("1-1", "1-2")) -> pd.DataFrame:
    """A Table 5 of our improvements: one (delay, stops, queue) triple per scenario."""
    rows = [{"scenario": s, "paper_scenario": s, "delay_imp_pct": d, "stops_imp_pct": n,
             "queue_imp_pct": q} for s, (d, n, q) in zip(scenarios, improvements_pct)]  # fmt: skip
    return pd.DataFrame(rows)


def test_all_better_holds_only_if_ql_b_is_better_in_every_pair():
    better = scenario_table((30.0, 20.0, 40.0), (2.0, 1.0, 5.0))
    claim = claims.all_better(evidence(scenario_tables={"random": better}))
    assert claim.verdict is True and "not better in 0 of 6" in claim.numbers
    # the paper's own rows 1-1 and 1-2: stops -1 % in 1-2
    assert "not better in 1 of 6, worse in 1" in claim.text
    tied = scenario_table((30.0, 20.0, 40.0), (2.0, 0.0, 5.0))  # no improvement is not better
    claim = claims.all_better(evidence(scenario_tables={"random": tied}))
    assert claim.verdict is False and "not better in 1 of 6" in claim.numbers


def test_minor_street_holds_if_the_minor_street_saves_more_as_in_the_paper(monkeypatch):
    ev = evidence(table8=table8((8.0, 7.0, 9.0)))  # delay: major 2 %, minor 6 %, both arrivals
    claim = claims.minor_street(ev)
    assert claim.verdict is True and "major 3 % / minor 7 % random" in claim.text
    ev.table8.loc[0, "platoon_major_pct"] = 7.0  # platoon: the major street saves more
    claim = claims.minor_street(ev)
    assert claim.verdict is False and "platoon: major 7.0 %, minor 6.0 %" in claim.numbers
    # had the paper's platoon savings been larger on the major street, that would agree
    monkeypatch.setitem(pv.TABLE8_AVERAGE["platoon"]["delay_s"], "major", 9)
    assert claims.minor_street(ev).verdict is True


def test_platoon_smaller_holds_if_platoon_delay_improves_less(monkeypatch):
    smaller = evidence(table8=table8((8.0, 7.0, 9.0), (3.0, 3.0, 3.0)))
    claim = claims.platoon_smaller(smaller)
    assert claim.verdict is True and "paper: delay 6 % random, 3 % platoon" in claim.text
    claim = claims.platoon_smaller(evidence(table8=table8((3.0, 7.0, 9.0), (8.0, 3.0, 3.0))))
    assert claim.verdict is False and "delay 3.0 % random, 8.0 % platoon" in claim.numbers
    # had the paper's platoon improvement been the larger, a smaller one would contradict it
    monkeypatch.setitem(pv.TABLE8_AVERAGE["platoon"]["delay_s"], "overall", 9)
    assert claims.platoon_smaller(smaller).verdict is False


def test_optimum_fails_only_if_a_tuned_optimum_is_significantly_better():
    def vs_paper(*rows):  # (diff_mean, ci_low, ci_high): tuned minus the paper's delay
        return pd.DataFrame([{"profile": f"profile{k + 1}", "controller": "typical",
                              "diff_mean": d, "ci_low": lo, "ci_high": hi}
                             for k, (d, lo, hi) in enumerate(rows)])  # fmt: skip

    # lower but not significantly (the CI spans 0), and significantly higher
    claim = claims.optimum(evidence(vs_paper=vs_paper((-1.0, -3.0, 1.0), (2.0, 1.0, 3.0))))
    assert claim.verdict is True
    assert "in 1 of 2 studies (CI excludes 0 in 0; the paper's is significantly better in 1)" in (
        claim.numbers
    )
    claim = claims.optimum(evidence(vs_paper=vs_paper((-1.0, -3.0, 1.0), (-2.0, -3.0, -0.5))))
    assert claim.verdict is False and "CI excludes 0 in 1" in claim.numbers


def test_beta_same_holds_if_our_betas_are_within_10_pct_and_the_papers_one():
    def table4(*betas):
        return pd.DataFrame([{"profile": f"profile{k + 1}", "controller": "ql", "source": "tuned",
                              "beta": b} for k, b in enumerate(betas)])  # fmt: skip

    paper = {f"profile{k}": {"ql": {"beta": 2.5, "lb1": 55, "lb2": 10}} for k in (1, 2, 3)}
    claim = claims.beta_same(evidence(table4=table4(2.5, 2.6, 2.55), paper_params=paper))
    assert claim.verdict is True and "beta is the same (2.5)" in claim.text
    assert "(spread 4 % of the mean)" in claim.numbers  # 0.1 / 2.55
    claim = claims.beta_same(evidence(table4=table4(2.0, 3.0, 2.5), paper_params=paper))
    assert claim.verdict is False and "(spread 40 % of the mean)" in claim.numbers
    paper["profile3"]["ql"]["beta"] = 3.0  # the paper's betas differ: the claim is not its own
    claim = claims.beta_same(evidence(table4=table4(2.5, 2.6, 2.55), paper_params=paper))
    assert claim.verdict is False and "beta is the same (2.5, 3)" in claim.text


def test_queue_growth_holds_if_the_1_1_peak_is_at_least_twice_the_3_1_peak(monkeypatch):
    claim = claims.queue_growth(evidence(peaks_m={"1-1": 120.0, "3-1": 60.0}))  # just twice
    assert claim.verdict is True and "about 300 m against 65 m" in claim.text
    claim = claims.queue_growth(evidence(peaks_m={"1-1": 119.0, "3-1": 60.0}))
    assert claim.verdict is False and "119 m in 1-1, 60 m in 3-1" in claim.numbers
    # had the paper's two queues been alike, ours alike too would agree with it
    monkeypatch.setitem(pv.TEXT_TYPICAL_MINOR_QUEUE_M, "1-1", 100.0)
    assert claims.queue_growth(evidence(peaks_m={"1-1": 119.0, "3-1": 60.0})).verdict is True
