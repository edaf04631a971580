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


def scenario_table(imp_pct, p_holm, n=4) -> pd.DataFrame:
    """A Table 5 of len(imp_pct) scenarios, every measure with these improvements and
    Holm-adjusted p (the raw p 0.01 everywhere: it must not count)."""
    table = pd.DataFrame({"scenario": [f"1-{k + 1}" for k in range(len(imp_pct))],
                          "paper_scenario": [f"1-{k + 1}" for k in range(len(imp_pct))],
                          "n": n})  # fmt: skip
    for measure in pv.MEASURES:
        short = {"delay_s": "delay", "stops": "stops", "queue_m": "queue"}[measure]
        table[f"{short}_imp_pct"], table[f"{short}_p_holm"] = imp_pct, p_holm
        table[f"{short}_p"] = 0.01
    return table


def test_all_better_counts_only_significant_cells():
    holds = claims.all_better(evidence(scenario_tables={"random": scenario_table(
        [5.0, 3.0], [0.01, 0.04])}))  # fmt: skip
    assert holds.verdict is True and "significantly better (Holm-adjusted p < 0.05) in 6 of 6" \
        in holds.numbers
    # Better in sign everywhere, raw p 0.01, but not once adjusted: not testable, with
    # the sign count beside.
    open_ = claims.all_better(evidence(scenario_tables={"random": scenario_table(
        [5.0, 0.007], [0.01, 0.2])}))  # fmt: skip
    assert open_.verdict is None and open_.verdict_text == "**not testable with 4 seeds**"
    assert "in 3 of 6" in open_.numbers and "its mean is lower in 6 of 6" in open_.numbers
    fails = claims.all_better(evidence(scenario_tables={"random": scenario_table(
        [5.0, -3.0], [0.5, 0.01])}))  # fmt: skip
    assert fails.verdict is False and "significantly worse in 3" in fails.numbers


def vs_paper(*intervals, controller="typical", margin_s=0.3, n=4) -> pd.DataFrame:
    """tables.tuned_vs_paper rows, one per (eq_ci_low, eq_ci_high): tuned - paper."""
    return pd.DataFrame([{"profile": f"profile{k + 1}", "controller": controller, "n": n,
                          "diff_mean": (low + high) / 2, "margin_s": margin_s, "eq_ci_low": low,
                          "eq_ci_high": high, "tost_p": 0.5}
                         for k, (low, high) in enumerate(intervals)])  # fmt: skip


def test_optimum_holds_only_where_the_seeds_show_it():
    # The tuned optimum shown no better than the paper's by more than 0.3 s, in both
    # studies (the second is worse: that does not contradict the paper).
    claim = claims.optimum(evidence(vs_paper=vs_paper((-0.2, 0.1), (0.5, 1.0))))
    assert claim.verdict is True and "more than 2 % of it" in claim.text
    assert "shown within the margin in 2 of 2 studies" in claim.numbers
    # A tuned optimum shown better by more than the margin: 0.5 to 0.8 s.
    claim = claims.optimum(evidence(vs_paper=vs_paper((-0.2, 0.1), (-0.8, -0.5))))
    assert claim.verdict is False and "beyond it in 1" in claim.numbers
    # An interval narrow enough (0.4 s < 0.6 s) but across the margin's edge: not settled.
    claim = claims.optimum(evidence(vs_paper=vs_paper((-0.2, 0.1), (-0.5, -0.1))))
    assert claim.verdict is None and "neither in 1 (0 with intervals wider" in claim.numbers
    # No CI excludes 0, but one interval (2.5 s) is wider than the band (0.6 s): the old
    # "nothing significant" verdict would hold; here it cannot be tested.
    claim = claims.optimum(evidence(vs_paper=vs_paper((-0.2, 0.1), (-1.5, 1.0))))
    assert claim.verdict is None and claim.verdict_text == "**not testable with 4 seeds**"
    assert "neither in 1 (1 with intervals wider" in claim.numbers
    assert "0.30-2.50 s/veh wide" in claim.numbers


def test_beta_same_is_judged_on_held_out_ties_not_on_the_winners():
    paper = {f"profile{k}": {"ql": {"beta": 2.5, "lb1": 55, "lb2": 10}} for k in (1, 2)}
    t4 = pd.DataFrame([{"profile": f"profile{k}", "controller": "ql", "source": "tuned",
                        "beta": beta, "trials": 12} for k, beta in ((1, 1.3), (2, 4.2))])
    # Betas 1.3 and 4.2 apart, but the paper's beta 2.5 does as well in both profiles.
    claim = claims.beta_same(evidence(vs_paper=vs_paper((-0.1, 0.2), (-0.25, 0.0),
                                                        controller="ql"),
                                      table4=t4, paper_params=paper))  # fmt: skip
    assert claim.verdict is True and "beta is the same (2.5)" in claim.text
    assert "winners of 12-trial studies: profile1 1.30, profile2 4.20" in claim.numbers
    # The interval of profile 2 wider than the band: not testable with these seeds.
    claim = claims.beta_same(evidence(vs_paper=vs_paper((-0.1, 0.2), (-1.0, 0.5),
                                                        controller="ql"),
                                      table4=t4, paper_params=paper))  # fmt: skip
    assert claim.verdict is None and claim.untestable == "with 4 seeds"
    # The tuned QL-B shown better in profile 2: the paper's LBs differ too, so whether
    # beta is why needs runs the stage does not make.
    claim = claims.beta_same(evidence(vs_paper=vs_paper((-0.1, 0.2), (-0.9, -0.6),
                                                        controller="ql"),
                                      table4=t4, paper_params=paper))  # fmt: skip
    assert claim.verdict is None and claim.verdict_text == "**not testable here**"
    assert "needs held-out runs of each profile's tuned LBs with beta 2.5" in claim.numbers


