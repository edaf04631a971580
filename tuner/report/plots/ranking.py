"""Controllers side by side, best at the top: the league against typical actuated
control, and a network site's delays beside its reference's."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from tuner.report.plots import style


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
        ax.axvline(0.0, color=style.CYCLE_COLOR, lw=0.8, ls="--")
        ax.set_yticks(range(len(order)), [labels.get(c, c) for c in order])
        ax.set_xlabel("delay improvement over typical control (%)")
        ax.set_title(f"{arrivals} arrivals")
        ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return style.save(fig, path)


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
        ax.axvline(1.0, color=style.CYCLE_COLOR, lw=0.8, ls="--")
        ax.set_yticks(y, labels)
        ax.set_xlabel("delay / the network's own program's")
        ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return style.save(fig, path)
