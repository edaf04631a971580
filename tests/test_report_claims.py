"""tuner.report.claims: each of the paper's claims, its side read from tuner.report.paper_values."""

from __future__ import annotations

import pandas as pd

from tuner.report import claims
from tuner.report import paper_values as pv
from tuner.report.build import build_report


def evidence(**tables) -> claims.Evidence:
    empty = pd.DataFrame()
    found = {
        "scenario_tables": {},
        "table8": empty,
        "table4": empty,
        "vs_paper": empty,
        "max_outs": empty,
        "peaks_m": {},
        "paper_params": {},
    }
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
    table = pd.DataFrame(
        {
            "scenario": ["1-1", "2-3", "3-1"],
            "paper_scenario": ["1-1", "2-3", "3-1"],
            "delay_imp_pct": [30.0, 12.0, 5.0],
        }
    )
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
    table = pd.DataFrame(
        {
            "scenario": [f"1-{k + 1}" for k in range(len(imp_pct))],
            "paper_scenario": [f"1-{k + 1}" for k in range(len(imp_pct))],
            "n": n,
        }
    )
    for measure in pv.MEASURES:
        short = {"delay_s": "delay", "stops": "stops", "queue_m": "queue"}[measure]
        table[f"{short}_imp_pct"], table[f"{short}_p_holm"] = imp_pct, p_holm
        table[f"{short}_p"] = 0.01
    return table


def test_all_better_counts_only_significant_cells():
    holds = claims.all_better(
        evidence(scenario_tables={"random": scenario_table([5.0, 3.0], [0.01, 0.04])})
    )
    assert (
        holds.verdict is True
        and "significantly better (Holm-adjusted p < 0.05) in 6 of 6" in holds.numbers
    )
    # Better in sign everywhere, raw p 0.01, but not once adjusted: not testable, with
    # the sign count beside.
    open_ = claims.all_better(
        evidence(scenario_tables={"random": scenario_table([5.0, 0.007], [0.01, 0.2])})
    )
    assert open_.verdict is None and open_.verdict_text == "**not testable with 4 seeds**"
    assert "in 3 of 6" in open_.numbers and "its mean is lower in 6 of 6" in open_.numbers
    fails = claims.all_better(
        evidence(scenario_tables={"random": scenario_table([5.0, -3.0], [0.5, 0.01])})
    )
    assert fails.verdict is False and "significantly worse in 3" in fails.numbers


def vs_paper(*intervals, controller="typical", margin_s=0.3, n=4) -> pd.DataFrame:
    """tables.tuned_vs_paper rows, one per (eq_ci_low, eq_ci_high): tuned - paper."""
    return pd.DataFrame(
        [
            {
                "profile": f"profile{k + 1}",
                "controller": controller,
                "n": n,
                "diff_mean": (low + high) / 2,
                "margin_s": margin_s,
                "eq_ci_low": low,
                "eq_ci_high": high,
                "tost_p": 0.5,
            }
            for k, (low, high) in enumerate(intervals)
        ]
    )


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
    t4 = pd.DataFrame(
        [
            {
                "profile": f"profile{k}",
                "controller": "ql",
                "source": "tuned",
                "beta": beta,
                "trials": 12,
            }
            for k, beta in ((1, 1.3), (2, 4.2))
        ]
    )
    # Betas 1.3 and 4.2 apart, but the paper's beta 2.5 does as well in both profiles.
    claim = claims.beta_same(
        evidence(
            vs_paper=vs_paper((-0.1, 0.2), (-0.25, 0.0), controller="ql"),
            table4=t4,
            paper_params=paper,
        )
    )
    assert claim.verdict is True and "beta is the same (2.5)" in claim.text
    assert "winners of 12-trial studies: profile1 1.30, profile2 4.20" in claim.numbers
    # The interval of profile 2 wider than the band: not testable with these seeds.
    claim = claims.beta_same(
        evidence(
            vs_paper=vs_paper((-0.1, 0.2), (-1.0, 0.5), controller="ql"),
            table4=t4,
            paper_params=paper,
        )
    )
    assert claim.verdict is None and claim.untestable == "with 4 seeds"
    # The tuned QL-B shown better in profile 2: the paper's LBs differ too, so whether
    # beta is why needs runs the stage does not make.
    claim = claims.beta_same(
        evidence(
            vs_paper=vs_paper((-0.1, 0.2), (-0.9, -0.6), controller="ql"),
            table4=t4,
            paper_params=paper,
        )
    )
    assert claim.verdict is None and claim.verdict_text == "**not testable here**"
    assert "needs held-out runs of each profile's tuned LBs with beta 2.5" in claim.numbers


