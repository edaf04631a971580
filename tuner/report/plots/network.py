"""A network site's picture: the net's edges, each controlled light a marker at its
junction, coloured by the delay a controller saves there."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from tuner.report.plots import style

EDGE_COLOR = "#b0b0b0"
NOT_MEASURED = "#ffffff"  # a light where no saving was measured: a hollow marker
_LABEL_CHARS = 14  # a light's id is shortened to this many characters beside its marker


def network_map(
    lines: Sequence[Sequence[tuple[float, float]]],
    lights: pd.DataFrame,
    colour_label: str,
    path: Path,
) -> Path:
    """The edges as thin grey `lines` (each a shape's points, m), and a marker per
    light at its position, coloured by its `saved_s` on a scale symmetric about zero
    (green: less delay, red: more; hollow where NaN), named by its id, with a colour
    bar labelled `colour_label`.

    `lights`: light, x, y, saved_s.
    """
    xs = [x for line in lines for x, _ in line] + list(lights["x"])
    ys = [y for line in lines for _, y in line] + list(lights["y"])
    width, height = max(np.ptp(xs), 1.0), max(np.ptp(ys), 1.0)
    aspect = min(max(height / width, 0.4), 2.0)
    fig = Figure(figsize=(7.0, 7.0 * aspect * 0.9 + 0.6))
    ax = fig.subplots()
    ax.add_collection(LineCollection(lines, colors=EDGE_COLOR, linewidths=0.6, zorder=1))
    saved = lights["saved_s"].to_numpy(dtype=float)
    measured = ~np.isnan(saved)
    top = float(np.abs(saved[measured]).max()) if measured.any() else 0.0
    norm = Normalize(-top or -1.0, top or 1.0)
    dots = ax.scatter(
        lights["x"][measured],
        lights["y"][measured],
        c=saved[measured],
        cmap="RdYlGn",
        norm=norm,
        s=90,
        edgecolors=style.CYCLE_COLOR,
        linewidths=0.8,
        zorder=3,
    )
    ax.scatter(
        lights["x"][~measured],
        lights["y"][~measured],
        s=90,
        facecolors=NOT_MEASURED,
        edgecolors=style.CYCLE_COLOR,
        linewidths=0.8,
        zorder=3,
    )
    for r in lights.itertuples():
        ax.annotate(
            _short(str(r.light)),
            (r.x, r.y),
            xytext=(5, 5),
            textcoords="offset points",
            fontsize=6,
            color=style.CYCLE_COLOR,
            zorder=4,
        )
    margin = 0.04 * max(width, height)
    ax.set_xlim(min(xs) - margin, max(xs) + margin)
    ax.set_ylim(min(ys) - margin, max(ys) + margin)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.colorbar(dots, ax=ax, label=colour_label, shrink=0.8)
    fig.tight_layout()
    return style.save(fig, path)


def _short(light: str) -> str:
    """A light's id, cut to `_LABEL_CHARS` characters with an ellipsis."""
    keep = max(1, _LABEL_CHARS - 1)
    return light if len(light) <= _LABEL_CHARS else light[:keep] + "\u2026"
