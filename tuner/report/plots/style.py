"""What every figure shares: the resolution, the colours and labels of controllers and
streets, the legend's row order, and how a figure is saved."""

from __future__ import annotations

from pathlib import Path
from typing import TypeVar

from matplotlib.figure import Figure

from tuner.controllers import registry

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
Handle = TypeVar("Handle")
Label = TypeVar("Label")


def rowwise(
    handles: list[Handle], labels: list[Label], ncols: int
) -> tuple[list[Handle], list[Label]]:
    """Reorder legend entries so that they read left to right, row by row
    (matplotlib fills a multi-column legend column by column)."""
    n = len(handles)
    rows = -(-n // ncols)
    order = [r * ncols + c for c in range(ncols) for r in range(rows) if r * ncols + c < n]
    return [handles[i] for i in order], [labels[i] for i in order]


def save(fig: Figure, path: Path) -> Path:
    """Write `fig` to `path` as a PNG (its folder made if missing); `path`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    # No "Software" chunk: the PNG then depends only on the data and the matplotlib version.
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    return path