def test_gmax_close_lb_is_not_judged_on_the_winners_values():
    t4 = pd.DataFrame(
        [
            {
                "profile": "profile1",
                "controller": "typical",
                "source": "tuned",
                "gmax1": 55.0,
                "gmax2": 10.0,
                "beta": float("nan"),
                "lb1": float("nan"),
                "lb2": float("nan"),
                "trials": 12,
            },
            {
                "profile": "profile1",
                "controller": "ql",
                "source": "tuned",
                "gmax1": float("nan"),
                "gmax2": float("nan"),
                "beta": 2.0,
                "lb1": 55.0,
                "lb2": 10.0,
                "trials": 12,
            },
        ]
    )
    paper = {
        "profile1": {
            "typical": {"gmax1": 75, "gmax2": 15},
            "ql": {"beta": 2.5, "lb1": 55, "lb2": 10},
        }
    }
    # Our winners' gap is 0 s, which once "held": the winners of 12 trials say nothing.
    claim = claims.gmax_close_lb(evidence(table4=t4, paper_params=paper))
    assert claim.verdict is None and "largest gap: 20 s" in claim.text
    assert "needs held-out runs of typical control with QL-B's LB1, LB2" in claim.numbers
    assert "gmax1 55 / LB1 55" in claim.numbers and "12-trial" in claim.numbers


def sweep(*intervals, margin=0.3, n=4) -> pd.DataFrame:
    """tables.sweep_table rows at p = 0.5 and 1.0, one per (eq_ci_low, eq_ci_high) of the
    loss (QL-B from estimates minus from true queues), and a true-queue row."""
    rows = [
        {
            "scenario": "1-1",
            "arrivals": "random",
            "estimator": "est2",
            "penetration": p,
            "n": n,
            "delay_loss": (low + high) / 2,
            "delay_loss_margin": margin,
            "delay_loss_eq_ci_low": low,
            "delay_loss_eq_ci_high": high,
            "delay_loss_tost_p": 0.5,
        }
        for p, (low, high) in zip((0.5, 1.0), intervals)
    ]
    rows.append(
        {
            "scenario": "1-1",
            "arrivals": "random",
            "estimator": "true",
            "penetration": 1.0,
            "n": n,
            "delay_loss": float("nan"),
        }
    )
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
    t3 = pd.DataFrame(
        [
            {
                "rho": 0.5,
                "true_mean_veh": 6.0,
                "est1_rmse_veh": 1.5,
                "est2_rmse_veh": 0.9,
                "est3_rmse_veh": 1.4,
                "est2_rmse_pct": 15.0,
            }
        ]
    )
    best, rmse = claims.estimators(evidence(table3=t3))
    assert best.verdict is True and rmse.verdict is True
    assert "12 % to 19 %" in rmse.text
    # A paper whose Est. 2 is within 14 % everywhere, and whose Est. 1 is best at rho 0.5.
    for rho, (true, means, rmses, pcts) in list(pv.TABLE3_ESTIMATORS.items()):
        monkeypatch.setitem(
            pv.TABLE3_ESTIMATORS, rho, (true, means, (0.1, *rmses[1:]), (pcts[0], 10, pcts[2]))
        )
    best, rmse = claims.estimators(evidence(table3=t3))
    assert best.verdict is False and rmse.verdict is False
    assert "10 % to 10 %" in rmse.text


def test_max_outs_claim_follows_the_papers_counts(monkeypatch):
    mo = pd.DataFrame(
        [
            {"profile": "profile1", "scenario": "1-1", "arrivals": a, "street": s, "typical": t}
            for a in ("random", "platoon")
            for s, t in (("major", 4.0), ("minor", 12.0))
        ]
    )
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
    assert (
        "QL-B is significantly better in average delay in 1 of 2 scenarios (its mean lower in 2)"
    ) in text
    assert "one family of 6 tests" in text and "about 0.3 false ones" in text


