"""The tuning's figures: each study's convergence (training delay against the
simulations used) and its trials in parameter space."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from tuner.report.plots import style

PARAM_LABELS = {
    "gmax1": "gmax1, major max green (s)",
    "gmax2": "gmax2, minor max green (s)",
    "beta": "beta (s/veh)",
    "lb1": "LB1, major lower bound (s)",
    "lb2": "LB2, minor lower bound (s)",
}


def convergence(
    panels: list[dict[str, Any]], path: Path, ncols: int = 2, reference: str = "paper's Table 4"
) -> Path:
    """Mean training delay of each trial against the simulations used so far.

    Each panel is a dict: title, trials (DataFrame: cum_simulations, value,
    pruned, paper, best_so_far), and optionally grid_simulations (int). Complete
    trials are filled dots, pruned trials hollow grey circles (their value is
    the partial mean over the seeds they ran), the enqueued reference trial
    (column paper; `reference` names it in the legend) a star, the best-so-far a
    step line.
    """
    nrows = -(-len(panels) // ncols)
    ncols = min(ncols, len(panels))
    fig = Figure(figsize=(5.0 * ncols, 3.4 * nrows + 0.6), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    for ax in axes.flat[len(panels) :]:
        ax.set_visible(False)
    for ax, panel in zip(axes.flat, panels):
        df = panel["trials"]
        done = df[~df["pruned"]]
        pruned = df[df["pruned"]]
        ax.step(
            df["cum_simulations"],
            df["best_so_far"],
            where="post",
            color="k",
            lw=1.4,
            label="best so far",
        )
        ax.plot(
            done["cum_simulations"],
            done["value"],
            ls="none",
            marker="o",
            ms=4.5,
            color="#1f77b4",
            label="complete trial",
        )
        ax.plot(
            pruned["cum_simulations"],
            pruned["value"],
            ls="none",
            marker="o",
            ms=5,
            mfc="none",
            mec="#888888",
            label="pruned trial (partial mean)",
        )
        paper = df[df["paper"]]
        ax.plot(
            paper["cum_simulations"],
            paper["value"],
            ls="none",
            marker="*",
            ms=12,
            color="#ff7f0e",
            mec="k",
            mew=0.5,
            label=f"{reference} trial",
        )
        values = df["value"].dropna()
        if len(values):
            best = float(df["best_so_far"].min())
            top = float(np.percentile(values, 90))
            span = max(top - best, 0.05 * max(best, 1.0))
            ax.set_ylim(best - 0.08 * span, top + 0.15 * span)
        ax.set_xlim(left=0)
        ax.set_title(panel["title"], fontsize=10, loc="left")
        ax.set_xlabel("simulations used (cumulative)")
        ax.set_ylabel("mean training delay (s/veh)")
        ax.grid(alpha=0.3)
    handles = [
        Line2D([], [], color="k", lw=1.4, label="best so far"),
        Line2D([], [], ls="none", marker="o", color="#1f77b4", label="complete trial"),
        Line2D(
            [],
            [],
            ls="none",
            marker="o",
            mfc="none",
            mec="#888888",
            label="pruned trial (partial mean)",
        ),
        Line2D(
            [],
            [],
            ls="none",
            marker="*",
            ms=12,
            color="#ff7f0e",
            mec="k",
            mew=0.5,
            label=f"{reference} trial",
        ),
    ]
    fig.legend(handles=handles, loc="outside upper center", ncols=4, fontsize=8.5, frameon=False)
    return style.save(fig, path)


def landscape(
    trials: pd.DataFrame,
    params: list[str],
    best: Mapping[str, float] | None,
    paper: Mapping[str, float] | None,
    title: str,
    path: Path,
    reference: str = "paper's Table 4",
) -> Path:
    """Trials in parameter space, coloured by mean training delay.

    `trials` has one column per parameter plus value and pruned. With two
    parameters one panel; with three, the three pairs. Colours are clipped at
    the 90th percentile so a few gridlocked candidates do not wash out the rest.
    `paper`: reference parameters to mark, named `reference` in the legend.
    """
    pairs = (
        [(params[0], params[1])]
        if len(params) == 2
        else [(params[1], params[2]), (params[0], params[1]), (params[0], params[2])]
    )
    fig = Figure(figsize=(4.4 * len(pairs) + 1.2, 4.3), layout="constrained")
    axes = fig.subplots(1, len(pairs), squeeze=False)[0]
    done = trials[~trials["pruned"]]
    pruned = trials[trials["pruned"]]
    values = done["value"].to_numpy(dtype=float)
    vmin = float(values.min()) if len(values) else 0.0
    vmax = float(np.percentile(values, 90)) if len(values) else 1.0
    vmax = max(vmax, vmin + 1e-6)
    scatter = None
    for ax, (px, py) in zip(axes, pairs):
        ax.scatter(
            pruned[px],
            pruned[py],
            s=22,
            facecolors="none",
            edgecolors="#999999",
            lw=0.8,
            label="pruned trial",
        )
        scatter = ax.scatter(
            done[px],
            done[py],
            c=values,
            cmap="viridis_r",
            vmin=vmin,
            vmax=vmax,
            s=30,
            edgecolors="k",
            linewidths=0.3,
            label="complete trial",
        )
        if best:
            ax.plot(
                best[px],
                best[py],
                ls="none",
                marker="*",
                ms=20,
                color="#ff7f0e",
                mec="k",
                mew=0.7,
                label="tuned optimum",
            )
        if paper:
            ax.plot(
                paper[px],
                paper[py],
                ls="none",
                marker="X",
                ms=10,
                color="#d62728",
                mec="w",
                mew=0.8,
                label=reference,
            )
        ax.set_xlabel(PARAM_LABELS.get(px, px))
        ax.set_ylabel(PARAM_LABELS.get(py, py))
        ax.margins(0.08)
        ax.grid(alpha=0.3)
    if scatter is not None and len(values):
        bar = fig.colorbar(scatter, ax=list(axes), extend="max", shrink=0.9)
        bar.set_label("mean training delay (s/veh)")
    handles = [
        Line2D(
            [],
            [],
            ls="none",
            marker="o",
            ms=6,
            mfc="#bbbbbb",
            mec="k",
            mew=0.3,
            label="complete trial (colour: delay)",
        ),
        Line2D(
            [], [], ls="none", marker="o", ms=5, mfc="none", mec="#999999", label="pruned trial"
        ),
    ]
    if best:
        handles.append(
            Line2D(
                [],
                [],
                ls="none",
                marker="*",
                ms=14,
                color="#ff7f0e",
                mec="k",
                mew=0.7,
                label="tuned optimum",
            )
        )
    if paper:
        handles.append(
            Line2D(
                [],
                [],
                ls="none",
                marker="X",
                ms=9,
                color="#d62728",
                mec="w",
                mew=0.8,
                label=reference,
            )
        )
    ncols = 4 if len(pairs) > 1 else 2  # one panel is too narrow for one row
    handles, _ = style.rowwise(handles, [h.get_label() for h in handles], ncols)
    fig.legend(
        handles=handles, loc="outside lower center", ncols=ncols, fontsize=8.5, frameon=False
    )
    fig.suptitle(title, fontsize=11)
    return style.save(fig, path)
