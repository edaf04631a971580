"""tuner.report.tables: the paper's tables rebuilt from fake studies and results,
and the engineer's timing sheet and controller comparison."""

from __future__ import annotations

import pandas as pd
import pytest
from report_fakes import PAPER_SCENARIOS, read

from tuner.report import paper_values as pv
from tuner.report.build import build_report
from tuner.report.inputs import gather
from tuner.report.tables.comparison import comparison, demand_text
from tuner.report.tables.cv import sweep_table
from tuner.report.tables.tuning import stale_studies, timing_sheet, tuned_vs_paper


def test_tables_have_the_papers_rows_and_columns(fake):
    experiment = fake()
    path = build_report(experiment)
    out = path.parent
    for arrivals, name in (("random", "table5_random"), ("platoon", "table6_platoon")):
        table = read(out / f"{name}.csv")
        assert list(table["scenario"]) == PAPER_SCENARIOS
        assert list(table["demand"]) == ["+20%+20%", "+20%-20%", "-20%+20%", "-20%-20%"] * 3
        for short in ("delay", "stops", "queue"):
            for part in ("typ", "ql", "imp_pct"):
                assert f"{short}_{part}" in table.columns
                assert f"paper_{short}_{part}" in table.columns
            for extra in ("diff_ci_low", "diff_ci_high", "p"):
                assert f"{short}_{extra}" in table.columns
        for scenario, row in pv.TABLES_BY_ARRIVALS[arrivals].items():
            ours = table[table["scenario"] == scenario].iloc[0]
            assert ours["paper_delay_typ"] == row[0][0]
            assert ours["paper_queue_imp_pct"] == row[2][2]
        assert (table["delay_imp_pct"] > 0).all()  # the fake QL-B is 10 % better
    t8 = read(out / "table8_average.csv")
    assert list(t8["measure"]) == ["AvgDelay", "NStops", "AvgQueue"]
    for arrivals in ("random", "platoon"):
        for street in ("overall", "major", "minor"):
            assert f"{arrivals}_{street}_pct" in t8.columns
            assert list(t8[f"paper_{arrivals}_{street}_pct"]) == [
                pv.TABLE8_AVERAGE[arrivals][m][street] for m in pv.MEASURES
            ]
    assert t8["random_overall_pct"].between(9, 11).all()
    t4 = read(out / "table4_optimum.csv")
    assert len(t4) == 12  # 3 profiles x 2 controllers x (paper, tuned)
    assert list(t4["source"]) == ["paper", "tuned"] * 6
    for column in (
        "gmax1",
        "gmax2",
        "beta",
        "lb1",
        "lb2",
        "heldout_delay_s",
        "heldout_ci_low",
        "heldout_ci_high",
        "simulations",
    ):
        assert column in t4.columns
    paper = t4[t4["source"] == "paper"]
    assert list(paper.loc[paper["controller"] == "typical", "gmax1"]) == [75, 70, 60]
    assert list(paper.loc[paper["controller"] == "ql", "lb1"]) == [55, 75, 55]
    assert t4["heldout_seeds"].eq(3).all()
    assert t4.loc[t4["source"] == "tuned", "simulations"].gt(0).all()
    text = path.read_text()
    for heading in (
        "## Summary",
        "## Simulator",
        "## Table 4",
        "## Table 5",
        "## Table 6",
        "## Table 8",
    ):
        assert heading in text
    assert "1.17 (sic)" in text
    assert "surely 12.17" in text


def test_results_in_another_order_give_the_same_tables(fake, monkeypatch):
    from tuner.stages import results as results_db

    experiment = fake()
    out = build_report(experiment).parent
    first = {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))}
    shuffled = results_db.load_results(experiment).sample(frac=1.0, random_state=1)
    monkeypatch.setattr(results_db, "load_results", lambda e: shuffled)
    build_report(experiment)
    assert {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))} == first


