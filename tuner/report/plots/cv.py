"""The connected-vehicle figures: the estimator experiment (the paper's Figs. 3-4 and
the p sweep of its errors) and QL-B's improvement against the penetration rate."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from tuner.report.plots import style


def estimation(
    observations: pd.DataFrame,
    errors: pd.DataFrame,
    path: Path,
    penetration: float = 0.5,
    cycles: int = 40,
) -> Path:
    """The estimator experiment (the paper's Figs. 3-4 and the p sweep).

    Top rows: for each rho, the true end-of-red queue and each estimator's
    value, cycle by cycle, for the first seed at `penetration`. Bottom row:
    each estimator's RMSE relative to the true mean queue against p, one line
    per rho. `observations` and `errors` are tuner.stages.estimation's frames.
    """
    rhos = sorted(observations["rho"].unique())
    estimators = [c for c in ("est1", "est2", "est3") if c in observations]
    ncols = 3
    nrows = -(-len(rhos) // ncols) + 1
    fig = Figure(figsize=(13, 3.2 * nrows))
    axes = fig.subplots(nrows, ncols, squeeze=False)
    first_seed = observations["seed"].min()
    styles = {"est1": ":", "est2": "--", "est3": "-."}
    for k, rho in enumerate(rhos):
        ax = axes[k // ncols][k % ncols]
        shown = (
            (observations["rho"] == rho)
            & (observations["seed"] == first_seed)
            & (observations["penetration"] == penetration)
        )
        frame = observations[shown].head(cycles)
        ax.plot(frame["cycle"] + 1, frame["true_veh"], color="black", lw=2, label="true queue")
        for name in estimators:
            ax.plot(frame["cycle"] + 1, frame[name], ls=styles[name], lw=1.4, label=name)
        ax.set_title(f"rho = {rho:g}, p = {penetration:g}")
        ax.set_xlabel("cycle")
        ax.set_ylabel("end-of-red queue (veh)")
        ax.grid(alpha=0.3)
    for k in range(len(rhos), (nrows - 1) * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=len(labels), frameon=False)
    for j, name in enumerate(estimators):
        ax = axes[-1][j]
        for rho in rhos:
            frame = errors[errors["rho"] == rho].sort_values("penetration")
            ax.plot(
                frame["penetration"],
                frame[f"{name}_rmse_pct"],
                marker="o",
                ms=3,
                label=f"rho = {rho:g}",
            )
        ax.set_title(f"{name}: error against penetration")
        ax.set_xlabel("CV penetration rate p")
        ax.set_ylabel("RMSE / true mean (%)")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        if j == 0:
            ax.legend(fontsize=8, ncol=2)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    return style.save(fig, path)


def penetration_sweep(lines: pd.DataFrame, path: Path, measure_label: str = "delay") -> Path:
    """QL-B's % improvement over typical control against the CV penetration rate.

    `lines` has one row per point: line (the legend label, e.g. "1-1, random
    arrivals"), penetration, improvement_pct, improvement_ci_low,
    improvement_ci_high (the error bar) and reference (bool: the true-queue
    result, drawn as a dashed level across the panel and as a point at the
    right, "true queues"). Lines are offset a little along x so that their
    error bars do not hide each other.
    """
    fig = Figure(figsize=(7.6, 4.8), layout="constrained")
    ax = fig.add_subplot()
    labels = list(dict.fromkeys(lines["line"]))
    rates = sorted(set(lines.loc[~lines["reference"], "penetration"]))
    true_x = (rates[-1] if rates else 1.0) + 0.12
    colors = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]
    width = 0.012 * (len(labels) - 1)
    for k, label in enumerate(labels):
        df = lines[lines["line"] == label]
        color = colors[k % len(colors)]
        dx = -width / 2 + 0.012 * k
        sweep = df[~df["reference"]].sort_values("penetration")
        x = sweep["penetration"].to_numpy(float) + dx
        y = sweep["improvement_pct"].to_numpy(float)
        err = np.vstack(
            [
                y - sweep["improvement_ci_low"].to_numpy(float),
                sweep["improvement_ci_high"].to_numpy(float) - y,
            ]
        )
        ax.errorbar(
            x,
            y,
            yerr=np.nan_to_num(err),
            color=color,
            marker="o",
            ms=5,
            lw=1.6,
            capsize=3,
            label=label,
        )
        ref = df[df["reference"]]
        if len(ref):
            r = ref.iloc[0]
            ax.axhline(r["improvement_pct"], color=color, lw=1, ls="--", alpha=0.6)
            rerr = [
                [r["improvement_pct"] - r["improvement_ci_low"]],
                [r["improvement_ci_high"] - r["improvement_pct"]],
            ]
            ax.errorbar(
                [true_x + dx],
                [r["improvement_pct"]],
                yerr=np.nan_to_num(rerr),
                color=color,
                marker="*",
                ms=11,
                capsize=3,
                ls="none",
            )
    ax.axhline(0, color="k", lw=0.7)
    if rates:
        ax.axvline((rates[-1] + true_x) / 2, color="#aaaaaa", lw=0.8, ls=":")
    ticks = [*rates, true_x]
    ax.set_xticks(ticks, [f"{p:g}" for p in rates] + ["true\nqueues"])
    ax.set_xlim(min(ticks) - 0.06, true_x + 0.06)
    ax.set_xlabel("connected-vehicle penetration rate p (QL-B's queues estimated from CVs)")
    ax.set_ylabel(f"QL-B's {measure_label} improvement over typical (%)")
    ax.grid(alpha=0.3)
    handles, names = ax.get_legend_handles_labels()
    handles.append(
        Line2D([], [], color="#555555", ls="--", marker="*", ms=10, label="QL-B from true queues")
    )
    names.append("QL-B from true queues")
    ax.legend(handles, names, fontsize=8.5, loc="best", framealpha=0.9)
    return style.save(fig, path)
