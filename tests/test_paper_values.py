"""tuner.report.paper_values: the paper's tables as transcribed agree with themselves."""

from __future__ import annotations

import numpy as np

from tuner.report import paper_values as pv

PAPER_SCENARIOS = [f"{p}-{s}" for p in (1, 2, 3) for s in (1, 2, 3, 4)]


def test_paper_values_are_self_consistent():
    """Each printed %Imp agrees with its printed means to within rounding (one
    point), except the 1-3 typo; Table 8 "overall" is the mean of the column."""
    for arrivals, table in pv.TABLES_BY_ARRIVALS.items():
        assert list(table) == PAPER_SCENARIOS
        for scenario, row in table.items():
            for measure, (typ, ql, imp) in zip(pv.MEASURES, row):
                computed = (typ - ql) / typ * 100
                if (arrivals, scenario, measure) == ("random", "1-3", "delay_s"):
                    assert ql == 1.17  # printed as is; (12.20 - 12.17) / 12.20 = 0 %
                    assert abs((typ - 12.17) / typ * 100 - imp) < 1
                    continue
                assert abs(computed - imp) < 1, (arrivals, scenario, measure)
        for i, measure in enumerate(pv.MEASURES):
            mean = np.mean([row[i][2] for row in table.values()])
            assert round(mean) == pv.TABLE8_AVERAGE[arrivals][measure]["overall"]


def test_corrections_fix_exactly_the_typos():
    """A correction restores the printed %Imp; the printed value stays in the table."""
    for (arrivals, scenario, key), value in pv.CORRECTIONS.items():
        row = pv.paper_row(arrivals, scenario)
        typ = row[key.rsplit("_", 1)[0] + "_typ"]
        assert row[key] != value
        assert abs((typ - value) / typ * 100 - row[key.rsplit("_", 1)[0] + "_imp_pct"]) < 1


def test_paper_table3_is_self_consistent():
    """Table 3 as printed: six rho, %RMSE = RMSE / true mean QL to within rounding."""
    assert list(pv.TABLE3_ESTIMATORS) == [0.50, 0.60, 0.70, 0.80, 0.88, 0.985]
    for rho, (true, means, rmses, pcts) in pv.TABLE3_ESTIMATORS.items():
        assert len(means) == len(rmses) == len(pcts) == 3
        for rmse, pct in zip(rmses, pcts):
            assert abs(100 * rmse / true - pct) < 1, (rho, rmse, pct)
    assert pv.table3_row(0.985) == {
        "true_mean_veh": 18.01,
        "est1_mean_veh": 18.81,
        "est1_rmse_veh": 3.45,
        "est1_rmse_pct": 19,
        "est2_mean_veh": 19.15,
        "est2_rmse_veh": 3.37,
        "est2_rmse_pct": 19,
        "est3_mean_veh": 19.26,
        "est3_rmse_veh": 3.45,
        "est3_rmse_pct": 19,
    }
    assert pv.table3_row(0.5)["est2_rmse_veh"] == 0.72 and pv.table3_row(0.55) is None


def test_every_claim_template_is_filled_from_numbers_not_typed_in():
    """The claim templates carry no digit of the paper's results: those come from
    the tables (scenario labels and table names aside)."""
    import re

    for key, text in pv.CLAIMS.items():
        names = r"\{[^}]*\}|section \d\.\d|Table \d|Figs?\. [\d-]+|\d-\d|Est\. \d|gmax\d|LB\d"
        bare = re.sub(names, "", text)
        assert not re.search(r"\d", bare), (key, bare)
