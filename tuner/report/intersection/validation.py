"""The calibration's validation rows, never fitted: their median and largest error per
arrival type, controller and measure, and the paper's Table 6 scored in each evaluation
area (which area fits its delays better)."""

from __future__ import annotations

import statistics as stats
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from tuner.controllers import registry
from tuner.report import markdown as md
from tuner.report.inputs import ScoreRow
from tuner.report.labels import CONTROLLER_NAMES

MEASURE_NAMES = {
    "delay_s": "delay (s/veh)",
    "stops": "stops/veh",
    "queue_m": "queue (m)",
    "saturation_flow_veh_h": "saturation flow (veh/h)",
}
CONTROLLER_ORDER = {name: k for k, name in enumerate(registry.CONTROLLERS)}


def _validation(
    rows: Iterable[ScoreRow], arrivals: str, controller: str, measure: str
) -> dict[str, ScoreRow]:
    """The validation rows of one arrival type, controller and measure, by label."""
    return {
        r["label"]: r
        for r in rows
        if r["role"] == "validation"
        and r["arrivals"] == arrivals
        and r["controller"] == controller
        and r["measure"] == measure
    }


def validation_summary(
    by_area: Mapping[str, Sequence[ScoreRow]],
) -> tuple[list[str], list[list[str]]]:
    """Headers and rows: median and largest |error| per arrival type, controller
    and measure, one pair of columns per evaluation area when there are several."""
    validation = [r for r in next(iter(by_area.values())) if r["role"] == "validation"]
    groups = sorted(
        {(r["arrivals"], r["controller"]) for r in validation},
        key=lambda g: (g[0] != "random", CONTROLLER_ORDER.get(g[1], len(CONTROLLER_ORDER))),
    )
    rows = []
    for arrivals, controller in groups:
        for measure in ("delay_s", "stops", "queue_m"):
            errs = [
                [
                    abs(r["error_pct"])
                    for r in _validation(rows_, arrivals, controller, measure).values()
                ]
                for rows_ in by_area.values()
            ]
            if all(errs):
                name = CONTROLLER_NAMES.get(controller, controller)
                rows.append(
                    [
                        f"{name}, {arrivals} arrivals",
                        MEASURE_NAMES[measure],
                        str(len(errs[0])),
                        *(f"{stats.median(e):.1f} %" for e in errs),
                        *(f"{max(e):.1f} %" for e in errs),
                    ]
                )
    names = [f", `{a}`" if len(by_area) > 1 else "" for a in by_area]
    headers = [
        "Rows",
        "Measure",
        "n",
        *(f"Median |error|{n}" for n in names),
        *(f"Largest |error|{n}" for n in names),
    ]
    return headers, rows


def area_fit(by_area: Mapping[str, Sequence[ScoreRow]]) -> dict[str, dict[str, Any]]:
    """Table 6 (the platoon validation rows) in each evaluation area, per
    controller: how many rows are scored in every area, the median |delay error|
    in each area, and the rows where each area is strictly the closest to the paper."""
    out: dict[str, dict[str, Any]] = {}
    for controller in registry.PAPER_CONTROLLERS:
        errs = {
            a: {
                label: abs(r["error_pct"])
                for label, r in _validation(rows, "platoon", controller, "delay_s").items()
            }
            for a, rows in by_area.items()
        }
        labels = sorted(set.intersection(*(set(e) for e in errs.values())))
        if not labels:
            continue
        out[controller] = {
            "n": len(labels),
            "median": {a: stats.median(e[k] for k in labels) for a, e in errs.items()},
            "closest": {
                a: [
                    k for k in labels if all(e[k] < other[k] for b, other in errs.items() if b != a)
                ]
                for a, e in errs.items()
            },
        }
    return out


def _area_verdict(fit: Mapping[str, Mapping[str, Any]]) -> str:
    """Which evaluation area fits Table 6's delays better, per controller."""
    parts = []
    for controller, f in fit.items():
        median = {a: round(m, 1) for a, m in f["median"].items()}  # as shown
        ranked = sorted(median, key=lambda area: median[area])
        best, worst = ranked[0], ranked[-1]
        closest = f["closest"][best]
        parts.append(
            f"{CONTROLLER_NAMES.get(controller, controller)}, median |error| over "
            f"{f['n']} rows **{median[best]:.1f} %** in `{best}` against "
            f"{median[worst]:.1f} % in `{worst}` ({median[worst] - median[best]:.1f} points "
            f"better; the closer in {len(closest)} of the {f['n']} rows"
            + (f": {', '.join(closest)})" if closest else ")")
        )
    return "Table 6's delays: " + "; ".join(parts) + "."


def _area_rows(by_area: Mapping[str, Sequence[ScoreRow]]) -> list[list[str]]:
    """Table 6's rows, delay and stops, in each evaluation area side by side."""
    out = []
    for controller in registry.PAPER_CONTROLLERS:
        delays = [_validation(rows, "platoon", controller, "delay_s") for rows in by_area.values()]
        stops = [_validation(rows, "platoon", controller, "stops") for rows in by_area.values()]
        for label in sorted(set.intersection(*(set(d) for d in delays))):
            row = [d[label] for d in delays]
            stop = [s.get(label) for s in stops]
            out.append(
                [
                    label,
                    registry.get(controller).short_label,
                    md.num(row[0]["observed"]),
                    *(f"{md.num(r['simulated'])} {md.ci(r['ci_low'], r['ci_high'])}" for r in row),
                    *(f"{r['error_pct']:+.1f} %" for r in row),
                    " / ".join(
                        [
                            md.num(stop[0]["observed"]) if stop[0] else "-",
                            *(md.num(r["simulated"]) if r else "-" for r in stop),
                        ]
                    ),
                ]
            )
    return sorted(out, key=lambda r: r[0])


def areas_section(by_area: Mapping[str, Sequence[ScoreRow]]) -> list[str]:
    """Table 6 scored in each evaluation area: the verdict and the rows."""
    fit = area_fit(by_area)
    if len(by_area) < 2 or not fit:
        return []
    areas = list(by_area)
    headers = [
        "Scenario",
        "Control",
        "Delay paper",
        *(f"`{a}` [95 % CI]" for a in areas),
        *(f"Error `{a}`" for a in areas),
        "Stops paper / " + " / ".join(f"`{a}`" for a in areas),
    ]
    return [
        "",
        "#### Table 6 in each evaluation area",
        "",
        "The intersection file's `[evaluation] area` says where delay and stops are measured: "
        "`subject` measures a major vehicle from its entry to the subject approach (what it lost "
        "at the upstream signal left out), `route` over its whole route through the upstream "
        "signal; the queue is the subject approaches' in both, and with random arrivals the two "
        "are the same. " + _area_verdict(fit),
        "",
        md.table(headers, _area_rows(by_area), "ll" + "r" * (len(headers) - 2)),
    ]