def test_demand_labels_follow_the_robustness_perturbation(fake):
    experiment = fake(profiles=("profile1",), perturbation=0.1)
    path = build_report(experiment)
    levels = ["+10%+10%", "+10%-10%", "-10%+10%", "-10%-10%"]
    for name in ("table5_random", "table6_platoon"):
        assert list(read(path.parent / f"{name}.csv")["demand"]) == levels
    text = path.read_text()
    for level in levels:
        assert f"| 1-{levels.index(level) + 1} | {level} |" in text
    assert "scenario 1-1 (demand +10%+10%)" in text  # Fig. 7's caption
    assert "the paper's at +-20 %" in text
    assert "+20%" not in text and "-20%" not in text


def test_timing_sheet_has_each_parameter_with_its_unit_and_the_shared_timing(fake):
    experiment = fake(profiles=("own",))
    inputs = gather(experiment)
    by_name = {d.study.name: d for d in inputs.studies}
    sheet = timing_sheet(experiment.studies, by_name, experiment.intersection.timing)
    rows = {(r.controller, r.parameter): r for r in sheet.itertuples(index=False)}
    best = {d.study.controller: d.best for d in inputs.studies}
    assert rows[("typical", "gmax1")].value == f"{best['typical']['gmax1']:.0f}"
    assert rows[("ql", "beta")].value == f"{best['ql']['beta']:.2f}"
    assert rows[("ql", "beta")].unit == "s/veh" and rows[("typical", "gmax2")].unit == "s"
    timing = experiment.intersection.timing
    assert rows[("both", "gmin1")].value == f"{timing.min_green_s[0]:g}"
    assert rows[("both", "gmin2")].value == f"{timing.min_green_s[1]:g}"
    assert rows[("both", "yellow")].value == f"{timing.yellow_s:g}"
    assert rows[("both", "all_red")].value == f"{timing.all_red_s:g}"
    assert rows[("both", "gap")].value == f"{timing.gap_s:g}"
    assert rows[("ql", "ub")].value == f"{timing.max_green_upper_bound_s:g}"
    assert len(sheet) == 2 + 4 + 5


def test_timing_sheet_takes_units_and_meanings_from_the_registry(fake):
    from types import SimpleNamespace

    from tuner.controllers import registry

    experiment = fake(profiles=("own",))
    timing = experiment.intersection.timing
    studies, by_name = [], {}
    for name, controller in registry.CONTROLLERS.items():
        studies.append(
            SimpleNamespace(name=name, controller=name, profile=SimpleNamespace(name="own"))
        )
        best = {p.name: p.search_range[0] + 0.25 for p in controller.parameters}
        by_name[name] = SimpleNamespace(best=best)
    sheet = timing_sheet(studies, by_name, timing)
    rows = {(r.controller, r.parameter): r for r in sheet.itertuples(index=False)}
    for name, controller in registry.CONTROLLERS.items():
        for p in controller.parameters:
            row = rows[(name, p.name)]
            assert (row.unit, row.meaning) == (p.unit, p.meaning), (name, p.name)
            low = p.search_range[0] + 0.25
            assert row.value == (f"{low:.0f}" if p.integer else f"{low:.2f}"), (name, p.name)
    beta = rows[("ql", "beta")].meaning
    assert "Eq. 1" in beta and "max(LB_i, min(UB, beta N_i^2 / (N_i + N_j)))" in beta


def test_comparison_has_every_demand_level_and_arrival_type(fake):
    experiment = fake(profiles=("own",))
    inputs = gather(experiment)
    table = comparison(inputs.results, "best")
    assert list(table["demand"]) == [
        d
        for d in (
            "base",
            "major +20 %, minor +20 %",
            "major +20 %, minor -20 %",
            "major -20 %, minor +20 %",
            "major -20 %, minor -20 %",
        )
        for _ in (0, 1)
    ]
    assert list(table["arrivals"]) == ["random", "platoon"] * 5
    assert (table["n"] == 3).all()
    # The fake QL-B is 10 % better than typical control with random arrivals; platoons add
    # 2 s to both, so a little less there.
    random = table["arrivals"] == "random"
    assert table.loc[random, "delay_imp_pct"].round(6).eq(10).all()
    assert table.loc[~random, "delay_imp_pct"].between(5, 10).all()
    assert (table["delay_diff_ci_low"] > 0).all()


