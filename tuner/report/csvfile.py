"""Each report table as a CSV file with a fixed number format.

The same table gives the same bytes: "\\n" line ends, whole numbers for the
columns in INT_COLUMNS and for the paper's percentages, "%.4g" for p-values,
"%.4f" for every other float, and an empty cell for a missing number.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pandas as pd

from tuner.report.markdown import no_negative_zero

INT_COLUMNS = {
    "n",
    "heldout_seeds",
    "trials",
    "complete_trials",
    "pruned_trials",
    "simulations",
    "n_scenarios",
    "seed",
    "gmax1",
    "gmax2",
    "lb1",
    "lb2",
    "paper_typical",
    "cycles",
    "loss_n",
}
P_COLUMN_ENDINGS = ("_p", "p_holm", "tost_p")  # p-values: raw, Holm-adjusted, TOST


def cell(value: object, column: str) -> str:
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if math.isnan(value):
            return ""
        if column in INT_COLUMNS or (column.startswith("paper_") and column.endswith("pct")):
            return str(int(round(value)))
        if column.endswith(P_COLUMN_ENDINGS) or column == "p_value":
            return f"{value:.4g}"
        return no_negative_zero(f"{value:.4f}")
    return str(value)


def write_csv(df: pd.DataFrame, path: Path) -> Path:
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(df.columns)
        for row in df.itertuples(index=False):
            writer.writerow([cell(v, c) for v, c in zip(row, df.columns)])
    return path