# ------------------------------------------------------------- every claim's words, in full

NAN = float("nan")
ABSTRACT_RANDOM = (
    "QL-B improves delay, stops and queue on average (random arrivals; paper 6 %, 9 %, 10 %)"
)


def test_abstract_claim_in_full_and_at_the_edge_of_no_change(monkeypatch):
    claim = claims.abstract(evidence(table8=table8((0.5, 7.0, 9.0))), "random")
    assert claim == claims.Claim(ABSTRACT_RANDOM, True, "ours 0.5 %, 7.0 %, 9.0 % (Table 8)")
    # no change is no improvement
    assert claims.abstract(evidence(table8=table8((0.0, 7.0, 9.0))), "random").verdict is False
    ev = evidence(table8=table8((8.0, 7.0, 9.0)))
    monkeypatch.setitem(pv.TABLE8_AVERAGE["random"]["delay_s"], "overall", 1)
    assert claims.abstract(ev, "random").verdict is True  # the paper's 1 % is an improvement
    monkeypatch.setitem(pv.TABLE8_AVERAGE["random"]["delay_s"], "overall", 0)
    assert claims.abstract(ev, "random").verdict is False  # its 0 % is none


def test_check_puts_the_abstract_claims_first():
    found = claims.check(evidence(table8=table8((8.0, 7.0, 9.0))), estimation=False)
    assert [c.text for c in found[:2]] == [
        ABSTRACT_RANDOM,
        ABSTRACT_RANDOM.replace(
            "random arrivals; paper 6 %, 9 %, 10 %", "platoon arrivals; paper 3 %, 3 %, 11 %"
        ),
    ]


def test_all_better_in_full_at_the_edges():
    """Paper 1-3 (random) has 0, 0, 1 %, 2-1 has -1, 7, -6 %: not better in 4 of 6, worse
    in 2; the third row is not a paper scenario. Ours: 0.5 % at p_holm 0.01 (better), 0 %
    at 0.01 (neither), -0.5 % at exactly 0.05 (not significant)."""
    table = pd.DataFrame(
        {"scenario": ["1-3", "2-1", "1-0"], "paper_scenario": ["1-3", "2-1", ""], "n": [4, 1, 4]}
    )
    for short in ("delay", "stops", "queue"):
        table[f"{short}_imp_pct"], table[f"{short}_p_holm"] = [0.5, 0.0, -0.5], [0.01, 0.01, 0.05]
    claim = claims.all_better(evidence(scenario_tables={"random": table}))
    assert claim == claims.Claim(
        "QL-B performs better at all profiles, scenarios and measures (the paper's own tables: "
        "not better in 4 of 6, worse in 2)",
        None,
        "QL-B is significantly better (Holm-adjusted p < 0.05) in 3 of 9 scenario-measure pairs "
        "and significantly worse in 0; its mean is lower in 3 of 9",
        "with 1 seed",
    )
    table["n"] = 2
    claim = claims.all_better(evidence(scenario_tables={"random": table}))
    assert claim.verdict_text == "**not testable with 2 seeds**"


def largest_table(scenarios, delay_imp_pct) -> pd.DataFrame:
    return pd.DataFrame(
        {"scenario": scenarios, "paper_scenario": scenarios, "delay_imp_pct": delay_imp_pct}
    )


def test_largest_in_full(monkeypatch):
    text = "the largest delay improvement is in scenario 1-1, +20 % on both streets (random: 45 %)"
    needs = "needs scenario 1-1 and other scenarios with random arrivals"
    for table in (largest_table(["1-1"], [30.0]), largest_table(["1-2", "2-3"], [30.0, 12.0])):
        assert claims.largest(evidence(scenario_tables={"random": table})) == claims.Claim(
            text, None, needs
        )
    two = largest_table(["1-1", "2-3"], [30.0, 12.0])
    assert claims.largest(evidence(scenario_tables={"random": two})) == claims.Claim(
        text, True, "ours is largest in 1-1 (30.0 %)"
    )
    undefined = largest_table(["1-1", "2-3"], [NAN, NAN])
    assert claims.largest(evidence(scenario_tables={"random": undefined})) == claims.Claim(
        text, None, "– (no delay improvement is defined: typical control's mean delay is 0)"
    )
    row = pv.TABLE5_RANDOM["2-3"]
    monkeypatch.setitem(pv.TABLE5_RANDOM, "2-3", ((row[0][0], row[0][1], 60), *row[1:]))
    assert claims.largest(evidence(scenario_tables={"random": two})).text == (
        "the largest delay improvement is in scenario 2-3, major -20 %, minor +20 % (random: 60 %)"
    )


