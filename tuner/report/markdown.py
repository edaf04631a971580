"""How the report writes numbers and markdown: one set of helpers for every section.

A missing number (None or NaN) is shown as a dash; "-0.00" loses its sign.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.stages import replication

DASH = "–"
ALIGN_MARKS = {"l": ":--", "r": "--:", "c": ":-:"}


@dataclass(frozen=True)
class Figure:
    """A PNG in the report directory and its caption."""

    file: str
    caption: str


def missing(value: object) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def no_negative_zero(text: str) -> str:
    """Drop the sign of "-0.00" (a tiny negative rounded away): there is no sign to read."""
    return text[1:] if text.startswith("-") and not text.strip("-0.,") else text


def num(value: float | None, digits: int = 2, signed: bool = False) -> str:
    """A number with `digits` decimals and thousands separators; `signed`: always a sign."""
    if missing(value):
        return DASH
    if signed:
        text = f"{value:+,.{digits}f}"
        return "+" + text[1:] if not text.strip("+-0.,") else text
    return no_negative_zero(f"{value:,.{digits}f}")


def p_value(value: float | None) -> str:
    if value is None or missing(value):
        return DASH
    return "<0.001" if value < 0.001 else f"{value:.3f}"


def ci(low: float | None, high: float | None, digits: int = 2) -> str:
    if missing(low) or missing(high):
        return DASH
    return f"[{num(low, digits)}, {num(high, digits)}]"


def paper_num(value: float | None, digits: int = 2, pct: bool = False) -> str:
    """A number as the paper prints it (percentages whole)."""
    if missing(value):
        return DASH
    return f"{value:.0f} %" if pct else f"{value:.{digits}f}"


def ours_and_paper(
    ours: float | None, paper: float | None, digits: int = 2, pct: bool = False
) -> str:
    """ "ours (paper's)", e.g. "21.00 (18.01)" or "13 % (12 %)"."""
    unit = " %" if pct else ""
    digits = 0 if pct else digits
    mine = num(ours, digits) + ("" if missing(ours) else unit)
    theirs = DASH if missing(paper) else f"{paper:.{digits}f}{unit}"
    return f"{mine} ({theirs})"


def table(headers: list[str], rows: list[list[str]], align: str | None = None) -> str:
    """A markdown table; `align` one letter per column (l, r, c), default l then r."""
    align = align or "l" + "r" * (len(headers) - 1)
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join(ALIGN_MARKS[a] for a in align) + "|"]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def image(figure: Figure) -> list[str]:
    """A figure's lines: the image, then its caption in italics."""
    return ["", f"![{figure.file}]({figure.file})", "", f"*{figure.caption}*"]


def params_text(row: Mapping[str, Any], controller: str) -> str:
    """A controller's parameters in a table cell, e.g. "gmax1 75 s, gmax2 15 s"; the
    paper's two as the paper writes them, any other by the registry's names."""
    if controller == registry.BASELINE:
        return f"gmax1 {row['gmax1']:.0f} s, gmax2 {row['gmax2']:.0f} s"
    if controller == registry.CHALLENGER:
        return f"beta {row['beta']:.2f}, LB1 {row['lb1']:.0f} s, LB2 {row['lb2']:.0f} s"
    parts = []
    for spec in registry.get(controller).parameters:
        value = row.get(spec.name)
        if value is None or pd.isna(value):
            continue
        number = f"{value:.0f}" if spec.integer else f"{value:.3g}"
        parts.append(f"{spec.name} {number}" + (" s" if spec.unit == "s" else ""))
    return ", ".join(parts) or "none"


def seed_range(seeds: list[int]) -> str:
    """ "seed 3", "seeds 10000-10003" or "seeds 1, 4, 9"."""
    if len(seeds) == 1:
        return f"seed {seeds[0]}"
    if seeds == list(range(seeds[0], seeds[-1] + 1)):
        return f"seeds {seeds[0]}-{seeds[-1]}"
    return "seeds " + ", ".join(str(s) for s in seeds)


def seeds_used(experiment: Experiment, results: pd.DataFrame) -> str:
    """With adaptive replication (`seeds.until = "decided"`), a list item (after a
    newline) giving how many held-out seeds each scenario and arrival type used; ""
    otherwise."""
    if experiment.robustness.until != "decided":
        return ""
    overall = results[results["street"] == "overall"]
    counts = overall.groupby(["scenario", "arrivals"])["seed"].nunique()
    cells = ", ".join(f"{scenario} {arrivals} {n}" for (scenario, arrivals), n in counts.items())
    return (
        f"\n- Seeds per row: added {replication.SEED_BATCH} at a time until the row's "
        "comparisons were decided (a 95 % CI excluding 0, or narrower than "
        f"{replication.DECIDED_FRACTION * 100:g} % of typical control's mean delay), up to "
        f"{len(experiment.robustness.seeds)} (`tuner.stages.replication`): {cells}."
    )


def tuned_minus(differences: pd.DataFrame, names: Mapping[str, str], reference: str) -> str:
    """The held-out delay of each tuned optimum minus its `reference`'s ("paper",
    "reference"), paired by seed: a table of `tables.tuning.tuned_vs_paper` rows."""
    rows = [
        [
            r.profile,
            names[r.controller],
            str(r.n),
            num(r.diff_mean, 2, True),
            ci(r.ci_low, r.ci_high),
            p_value(r.p_value),
            p_value(r.p_holm),
            f"+-{num(r.margin_s)}",
            ci(r.eq_ci_low, r.eq_ci_high),
        ]
        for r in differences.itertuples()
    ]
    return table(
        [
            "Profile",
            "Controller",
            "Seeds",
            f"Tuned - {reference} (s)",
            "95 % CI",
            "p",
            "p (Holm)",
            "Margin (s)",
            "90 % CI",
        ],
        rows,
        "llrrrrrrr",
    )
