"""The report's calibration section: where the intersection's simulation settings came
from, each target observed against simulated on held-out seeds, and the validation rows
(tuner.report.intersection.validation)."""

from __future__ import annotations

import math
import statistics as stats
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.inputs import ScoreRow
from tuner.report.intersection.validation import MEASURE_NAMES, areas_section, validation_summary
from tuner.site.intersection import Intersection


def _score_rows(rows: Iterable[ScoreRow], weights: bool) -> list[list[str]]:
    out: list[list[str]] = []
    for r in rows:
        measure: str = r["measure"]
        digits = 0 if measure == "saturation_flow_veh_h" else 2
        out.append(
            [
                r["label"],
                MEASURE_NAMES.get(measure, measure),
                r["street"],
                *([f"{r['weight']:g}"] if weights else []),
                md.num(r["observed"], digits),
                md.num(r["simulated"], digits),
                md.ci(r["ci_low"], r["ci_high"], digits),
                f"{r['error_pct']:+.1f} %",
            ]
        )
    return out


def delay_errors(rows: Iterable[ScoreRow]) -> dict[str, Any]:
    """|error| of the calibration delays: median, largest, largest except 1-1."""
    delays = {
        r["label"]: abs(r["error_pct"])
        for r in rows
        if r["role"] == "calibration" and r["measure"] == "delay_s"
    }
    if not delays:
        return {}
    others = [e for label, e in delays.items() if label != "1-1"]
    return {
        "n": len(delays),
        "median": stats.median(delays.values()),
        "max": max(delays.values()),
        "max_label": max(delays, key=lambda label: delays[label]),
        "max_except_1_1": max(others) if others else math.nan,
    }


def _seeds(seeds: Sequence[int] | None) -> str:
    if not seeds:
        return "?"
    return f"{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])


def _platoon_puzzle(scenarios: tuple[str, ...] = ("1-2", "2-1", "2-2")) -> str:
    """Why the paper's platoon rows of these scenarios can hardly be the subject
    intersection's alone: its Table 6 against its Table 5 for the same demands."""

    def span(arrivals: str, measure: str) -> tuple[float, float]:
        values = []
        for k in scenarios:
            row = pv.paper_row(arrivals, k)
            assert row is not None  # scenarios of the paper's tables
            values.append(row[f"{measure}_typ"])
        return min(values), max(values)

    delay_p, stops_p = span("platoon", "delay_s"), span("platoon", "stops")
    delay_r, stops_r = span("random", "delay_s"), span("random", "stops")
    return (
        f"Table 6's platoon delays of {delay_p[0]:.0f}-{delay_p[1]:.0f} s with "
        f"{stops_p[0]:.0f}-{stops_p[1]:.0f} stops per vehicle in {', '.join(scenarios[:-1])} "
        f"and {scenarios[-1]}, where the same demands with random arrivals average "
        f"{delay_r[0]:.0f}-{delay_r[1]:.0f} s and {stops_r[0]:.1f}-{stops_r[1]:.1f} stops, "
        "can hardly come from the subject intersection alone."
    )


