"""tuner.report.markdown and csvfile: one way to write each number."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pandas as pd

from tuner.report import markdown as md
from tuner.report.csvfile import cell, write_csv


def test_numbers():
    assert md.num(1234.567) == "1,234.57" and md.num(-0.001) == "0.00"
    assert md.num(math.nan) == md.num(None) == "–"
    assert md.num(0.5, 1, signed=True) == "+0.5" and md.num(-0.001, 2, signed=True) == "+0.00"
    assert md.p_value(0.0004) == "<0.001" and md.p_value(0.25) == "0.250"
    assert md.ci(-1.0, 2.5) == "[-1.00, 2.50]" and md.ci(math.nan, 1.0) == "–"
    assert md.paper_num(45.0, pct=True) == "45 %" and md.paper_num(1.17) == "1.17"
    assert md.ours_and_paper(21.0, 18.01) == "21.00 (18.01)"
    assert md.ours_and_paper(13.4, 12, pct=True) == "13 % (12 %)"
    assert md.ours_and_paper(math.nan, 12, pct=True) == "– (12 %)"


def test_tables_and_seeds():
    assert md.table(["a", "b"], [["x", "1"]]) == "| a | b |\n|:--|--:|\n| x | 1 |"
    assert md.seed_range([3]) == "seed 3" and md.seed_range([1, 2, 3]) == "seeds 1-3"
    assert md.seed_range([1, 4]) == "seeds 1, 4"


def test_csv_cells_have_one_format(tmp_path):
    assert cell(np.float64(-0.00001), "delay_s") == "0.0000"
    assert cell(12.6, "gmax1") == "13" and cell(45.0, "paper_delay_imp_pct") == "45"
    assert cell(0.0123456, "delay_p") == "0.01235" and cell(math.nan, "x") == ""
    assert cell(np.bool_(True), "pruned") == "true" and cell(None, "x") == ""
    path = write_csv(pd.DataFrame({"n": [3], "delay_s": [1.5]}), tmp_path / "t.csv")
    assert path.read_bytes() == b"n,delay_s\n3,1.5000\n"


def test_adaptive_replication_states_the_seeds_of_each_row():
    results = pd.DataFrame(
        [
            {"scenario": s, "arrivals": "random", "street": street, "seed": seed}
            for s, n in (("1-0", 5), ("1-1", 10))
            for seed in range(n)
            for street in ("overall", "major")
        ]
    )
    adaptive = SimpleNamespace(robustness=SimpleNamespace(until="decided", seeds=range(30)))
    line = md.seeds_used(adaptive, results)
    assert line.startswith("\n- Seeds per row: added 5 at a time") and "up to 30" in line
    assert line.endswith("1-0 random 5, 1-1 random 10.")
    fixed = SimpleNamespace(robustness=SimpleNamespace(until="all", seeds=range(30)))
    assert md.seeds_used(fixed, results) == ""


def test_parameters_read_as_the_paper_writes_them_or_by_the_registrys_names():
    row = {"gmax1": 75.0, "gmax2": 15.0, "beta": float("nan"), "lb1": float("nan"),
           "lb2": float("nan"), "cycle_s": 92.0, "offset_pct": 53.56, "floating": 1.0}  # fmt: skip
    assert md.params_text(row, "typical") == "gmax1 75 s, gmax2 15 s"
    assert md.params_text({"beta": 2.5, "lb1": 55, "lb2": 10}, "ql") == (
        "beta 2.50, LB1 55 s, LB2 10 s"
    )
    # another controller: its own parameters, none of the paper's columns (NaN there)
    assert md.params_text(row, "coordinated-actuated") == (
        "cycle_s 92 s, offset_pct 53.6, floating 1"
    )
    assert md.params_text({}, "webster") == "none"