def test_demand_text():
    assert demand_text(1.0, 1.0) == "base"
    assert demand_text(1.1, 0.9) == "major +10 %, minor -10 %"


def test_sweep_table_of_no_runs_is_empty():
    assert sweep_table(pd.DataFrame(), pd.DataFrame(), "best").empty


def test_studies_tuned_after_their_robustness_runs_are_stale(fake, monkeypatch):
    from tuner.stages import results as results_db

    experiment = fake(profiles=("profile1", "own"), name="stale")
    results = results_db.load_results(experiment)
    moved = (results["profile"] == "main-and-5th") & (results["controller"] == "ql")
    results.loc[moved, "params"] = '{"beta": 9.0, "lb1": 10, "lb2": 5}'
    monkeypatch.setattr(results_db, "load_results", lambda e: results.copy())
    inputs = gather(experiment)
    assert stale_studies(inputs.studies, inputs.results, {"main-and-5th"}) == ["main-and-5th-ql"]
    assert stale_studies(inputs.studies, inputs.results, {"profile1"}) == []
    text = build_report(experiment).read_text()
    assert "Note: main-and-5th-ql was tuned further after its held-out runs" in text
    assert "Note: the robustness results for" not in text  # profile1's are current


def test_tuned_vs_paper_tests_equivalence_within_the_margin():
    """Base demand, three seeds. Typical: paper 10 s, tuned 9.9, 10.0, 10.1: d = tuned -
    paper = [-0.1, 0, 0.1], mean 0, sd 0.1, se 0.1 / sqrt(3); the margin is 2 % of 10 s
    = 0.2 s; the 90 % interval 0 +- t(0.95, 2) se = +-2.9199856 x 0.0577350 = +-0.1685854;
    TOST p = P(T2 >= 0.2 / se = 2 sqrt(3)) = 1/2 - sqrt(3/14). Wilcoxon: the zero is
    dropped, -0.1 and 0.1 tie: p 1 (capped). QL-B: paper 20 s, tuned 19, 18, 17: p 2 / 2^3
    = 0.25. Holm over the two rows: 0.25 x 2 = 0.5, then 1."""
    rows = []
    for controller, paper_s, tuned_s in (
        ("typical", 10.0, (9.9, 10.0, 10.1)),
        ("ql", 20.0, (19.0, 18.0, 17.0)),
    ):
        for seed, tuned in enumerate(tuned_s):
            for source, value in (("paper", paper_s), ("best", tuned)):
                rows.append(
                    {
                        "profile": "profile1",
                        "scenario": "1-0",
                        "arrivals": "random",
                        "street": "overall",
                        "controller": controller,
                        "seed": seed,
                        "params_source": source,
                        "delay_s": value,
                    }
                )
    table = tuned_vs_paper(pd.DataFrame(rows)).set_index("controller")
    typical = table.loc["typical"]
    assert typical["margin_s"] == pytest.approx(0.2) and typical["reference_mean"] == 10.0
    assert (typical["eq_ci_low"], typical["eq_ci_high"]) == pytest.approx(
        (-0.1685854, 0.1685854), abs=1e-6
    )
    assert typical["tost_p"] == pytest.approx(0.5 - (3 / 14) ** 0.5, abs=1e-9)
    assert typical["p_value"] == 1.0 and typical["p_holm"] == 1.0
    assert table.loc["ql", "p_value"] == pytest.approx(0.25)
    assert table.loc["ql", "p_holm"] == pytest.approx(0.5)