def calibration(
    intersection: Intersection,
    intersection_file: Path,
    scores: Sequence[ScoreRow] | None,
    paper: bool = True,
    area_scores: Mapping[str, Sequence[ScoreRow]] | None = None,
) -> str:
    """Where the settings came from, each target observed against simulated on
    held-out seeds, and the validation rows (never fitted). `scores`: the held-out
    scores file's rows (tuner.report.inputs.load_scores), or None; `area_scores`:
    rows scored in other evaluation areas, by area; `paper`: say what the paper's
    validation rows tell."""
    sim = intersection.simulation
    settings = f"step {sim.step_length_s:g} s, " + ", ".join(
        f"{k} {v:g}" for k, v in sim.vehicle.items()
    )
    lines = ["## Calibration of the simulated intersection", ""]
    provenance = intersection.calibration
    if not provenance:
        return "\n".join(
            lines
            + [
                f"`{intersection_file.name}` is not calibrated: its settings ({settings}) are as "
                "written. `tuner calibrate` fits them to observed values; the paper's are in "
                "`scenarios/calibration/paper.toml`.",
            ]
        )
    lines.append(
        f"`{intersection_file.name}` holds the `{Path(str(provenance.get('base'))).stem}` site "
        "with simulation "
        f"settings fitted by `tuner calibrate {provenance.get('source')}` "
        f"({provenance.get('sumo')}): {settings}. The search ran "
        f"{provenance.get('trials')} trials ({provenance.get('pruned')} pruned), "
        f"{provenance.get('simulations'):,} simulations on training seeds "
        f"{_seeds(provenance.get('training_seeds'))}, minimising the "
        f"{provenance.get('objective', 'error')} (best "
        f"{provenance.get('objective_value', math.nan):.3f}). "
        f"Saturation flow of these settings: **{provenance.get('saturation_flow_veh_h', 0):,.0f}"
        " veh/h** per lane (queue discharge at the stop line, held-out seeds)."
    )
    if scores is None:
        return "\n".join(
            lines
            + [
                "",
                f"Its scores file ({provenance.get('scores')}) is missing: rerun `make calibrate`.",
            ]
        )
    fitted = [r for r in scores if r["role"] == "calibration"]
    validation = [r for r in scores if r["role"] == "validation"]
    own_area = scores[0]["area"] if scores else intersection.evaluation.area
    by_area = {own_area: scores, **(area_scores or {})}
    summary_headers, summary = validation_summary(by_area)
    seeds = fitted[0]["seeds"] if fitted else "?"
    errors = delay_errors(scores)
    lines += [
        "",
        f"Every target on {seeds} held-out seeds (simulated mean and 95 % "
        "t-interval over seeds; error = simulated / observed - 1).",
    ]
    if errors:
        lines.append(
            f"Delays: median |error| **{errors['median']:.1f} %** over the {errors['n']} targets, "
            f"largest {errors['max']:.1f} % ({errors['max_label']}), largest except 1-1 "
            f"{errors['max_except_1_1']:.1f} %."
        )
    headers = ["Target", "Measure", "Street", "Observed", "Simulated", "95 % CI", "Error"]
    if not paper:  # the engineer's report: the intersection's record, folded away
        lines += [
            "",
            "<details><summary>Every target (weight 0: scored, not fitted)</summary>",
            "",
            md.table([*headers[:3], "Weight", *headers[3:]], _score_rows(fitted, True), "lllrrrrr"),
            "",
            "</details>",
        ]
        if validation:
            rows = [
                [f"{r['label']} {r['arrivals']} {r['controller']}", *row[1:]]
                for r, row in zip(validation, _score_rows(validation, False))
            ]
            lines += [
                "",
                "<details><summary>Validation rows, never fitted (median |error| "
                "per group first)</summary>",
                "",
                md.table(summary_headers, summary, "llr" + "r" * (len(summary_headers) - 3)),
                "",
                md.table(headers, rows, "lllrrrr"),
                "",
                "</details>",
            ]
        return "\n".join(lines)
    lines += [
        "",
        "Weight 0: scored and shown, not fitted.",
        "",
        md.table([*headers[:3], "Weight", *headers[3:]], _score_rows(fitted, True), "lllrrrrr"),
    ]
    if validation:
        areas = ", ".join(f"`{a}`" for a in by_area)
        where = (
            f"Scored in the evaluation areas {areas} (see below)."
            if len(by_area) > 1
            else f"Scored in the `{intersection.evaluation.area}` evaluation area; `tuner "
            "calibrate --score-area AREA` scores them in another."
        )
        lines += [
            "",
            "### Validation: rows the calibration never saw",
            "",
            "The paper's other columns, simulated on the calibrated intersection with the "
            "paper's Table 4 parameters: none of them enters the objective. "
            + _platoon_puzzle()
            + " "
            + where,
            "",
        ]
        lines += [
            md.table(summary_headers, summary, "llr" + "r" * (len(summary_headers) - 3)),
            *areas_section(by_area),
            "",
        ]
        rows = [
            [f"{r['label']} {r['arrivals']} {r['controller']}", *row[1:]]
            for r, row in zip(validation, _score_rows(validation, False))
        ]
        lines += [
            "<details><summary>Every validation row</summary>",
            "",
            md.table(headers, rows, "lllrrrr"),
            "",
            "</details>",
        ]
    return "\n".join(lines)
