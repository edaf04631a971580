"""The paper's figures over one run and across its scenarios: green times and cycle
lengths by cycle (Figs. 9-10), the measures over time (Figs. 7-8), and our % improvements
against the paper's."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from tuner.controllers import registry
from tuner.report.plots import style
from tuner.simulation.measures import Cycle

SERIES_LABELS = {
    "delay_s": "average delay (s/veh)",
    "queue_m": "average queue (m)",
    "stops": "stops per vehicle",
}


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
        ax.plot(x, [c.length_s for c in run], color=style.CYCLE_COLOR, lw=1.6, label="cycle length")
        for street in ("major", "minor"):
            color = style.STREET_COLORS[street]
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
        ax.set_title(style.CONTROLLER_LABELS[controller], fontsize=10, loc="left")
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
    handles, labels = style.rowwise(handles, labels, 4)
    fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize=8.5, frameon=False)
    fig.suptitle(title, fontsize=11)
    return style.save(fig, path)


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
                    color=style.CONTROLLER_COLORS[controller],
                    label=style.CONTROLLER_LABELS[controller],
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
    return style.save(fig, path)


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
    return style.save(fig, path)