MINOR_TEXT = (
    "the delay savings are mostly on the minor street (paper: major 3 % / minor 7 % "
    "random, 1 % / 5 % platoon)"
)


def test_minor_street_in_full_and_with_a_missing_arrival_type(monkeypatch):
    ev = evidence(table8=table8((8.0, 7.0, 9.0)))  # major 2 %, minor 6 %
    assert claims.minor_street(ev) == claims.Claim(
        MINOR_TEXT, True, "random: major 2.0 %, minor 6.0 %; platoon: major 2.0 %, minor 6.0 %"
    )
    ev.table8.loc[0, "random_major_pct"] = NAN  # random is left out, platoon still counts
    assert claims.minor_street(ev) == claims.Claim(
        MINOR_TEXT, True, "platoon: major 2.0 %, minor 6.0 %"
    )
    ev.table8.loc[0, "random_major_pct"] = 6.0  # random saves the same on both: not mostly minor
    assert claims.minor_street(ev).verdict is False
    ev.table8.loc[0, "random_major_pct"] = 2.0
    # a paper saving the same on both streets with random arrivals disagrees with ours
    monkeypatch.setitem(pv.TABLE8_AVERAGE["random"]["delay_s"], "minor", 3)
    assert claims.minor_street(ev).verdict is False


def test_platoon_smaller_at_the_edges(monkeypatch):
    assert claims.platoon_smaller(evidence(table8=table8((NAN, 7.0, 9.0)))) is None
    equal = evidence(table8=table8((5.0, 7.0, 9.0), (5.0, 3.0, 3.0)))
    assert claims.platoon_smaller(equal).verdict is False  # the same is not smaller
    monkeypatch.setitem(pv.TABLE8_AVERAGE["platoon"]["delay_s"], "overall", 6)
    smaller = evidence(table8=table8((8.0, 7.0, 9.0), (3.0, 3.0, 3.0)))
    assert claims.platoon_smaller(smaller).verdict is False  # the paper's 6 % = 6 %: not smaller


OPTIMUM_TEXT = (
    "the paper's Table 4 parameters are the optimum (here: in every study, the tuned "
    "optimum's held-out delay at base demand is shown to be no lower than theirs by "
    "more than 2 % of it: the lower one-sided test of TOST)"
)


def test_optimum_in_full_counts_every_kind_of_case():
    """Within (-0.2, 0.1), (-0.2, 0.2), (0.25, 0.75: worse, which is fine); beyond
    (-0.8, -0.5); neither (-0.5, -0.1) narrow, (-1.5, 1.0) wide. Means -0.05, 0, 0.5,
    -0.65, -0.3, -0.25: lower in 4."""
    vs = vs_paper((-0.2, 0.1), (-0.8, -0.5), (-0.5, -0.1), (-1.5, 1.0), (-0.2, 0.2), (0.25, 0.75))
    assert claims.optimum(evidence(vs_paper=vs)) == claims.Claim(
        OPTIMUM_TEXT,
        False,
        "shown within the margin in 3 of 6 studies, beyond it in 1, neither in 2 (1 with "
        "intervals wider than the margin's band); 90 % intervals 0.30-2.50 s/veh wide, margins "
        "+-0.30-0.30 s/veh; the tuned optimum's mean is lower in 4 of 6",
        "with 4 seeds",
    )
    one_seed = vs_paper((NAN, NAN), n=1)
    assert claims.optimum(evidence(vs_paper=one_seed)) == claims.Claim(
        OPTIMUM_TEXT,
        None,
        "shown within the margin in 0 of 1 studies, beyond it in 0, neither in 1 (1 with "
        "intervals wider than the margin's band); no intervals: fewer than 2 seeds; the tuned "
        "optimum's mean is lower in 0 of 1",
        "with 1 seed",
    )


