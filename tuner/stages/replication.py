"""Adaptive replication for the robustness stage (`seeds = { first = F, max = M,
until = "decided" }`): paired seeds are added `SEED_BATCH` at a time, and a cell
(a demand, scenario, arrival type and parameter source: the rows a table compares)
gets no more once it is decided, or has `max` seeds.

A cell is decided when every controller's paired comparison with the baseline on
delay is: its 95 % t-interval of the paired differences excludes 0 (a difference
shown), or is narrower than `DECIDED_FRACTION` of the baseline's mean on either
side (any difference is within the 2 % margin the report's equivalence claims use).
The decision at each step reads only the seeds of the steps before, so a resumed
stage adds the very seeds an uninterrupted one would.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

SEED_BATCH = 5  # paired seeds added to an undecided cell at a time
DECIDED_FRACTION = 0.02  # of the baseline's mean delay: the equivalence margin
UNTIL = ("all", "decided")


def is_decided(differences_s: Sequence[float], baseline_mean_s: float) -> bool:
    """Whether paired differences (s/veh) settle a comparison (module docstring)."""
    from scipy import stats  # lazily: scipy.stats takes 1-2 s to import

    n = len(differences_s)
    if n < 2:
        return False
    mean_s = statistics.fmean(differences_s)
    half_s = stats.t.ppf(0.975, n - 1) * statistics.stdev(differences_s) / math.sqrt(n)
    return abs(mean_s) > half_s or half_s < DECIDED_FRACTION * baseline_mean_s


def steps(seeds: Sequence[int]) -> list[tuple[int, ...]]:
    """The seeds in the order they are added: batches of `SEED_BATCH`."""
    return [tuple(seeds[k : k + SEED_BATCH]) for k in range(0, len(seeds), SEED_BATCH)]


def undecided(rows: pd.DataFrame, cells: set[tuple], seeds: set[int], baseline: str) -> set[tuple]:
    """Of `cells`, those not decided on `seeds`; `rows` are the stage's overall rows
    (`results.load_results`, street "overall"), a cell keyed by `CELL`."""
    mine = rows[rows["seed"].isin(seeds)]
    open_cells = set()
    for cell, group in mine.groupby(list(CELL)):
        if cell not in cells:
            continue
        delays = group.pivot_table(index="seed", columns="controller", values="delay_s")
        base = delays[baseline]
        others = [c for c in delays.columns if c != baseline]
        if not all(
            is_decided(list((delays[c] - base).dropna()), float(base.mean())) for c in others
        ):
            open_cells.add(cell)
    return open_cells | (cells - set(map(tuple, mine[list(CELL)].drop_duplicates().values)))


CELL = ("profile", "scenario", "arrivals", "params_source")
