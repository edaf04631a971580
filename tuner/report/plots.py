"""The report's figures, drawn with matplotlib's Agg canvas (no display needed).

Plotting only: every function takes data already computed by tuner.report
(plain DataFrames and dicts) and writes one PNG. No averaging, no statistics.
Figures are built on `matplotlib.figure.Figure` rather than pyplot, so nothing
global changes and no GUI backend is ever touched.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from tuner.controllers import registry
from tuner.simulation.measures import Cycle

DPI = 110
CONTROLLER_LABELS = {name: c.figure_label for name, c in registry.CONTROLLERS.items()}
# Matplotlib's tab10 with red second, assigned in the registry's order (the baseline blue).
PALETTE = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#9467bd",
    "#ff7f0e",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)
CONTROLLER_COLORS = {name: PALETTE[k % len(PALETTE)] for k, name in enumerate(registry.CONTROLLERS)}
STREET_COLORS = {"major": "#2ca02c", "minor": "#9467bd"}
CYCLE_COLOR = "#404040"
PARAM_LABELS = {
    "gmax1": "gmax1, major max green (s)",
    "gmax2": "gmax2, minor max green (s)",
    "beta": "beta (s/veh)",
    "lb1": "LB1, major lower bound (s)",
    "lb2": "LB2, minor lower bound (s)",
}
SERIES_LABELS = {
    "delay_s": "average delay (s/veh)",
    "queue_m": "average queue (m)",
    "stops": "stops per vehicle",
}
Handle = TypeVar("Handle")
Label = TypeVar("Label")


def _rowwise(
    handles: list[Handle], labels: list[Label], ncols: int
) -> tuple[list[Handle], list[Label]]:
    """Reorder legend entries so that they read left to right, row by row
    (matplotlib fills a multi-column legend column by column)."""
    n = len(handles)
    rows = -(-n // ncols)
    order = [r * ncols + c for c in range(ncols) for r in range(rows) if r * ncols + c < n]
    return [handles[i] for i in order], [labels[i] for i in order]


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    # No "Software" chunk: the PNG then depends only on the data and the matplotlib version.
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    return path


def green_times(cycles: Mapping[str, Sequence[Cycle]], title: str, path: Path) -> Path:
    """Green times and cycle lengths by cycle (the paper's Figs. 9-10).

    `cycles` maps controller (the paper's two) to its run's complete cycles, numbered
    from 1 on the x axis. One panel per controller in the registry's order, sharing
    both axes.
    """
    controllers = [c for c in registry.CONTROLLERS if c in cycles]
    fig = Figure(figsize=(9.0, 2.9 * len(controllers) + 1.0), layout="constrained")
    axes = fig.subplots(len(controllers), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    for ax, controller in zip(axes, controllers):
        run = cycles[controller]
        x = np.arange(1, len(run) + 1)
        ax.plot(x, [c.length_s for c in run], color=CYCLE_COLOR, lw=1.6, label="cycle length")
        for street in ("major", "minor"):
            color = STREET_COLORS[street]
            greens = [c.green(street) for c in run]
            ax.plot(
                x,
                [g.green_s for g in greens],
                color=color,
                lw=1.4,
                marker="o",
                ms=2.5,
                label=f"{street} green",
            )
            ax.step(
                x,
                [math.nan if g.max_green_s is None else g.max_green_s for g in greens],
                where="mid",
                color=color,
                lw=1.0,
                ls="--",
                alpha=0.8,
                label=f"{street} max green",
            )
            out = [(k, g.green_s) for k, g in zip(x, greens) if g.max_out]
            ax.plot(
                [k for k, _ in out],
                [green_s for _, green_s in out],
                ls="none",
                marker="x",
                ms=6,
                mew=1.4,
                color=color,
                label=f"{street} max-out",
            )
        ax.set_title(CONTROLLER_LABELS[controller], fontsize=10, loc="left")
        ax.set_ylabel("time (s)")
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
    # The QL max green can reach its upper bound (300 s) when a queue is long; what
    # matters is the green actually shown, which never exceeds the cycle, and the
    # baseline's fixed max greens.
    tops = [max(c.length_s for c in cycles[controller]) for controller in controllers]
    if registry.BASELINE in cycles:
        fixed = cycles[registry.BASELINE]
        tops += [g.max_green_s for c in fixed for g in c.greens if g.max_green_s]
    axes[-1].set_ylim(0, 1.08 * float(np.nanmax(tops)))
    axes[-1].set_xlabel("cycle number")
    axes[-1].set_xlim(0.5, max(len(cycles[c]) for c in controllers) + 0.5)
    handles, labels = axes[0].get_legend_handles_labels()
    handles, labels = _rowwise(handles, labels, 4)
    fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize=8.5, frameon=False)
    fig.suptitle(title, fontsize=11)
    return _save(fig, path)


def time_series(series: pd.DataFrame, title: str, path: Path) -> Path:
    """Delay, queue and stops over time per street, both controllers (Figs. 7-8).

    `series` has one row per controller, street and bin: controller, street,
    begin_s, bin_s, delay_s, queue_m, stops (already averaged over seeds).
    Rows: delay, queue, stops; columns: major, minor street.
    """
    measures = ("delay_s", "queue_m", "stops")
    streets = ("major", "minor")
    controllers = [c for c in registry.CONTROLLERS if c in set(series["controller"])]
    fig = Figure(figsize=(9.5, 8.0), layout="constrained")
    axes = fig.subplots(len(measures), len(streets), sharex=True, squeeze=False)
    letters = iter("abcdef")
    for i, measure in enumerate(measures):
        for j, street in enumerate(streets):
            ax = axes[i, j]
            for controller in controllers:
                df = series[(series["controller"] == controller) & (series["street"] == street)]
                if df.empty:
                    continue
                df = df.sort_values("begin_s")
                mid_min = (df["begin_s"] + df["bin_s"] / 2) / 60.0
                ax.plot(
                    mid_min,
                    df[measure],
                    marker="o",
                    ms=3,
                    lw=1.5,
                    color=CONTROLLER_COLORS[controller],
                    label=CONTROLLER_LABELS[controller],
                )
            ax.set_title(f"({next(letters)}) {street} street", fontsize=9.5, loc="left")
            ax.set_ylabel(SERIES_LABELS[measure])
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
            if i == len(measures) - 1:
                ax.set_xlabel("time (min), middle of each 5-minute bin")
    end_min = float((series["begin_s"] + series["bin_s"]).max()) / 60.0
    axes[0, 0].set_xlim(0, end_min)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=11)
    return _save(fig, path)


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
    return _save(fig, path)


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
    handles, _ = _rowwise(handles, [h.get_label() for h in handles], ncols)
    fig.legend(
        handles=handles, loc="outside lower center", ncols=ncols, fontsize=8.5, frameon=False
    )
    fig.suptitle(title, fontsize=11)
    return _save(fig, path)


def improvements(points: pd.DataFrame, path: Path, highlight_label: str = "") -> Path:
    """Our % improvement against the paper's, one point per scenario and measure.

    `points` has arrivals, measure (label), scenario, paper_pct, ours_pct and
    highlight (bool: ring the point; the ring's legend entry is
    `highlight_label`). One panel per arrival type; the diagonal is perfect
    agreement.
    """
    arrivals = [a for a in ("random", "platoon") if a in set(points["arrivals"])]
    fig = Figure(figsize=(5.0 * len(arrivals) + 0.4, 4.6), layout="constrained")
    axes = fig.subplots(1, len(arrivals), squeeze=False)[0]
    markers = {"AvgDelay (s)": "o", "NStops": "s", "AvgQueue (m)": "^"}
    lo = float(min(points["paper_pct"].min(), points["ours_pct"].min(), 0.0))
    hi = float(max(points["paper_pct"].max(), points["ours_pct"].max(), 0.0))
    pad = 0.06 * max(hi - lo, 1.0)
    for ax, arrival in zip(axes, arrivals):
        df = points[points["arrivals"] == arrival]
        ax.plot(
            [lo - pad, hi + pad],
            [lo - pad, hi + pad],
            color="#888888",
            lw=1,
            ls="--",
            label="ours = paper",
        )
        ax.axhline(0, color="k", lw=0.6)
        ax.axvline(0, color="k", lw=0.6)
        for measure, marker in markers.items():
            m = df[df["measure"] == measure]
            ax.plot(
                m["paper_pct"],
                m["ours_pct"],
                ls="none",
                marker=marker,
                ms=6,
                alpha=0.85,
                label=measure,
            )
        ringed = df[df["highlight"]]
        if len(ringed):
            ax.plot(
                ringed["paper_pct"],
                ringed["ours_pct"],
                ls="none",
                marker="o",
                ms=13,
                mfc="none",
                mec="k",
                mew=1.0,
                label=highlight_label,
            )
        ax.set_xlim(lo - pad, hi + pad)
        ax.set_ylim(lo - pad, hi + pad)
        ax.set_aspect("equal")
        ax.set_title(f"{arrival} arrivals", fontsize=10, loc="left")
        ax.set_xlabel("paper's improvement of QL-B over typical (%)")
        ax.set_ylabel("our improvement (%)")
        ax.grid(alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(
        handles, labels, loc="outside upper center", ncols=len(handles), fontsize=8.5, frameon=False
    )
    return _save(fig, path)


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
    return _save(fig, path)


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
    return _save(fig, path)


def league(points: pd.DataFrame, labels: dict[str, str], path: Path) -> Path:
    """Each controller's delay against typical actuated control, one panel per
    arrival type: one dot per scenario (its % improvement, positive = less
    delay), a bar at the median, controllers sorted by it (best at the top).

    `points`: arrivals, scenario, controller, improvement_pct; `labels` names
    the controllers.
    """
    panels = list(dict.fromkeys(points["arrivals"]))
    fig = Figure(figsize=(5.2 * len(panels), 0.5 * points["controller"].nunique() + 1.6))
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, arrivals in zip(axes, panels):
        sub = points[points["arrivals"] == arrivals]
        order = sub.groupby("controller")["improvement_pct"].median().sort_values().index
        for y, controller in enumerate(order):
            values = sub.loc[sub["controller"] == controller, "improvement_pct"]
            ax.scatter(values, np.full(len(values), y), s=14, alpha=0.6, color="#1f77b4")
            ax.plot([values.median()] * 2, [y - 0.3, y + 0.3], color="black", lw=2)
        ax.axvline(0.0, color=CYCLE_COLOR, lw=0.8, ls="--")
        ax.set_yticks(range(len(order)), [labels.get(c, c) for c in order])
        ax.set_xlabel("delay improvement over typical control (%)")
        ax.set_title(f"{arrivals} arrivals")
        ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


def site_delays(
    delays: pd.DataFrame,
    ratios: dict[str, float],
    reference: dict[str, float],
    simulators: tuple[str, str],
    path: Path,
) -> Path:
    """A network site's controllers: mean delay with its CI (left, best at the top),
    and each one's ratio to the network's own program beside the reference's
    ratios (right; `simulators` names tuner's and the reference's).

    `delays`: label, delay_s, delay_s_ci_low, delay_s_ci_high, sorted best first.
    """
    panels = 2 if reference else 1
    rows = max(len(delays), len(reference))
    fig = Figure(figsize=(5.2 * panels, 0.45 * rows + 1.6))
    axes = fig.subplots(1, panels, squeeze=False)[0]
    ax = axes[0]
    y = np.arange(len(delays))[::-1]
    err = [
        delays["delay_s"] - delays["delay_s_ci_low"],
        delays["delay_s_ci_high"] - delays["delay_s"],
    ]
    ax.barh(y, delays["delay_s"], xerr=err, color="#1f77b4", capsize=3)
    ax.set_yticks(y, delays["label"])
    ax.set_xlabel("average delay (s/veh), held-out seeds")
    ax.grid(axis="x", alpha=0.3)
    if reference:
        ax = axes[1]
        labels = [
            *(f"{label} (tuner, {simulators[0]})" for label in ratios),
            *(f"{label} ({simulators[1]})" for label in reference),
        ]
        values = [*ratios.values(), *reference.values()]
        colors = ["#1f77b4"] * len(ratios) + ["#ff7f0e"] * len(reference)
        y = np.arange(len(values))[::-1]
        ax.barh(y, values, color=colors)
        ax.axvline(1.0, color=CYCLE_COLOR, lw=0.8, ls="--")
        ax.set_yticks(y, labels)
        ax.set_xlabel("delay / the network's own program's")
        ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)