BETA_TEXT = (
    "beta is the same (2.5) for every profile (here: the paper's parameters, with that "
    "beta in every profile, are shown to be as good as each profile's tuned QL-B "
    "parameters on held-out seeds, within 2 % of their delay)"
)


def table4(*rows) -> pd.DataFrame:
    """(profile, controller, source, beta, trials) rows."""
    return pd.DataFrame(
        [dict(zip(("profile", "controller", "source", "beta", "trials"), r)) for r in rows]
    )


def test_beta_same_in_full():
    paper = {f"profile{k}": {"ql": {"beta": 2.5, "lb1": 55, "lb2": 10}} for k in (1, 2)}
    # Only the ql studies count (the typical one is shown beyond the margin), only the tuned
    # winners are listed (not the paper's own row).
    vs = pd.concat(
        [
            vs_paper((-0.1, 0.2), (-0.25, 0.0), controller="ql"),
            vs_paper((-0.9, -0.6), controller="typical"),
        ]
    )
    t4 = table4(
        ("profile1", "ql", "tuned", 1.3, 12),
        ("profile2", "ql", "tuned", 4.2, 30),
        ("profile1", "ql", "paper", 2.5, NAN),
    )
    assert claims.beta_same(evidence(vs_paper=vs, table4=t4, paper_params=paper)) == claims.Claim(
        BETA_TEXT,
        True,
        "shown within the margin in 2 of 2 profiles, beyond it in 0, neither in 0 (0 with "
        "intervals wider than the margin's band); 90 % intervals 0.25-0.30 s/veh wide, margins "
        "+-0.30-0.30 s/veh; beta of the winners of 12/30-trial studies: profile1 1.30, "
        "profile2 4.20",
        "with 4 seeds",
    )
    # Shown better in profile 2, and no tuned ql winners to list.
    vs = vs_paper((-0.1, 0.2), (-0.9, -0.6), controller="ql")
    t4 = table4(("profile1", "typical", "tuned", NAN, 12))
    assert claims.beta_same(evidence(vs_paper=vs, table4=t4, paper_params=paper)) == claims.Claim(
        BETA_TEXT,
        None,
        "shown within the margin in 1 of 2 profiles, beyond it in 1, neither in 0 (0 with "
        "intervals wider than the margin's band); 90 % intervals 0.30-0.30 s/veh wide, margins "
        "+-0.30-0.30 s/veh; where the tuned parameters do better, the paper's LB1 and LB2 "
        "differ from them too, so beta need not be why: needs held-out runs of each profile's "
        "tuned LBs with beta 2.5",
    )
    # The paper's own two betas; winners without trial counts.
    two = {**paper, "profile2": {"ql": {"beta": 3.0, "lb1": 55, "lb2": 10}}}
    t4 = table4(("profile1", "ql", "tuned", 1.3, NAN)).drop(columns="trials")
    assert claims.beta_same(evidence(vs_paper=vs, table4=t4, paper_params=two)) == claims.Claim(
        BETA_TEXT.replace("(2.5)", "(2.5, 3)"),
        None,
        "the paper's own Table 4 gives several betas; beta of the tuned winners: profile1 1.30",
    )
    # No paper parameters: nothing to judge.
    assert claims.beta_same(evidence(vs_paper=vs, table4=t4, paper_params={})) is None