def test_gmax_close_lb_is_not_judged_on_the_winners_values():
    t4 = pd.DataFrame([
        {"profile": "profile1", "controller": "typical", "source": "tuned", "gmax1": 55.0,
         "gmax2": 10.0, "beta": float("nan"), "lb1": float("nan"), "lb2": float("nan"),
         "trials": 12},
        {"profile": "profile1", "controller": "ql", "source": "tuned", "gmax1": float("nan"),
         "gmax2": float("nan"), "beta": 2.0, "lb1": 55.0, "lb2": 10.0, "trials": 12},
    ])  # fmt: skip
    paper = {"profile1": {"typical": {"gmax1": 75, "gmax2": 15},
                          "ql": {"beta": 2.5, "lb1": 55, "lb2": 10}}}  # fmt: skip
    # Our winners' gap is 0 s, which once "held": the winners of 12 trials say nothing.
    claim = claims.gmax_close_lb(evidence(table4=t4, paper_params=paper))
    assert claim.verdict is None and "largest gap: 20 s" in claim.text
    assert "needs held-out runs of typical control with QL-B's LB1, LB2" in claim.numbers
    assert "gmax1 55 / LB1 55" in claim.numbers and "12-trial" in claim.numbers


def sweep(*intervals, margin=0.3, n=4) -> pd.DataFrame:
    """tables.sweep_table rows at p = 0.5 and 1.0, one per (eq_ci_low, eq_ci_high) of the
    loss (QL-B from estimates minus from true queues), and a true-queue row."""
    rows = [{"scenario": "1-1", "arrivals": "random", "estimator": "est2", "penetration": p,
             "n": n, "delay_loss": (low + high) / 2, "delay_loss_margin": margin,
             "delay_loss_eq_ci_low": low, "delay_loss_eq_ci_high": high,
             "delay_loss_tost_p": 0.5} for p, (low, high) in zip((0.5, 1.0), intervals)]
    rows.append({"scenario": "1-1", "arrivals": "random", "estimator": "true",
                 "penetration": 1.0, "n": n, "delay_loss": float("nan")})
    return pd.DataFrame(rows)


def test_cv_ignorable_is_an_equivalence_test():
    claim = claims.cv_ignorable(evidence(sweep=sweep((-0.1, 0.2), (0.0, 0.0))))
    assert claim.verdict is True and "within +-2 % of its delay from true queues" in claim.text
    assert "shown within the margin in 2 of 2 scenario x arrivals x p cases" in claim.numbers
    # A loss of 0.4-0.6 s/veh, shown beyond the 0.3 s margin.
    assert claims.cv_ignorable(evidence(sweep=sweep((0.4, 0.6), (0.0, 0.0)))).verdict is False
    # Nothing significant (the interval holds 0) but 2 s wide against a 0.6 s band: the
    # old "not significantly worse" held; it cannot be tested with 4 seeds.
    claim = claims.cv_ignorable(evidence(sweep=sweep((-0.9, 1.1), (0.0, 0.0))))
    assert claim.verdict is None and claim.verdict_text == "**not testable with 4 seeds**"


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


def test_queue_growth_holds_if_the_1_1_peak_is_at_least_twice_the_3_1_peak(monkeypatch):
    claim = claims.queue_growth(evidence(peaks_m={"1-1": 120.0, "3-1": 60.0}))  # just twice
    assert claim.verdict is True and "about 300 m against 65 m" in claim.text
    claim = claims.queue_growth(evidence(peaks_m={"1-1": 119.0, "3-1": 60.0}))
    assert claim.verdict is False and "119 m in 1-1, 60 m in 3-1" in claim.numbers
    # had the paper's two queues been alike, ours alike too would agree with it
    monkeypatch.setitem(pv.TEXT_TYPICAL_MINOR_QUEUE_M, "1-1", 100.0)
    assert claims.queue_growth(evidence(peaks_m={"1-1": 119.0, "3-1": 60.0})).verdict is True


def test_summary_counts_significant_cells_after_holm_with_the_sign_count_beside():
    from types import SimpleNamespace

    from tuner.report import paper

    experiment = SimpleNamespace(horizon_s=None, studies=[])
    table = scenario_table([5.0, 0.007], [0.01, 0.2], n=30)  # raw p 0.01 in both
    text = paper.summary(experiment, {"random": table}, [])
    assert ("QL-B is significantly better in average delay in 1 of 2 scenarios (its mean "
            "lower in 2)") in text  # fmt: skip
    assert "one family of 6 tests" in text and "about 0.3 false ones" in text
