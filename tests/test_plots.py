"""tuner.report.plots: each figure drawn from a small hand-made frame.

Every function writes a PNG; the matplotlib Figure it saved is caught on its way
to `style.save`, so each test also checks what was drawn."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from tuner.report.plots import cv, paper, style, tuning
from tuner.simulation.measures import Cycle, CycleGreen


@pytest.fixture
def saved(monkeypatch):
    """The Figures the plotting functions saved, in order."""
    figures = []
    save = style.save

    def keep(fig, path):
        figures.append(fig)
        return save(fig, path)

    monkeypatch.setattr(style, "save", keep)
    return figures


def written(path) -> bool:
    return path.exists() and path.read_bytes()[:4] == b"\x89PNG" and path.stat().st_size > 10_000


def visible(fig) -> list:
    return [ax for ax in fig.axes if ax.get_visible()]


def cycles(controller: str, n: int = 12) -> list[Cycle]:
    minor_max_s = 17.0 if controller == "ql" else 15.0
    return [
        Cycle(
            0.0,
            60.0 + k,
            True,
            (
                CycleGreen("major", 35.0 + k % 5, 40.0, k % 4 == 0, 5.0),
                CycleGreen("minor", 15.0 + k % 3, minor_max_s, k % 3 == 0, 3.0),
            ),
        )
        for k in range(n)
    ]


def test_green_times_one_panel_per_controller(tmp_path, saved):
    path = paper.green_times(
        {"typical": cycles("typical"), "ql": cycles("ql")}, "greens", tmp_path / "greens.png"
    )
    assert written(path)
    axes = visible(saved[0])
    assert [ax.get_title(loc="left") for ax in axes] == ["Typical actuated", "QL-based"]
    # cycle length, then per street: green, max green (step), max-outs
    assert all(len(ax.get_lines()) == 7 for ax in axes)
    paper.green_times({"typical": cycles("typical")}, "one", tmp_path / "one.png")
    assert len(visible(saved[1])) == 1


def test_time_series_has_each_measure_and_street(tmp_path, saved):
    rows = [
        {
            "controller": c,
            "street": s,
            "begin_s": 300.0 * b,
            "bin_s": 300.0,
            "delay_s": 10.0 + b,
            "queue_m": 20.0 + b,
            "stops": 0.5,
        }
        for c in ("typical", "ql")
        for s in ("major", "minor")
        for b in range(12)
    ]
    path = paper.time_series(pd.DataFrame(rows), "series", tmp_path / "series.png")
    assert written(path)
    axes = visible(saved[0])
    assert len(axes) == 6 and all(len(ax.get_lines()) == 2 for ax in axes)
    assert axes[1].get_title(loc="left") == "(b) minor street"
    assert axes[0].get_xlim() == (0.0, 60.0)


def trials(params: list[str], n: int = 10) -> pd.DataFrame:
    rng = np.random.default_rng(1)
    df = pd.DataFrame({p: rng.uniform(10, 60, n) for p in params})
    df["value"] = rng.uniform(20, 30, n)
    df["pruned"] = np.arange(n) % 3 == 2
    df["paper"] = np.arange(n) == 0
    df["cum_simulations"] = np.cumsum(np.where(df["pruned"], 3, 6))
    df["best_so_far"] = df["value"].where(~df["pruned"]).cummin().ffill()
    return df


def test_convergence_one_panel_per_study_and_the_reference_named(tmp_path, saved):
    panels = [{"title": f"study {k}", "trials": trials(["gmax1", "gmax2"])} for k in range(3)]
    path = tuning.convergence(panels, tmp_path / "conv.png", reference="reference parameters")
    assert written(path)
    axes = visible(saved[0])
    assert [ax.get_title(loc="left") for ax in axes] == ["study 0", "study 1", "study 2"]
    labels = [t.get_text() for t in saved[0].legends[0].get_texts()]
    assert labels[-1] == "reference parameters trial"


def test_landscape_panels_are_the_parameter_pairs(tmp_path, saved):
    params = ["beta", "lb1", "lb2"]
    df = trials(params)
    best = df.iloc[1][params].to_dict()
    path = tuning.landscape(
        df, params, best, {"beta": 2.5, "lb1": 55, "lb2": 10}, "ql", tmp_path / "ql.png"
    )
    assert written(path)
    panels = [ax for ax in visible(saved[0]) if ax.get_label() != "<colorbar>"]
    assert [(ax.get_xlabel()[:3], ax.get_ylabel()[:3]) for ax in panels] == [
        ("LB1", "LB2"),
        ("bet", "LB1"),
        ("bet", "LB2"),
    ]
    labels = [t.get_text() for t in saved[0].legends[0].get_texts()]
    assert "tuned optimum" in labels and "paper's Table 4" in labels
    tuning.landscape(
        trials(["gmax1", "gmax2"]), ["gmax1", "gmax2"], None, None, "typ", tmp_path / "typ.png"
    )
    assert len([ax for ax in visible(saved[1]) if ax.get_label() != "<colorbar>"]) == 1


def test_improvements_one_panel_per_arrival_type(tmp_path, saved):
    points = pd.DataFrame(
        [
            {
                "arrivals": a,
                "measure": m,
                "scenario": f"1-{k}",
                "paper_pct": 5.0 * k,
                "ours_pct": 4.0 * k,
                "highlight": k == 1,
            }
            for a in ("random", "platoon")
            for m in ("AvgDelay (s)", "NStops", "AvgQueue (m)")
            for k in (1, 2, 3)
        ]
    )
    path = paper.improvements(points, tmp_path / "imp.png", "scenario 1-1")
    assert written(path)
    axes = visible(saved[0])
    assert [ax.get_title(loc="left") for ax in axes] == ["random arrivals", "platoon arrivals"]
    # the diagonal, the two zero lines, three measures, the ring
    assert [len(ax.get_lines()) for ax in axes] == [7, 7]
    assert [t.get_text() for t in saved[0].legends[0].get_texts()][-1] == "scenario 1-1"


def test_estimation_panels_per_rho_and_estimator(tmp_path, saved):
    rows, errors = [], []
    for rho in (0.5, 0.8):
        for cycle in range(20):
            for p in (0.5, 1.0):
                rows.append(
                    {
                        "rho": rho,
                        "seed": 0,
                        "cycle": cycle,
                        "penetration": p,
                        "true_veh": 5.0,
                        "est1": 5.5,
                        "est2": 5.1,
                        "est3": 4.8,
                    }
                )
        for p in (0.5, 1.0):
            errors.append(
                {
                    "rho": rho,
                    "penetration": p,
                    "est1_rmse_pct": 20 * (1 - p) + 5,
                    "est2_rmse_pct": 10.0,
                    "est3_rmse_pct": 12.0,
                }
            )
    path = cv.estimation(pd.DataFrame(rows), pd.DataFrame(errors), tmp_path / "est.png")
    assert written(path)
    axes = visible(saved[0])
    assert [ax.get_title() for ax in axes] == [
        "rho = 0.5, p = 0.5",
        "rho = 0.8, p = 0.5",
        "est1: error against penetration",
        "est2: error against penetration",
        "est3: error against penetration",
    ]
    assert len(axes[0].get_lines()) == 4  # the true queue and three estimators


def test_penetration_sweep_lines_and_true_queue_levels(tmp_path, saved):
    rows = []
    for line, base in (("1-1, random arrivals", 40.0), ("3-1, platoon arrivals", 3.0)):
        for p in (0.1, 0.2, 0.3, 0.5, 0.75, 1.0):
            imp = base * (0.5 + 0.5 * p)
            rows.append(
                {
                    "line": line,
                    "penetration": p,
                    "improvement_pct": imp,
                    "improvement_ci_low": imp - 4,
                    "improvement_ci_high": imp + 4,
                    "reference": False,
                }
            )
        rows.append(
            {
                "line": line,
                "penetration": 1.0,
                "improvement_pct": base,
                "improvement_ci_low": base - 3,
                "improvement_ci_high": base + 3,
                "reference": True,
            }
        )
    path = cv.penetration_sweep(pd.DataFrame(rows), tmp_path / "sweep.png")
    assert written(path)
    (ax,) = visible(saved[0])
    assert len(ax.containers) == 4  # per line: the sweep's error bars and the true-queue star
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["1-1, random arrivals", "3-1, platoon arrivals", "QL-B from true queues"]
    assert [t.get_text() for t in ax.get_xticklabels()][-1] == "true\nqueues"