def test_gmax_close_lb_in_full():
    nan4 = {"gmax1": NAN, "gmax2": NAN, "lb1": NAN, "lb2": NAN}
    t4 = pd.DataFrame(
        [
            {
                "profile": "profile1",
                "controller": "ql",
                **nan4,
                "lb1": 55.0,
                "lb2": 10.0,
                "trials": 12,
            },
            {
                "profile": "profile1",
                "controller": "typical",
                **nan4,
                "gmax1": 55.0,
                "gmax2": 10.0,
                "trials": 12,
            },
            {
                "profile": "profile3",
                "controller": "typical",
                **nan4,
                "gmax1": 40.0,
                "gmax2": 8.0,
                "trials": 30,
            },
            {
                "profile": "profile3",
                "controller": "ql",
                **nan4,
                "lb1": 45.0,
                "lb2": 9.0,
                "trials": 30,
            },
            {
                "profile": "profile4",
                "controller": "typical",
                **nan4,
                "gmax1": 50.0,
                "gmax2": 9.0,
                "trials": 50,
            },  # no tuned ql: left out
        ]
    ).assign(source="tuned")
    both = {"typical": {"gmax1": 55, "gmax2": 10}, "ql": {"beta": 2.5, "lb1": 55, "lb2": 10}}
    paper = {
        "profile1": {
            "typical": {"gmax1": 75, "gmax2": 15},
            "ql": {"beta": 2.5, "lb1": 55, "lb2": 10},
        },
        "profile2": {"typical": {"gmax1": 99, "gmax2": 99}},  # no QL-B: no gap
        "profile3": both,
        "profile4": both,
    }
    assert claims.gmax_close_lb(evidence(table4=t4, paper_params=paper)) == claims.Claim(
        "gmax1 is close to LB1 and gmax2 to LB2 (the paper's largest gap: 20 s; here: typical "
        "control with QL-B's LBs as its max greens ties with its tuned max greens on held-out "
        "seeds)",
        None,
        "needs held-out runs of typical control with QL-B's LB1, LB2 as max greens, which the "
        "stage does not make; the winners of 12/30-trial studies, which the data do not "
        "identify: profile1: gmax1 55 / LB1 55, gmax2 10 / LB2 10; profile3: gmax1 40 / LB1 45, "
        "gmax2 8 / LB2 9",
    )
    only_typical = t4[t4["controller"] == "typical"]
    assert claims.gmax_close_lb(evidence(table4=only_typical, paper_params=paper)) is None


def max_outs_rows(random=(4.0, 12.0), platoon=(2.0, 20.0)) -> pd.DataFrame:
    """Scenario 1-1's (major, minor) per arrival type, then 3-1's, which must not count."""
    rows = [
        ("profile1", "1-1", "random", random),
        ("profile1", "1-1", "platoon", platoon),
        ("profile3", "3-1", "random", (50.0, 1.0)),
        ("profile3", "3-1", "platoon", (60.0, 1.0)),
    ]
    return pd.DataFrame(
        [
            {"profile": p, "scenario": s, "arrivals": a, "street": street, "typical": t}
            for p, s, a, pair in rows
            for street, t in zip(("major", "minor"), pair)
        ]
    )


def test_max_outs_minor_in_full(monkeypatch):
    assert claims.max_outs_minor(evidence(max_outs=max_outs_rows())) == claims.Claim(
        "in scenario 1-1 typical control maxes out mostly on the minor street (paper, per hour: "
        "major 17 / minor 30 random, 1 / 33 platoon)",
        True,
        "mean max-outs per run under typical control, random: major 4.0, minor 12.0; platoon: "
        "major 2.0, minor 20.0",
    )
    # as many on both streets is not mostly minor
    assert claims.max_outs_minor(evidence(max_outs=max_outs_rows((12.0, 12.0)))).verdict is False
    # had the paper counted as many on both, ours (mostly minor) would disagree
    monkeypatch.setitem(pv.TEXT_MAX_OUTS, ("1-1", "random"), {"major": 30, "minor": 30})
    assert claims.max_outs_minor(evidence(max_outs=max_outs_rows())).verdict is False


QUEUE_TEXT = (
    "under typical control the minor-street queue grows far larger in 1-1 than in 3-1 "
    "(paper, Figs. 7-8: about {large_m} m against 65 m; here 'far larger' means at "
    "least twice)"
)


def test_queue_growth_in_full_and_the_papers_side_at_the_edges(monkeypatch):
    ev = evidence(peaks_m={"1-1": 120.0, "3-1": 60.0})
    assert claims.queue_growth(ev) == claims.Claim(
        QUEUE_TEXT.format(large_m=300),
        True,
        "highest 5-minute mean queue, platoon arrivals: 120 m in 1-1, 60 m in 3-1",
    )
    assert claims.queue_growth(evidence(peaks_m={"1-1": 120.0})) == claims.Claim(
        QUEUE_TEXT.format(large_m=300), None, "needs platoon results for both scenarios"
    )
    for paper_m in (130.0, 150.0):  # twice 65 m, and between twice and three times
        monkeypatch.setitem(pv.TEXT_TYPICAL_MINOR_QUEUE_M, "1-1", paper_m)
        assert claims.queue_growth(ev).verdict is True


EST2_BEST = "Est. 2 has the lowest RMSE of the three estimators at every rho (Table 3, p = 50 %)"


def test_estimator_claims_in_full(monkeypatch):
    assert claims.estimators(evidence()) == [
        claims.Claim(EST2_BEST, None, "run `tuner estimation` first")
    ]
    # A paper whose Est. 1 is best at rho 0.5 only: there it is the paper's best; at rho
    # 0.65, which the paper lacks, the best over all its rows (Est. 2) is.
    true, means, rmses, pcts = pv.TABLE3_ESTIMATORS[0.5]
    monkeypatch.setitem(pv.TABLE3_ESTIMATORS, 0.5, (true, means, (0.1, *rmses[1:]), pcts))
    t3 = pd.DataFrame(
        [
            {
                "rho": 0.5,
                "cycles": NAN,
                "true_mean_veh": 6.0,
                "est1_rmse_veh": 0.5,
                "est2_rmse_veh": 0.9,
                "est3_rmse_veh": 1.4,
                "est2_rmse_pct": 15.0,
            },
            {
                "rho": 0.65,
                "cycles": 40,
                "true_mean_veh": 7.0,
                "est1_rmse_veh": 1.5,
                "est2_rmse_veh": 0.9,
                "est3_rmse_veh": 1.4,
                "est2_rmse_pct": 18.6,
            },
        ]
    )
    # 18.6 % rounds to the paper's highest, 19 %: within its range
    assert claims.estimators(evidence(table3=t3)) == [
        claims.Claim(EST2_BEST, True, "lowest RMSE: rho 0.5 est1, rho 0.65 est2"),
        claims.Claim(
            "Est. 2's RMSE is 12 % to 19 % of the true mean queue (text before Table 3)",
            True,
            "ours 15 % to 19 % (rho 0.5 ... 0.65)",
        ),
    ]


CV_TEXT = (
    "at p >= 50 % the estimation errors can be ignored in control (section 2.2): QL-B's "
    "delay from CV estimates is shown to be within +-2 % of its delay from true queues "
    "(TOST)"
)


def test_cv_ignorable_in_full():
    assert claims.cv_ignorable(evidence()) == claims.Claim(
        CV_TEXT, None, "needs the penetration sweep (robustness.penetration_rates)"
    )
    table = sweep((-0.1, 0.2), (0.0, 0.0))
    table["delay_loss_p"] = [0.4, NAN, NAN]  # every difference zero at p = 1: no test
    # a rate below the paper's 50 %, with a loss beyond the margin, on 2 seeds: not counted
    low = {
        **table.iloc[0].to_dict(),
        "penetration": 0.3,
        "n": 2,
        "delay_loss": 0.5,
        "delay_loss_eq_ci_low": 0.4,
        "delay_loss_eq_ci_high": 0.6,
    }
    table = pd.concat([table, pd.DataFrame([low])], ignore_index=True)
    assert claims.cv_ignorable(evidence(sweep=table)) == claims.Claim(
        CV_TEXT,
        True,
        "delay, QL-B from estimates minus from true queues: shown within the margin in 2 of 2 "
        "scenario x arrivals x p cases, beyond it in 0, neither in 0 (0 with intervals wider "
        "than the margin's band); 90 % intervals 0.00-0.30 s/veh wide, margins +-0.30-0.30 "
        "s/veh; largest mean loss +0.05 s/veh (1-1 random, est2 at p = 0.5)",
        "with 4 seeds",
    )
    only_low = table[table["penetration"] < 0.5]
    assert claims.cv_ignorable(evidence(sweep=only_low)) == claims.Claim(
        CV_TEXT, None, "needs sweep rates p >= 0.5 and at least 2 seeds"
    )


def test_the_rates_in_the_claims_follow_the_papers(monkeypatch):
    monkeypatch.setattr(pv, "TABLE3_PENETRATION", 0.7)
    monkeypatch.setattr(pv, "CV_IGNORABLE_PENETRATION", 0.7)
    assert claims.estimators(evidence())[0].text.endswith("(Table 3, p = 70 %)")
    assert claims.cv_ignorable(evidence()).text.startswith("at p >= 70 % the estimation errors")
