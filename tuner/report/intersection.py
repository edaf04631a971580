"""Report sections on the simulated intersection: the simulator set-up, its
calibration (from what `tuner calibrate` stored), and scenario 1-1 explained.
Simulates nothing."""

from __future__ import annotations

import json
import math
import statistics as stats
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.inputs import Inputs, ScoreRow, intersection_of
from tuner.report.labels import CONTROLLER_NAMES
from tuner.simulation.measures import Cycle
from tuner.simulation.network import QUEUE_SPEED_M_S
from tuner.site.intersection import Intersection, Timing
from tuner.site.profile import Profile

MEASURE_NAMES = {
    "delay_s": "delay (s/veh)",
    "stops": "stops/veh",
    "queue_m": "queue (m)",
    "saturation_flow_veh_h": "saturation flow (veh/h)",
}
CONTROLLER_ORDER = {name: k for k, name in enumerate(registry.CONTROLLERS)}
# The paper's delay of each of its two controllers (`paper_values.paper_row`).
PAPER_DELAY = {registry.BASELINE: "delay_s_typ", registry.CHALLENGER: "delay_s_ql"}
# The intersection's [evaluation] area, for the simulator table.
AREA_TEXT = {
    "subject": "`subject`: delay and stops at the subject intersection; with platoon arrivals a "
    "major vehicle counts from its entry to the subject approach",
    "route": "`route`: delay and stops over each vehicle's whole route, through the upstream "
    "signal with platoon arrivals; queues at the subject approaches",
}


def simulator(inputs: Inputs, paper: bool) -> str:
    """How the intersection is simulated; `paper`: beside the paper's VISSIM set-up."""
    experiment = inputs.experiment
    intersection = intersection_of(experiment)
    sim = intersection.simulation
    up = intersection.upstream_signal
    geo = intersection.geometry
    flow = inputs.saturation_flow_veh_h
    saturation = (
        "not measured: the intersection file stores none (`tuner calibrate` measures it)"
        if flow is None
        else f"{flow:,.0f} veh/h per lane, measured (queue discharge at the stop line)"
    )
    samplers = ", ".join(sorted({s.sampler for s in experiment.studies}))
    pruners = ", ".join(sorted({s.pruner for s in experiment.studies}))
    training = sorted({len(s.training_seeds) for s in experiment.studies})
    rows = [
        [
            "Simulator",
            f"{inputs.sumo_version}, driven through libsumo",
            "VISSIM; version not stated",
        ],
        [
            "Intersection",
            f"`{experiment.intersection_file.name}`"
            + (" (calibrated: see below)" if intersection.calibration else ""),
            "VISSIM network of the paper's Fig. 5",
        ],
        ["Step length", f"{sim.step_length_s:g} s", "not stated"],
        [
            "Car following",
            f"{sim.car_following_model}, SUMO's defaults"
            + "".join(f", {k} {v:g}" for k, v in sim.vehicle.items()),
            "not stated (VISSIM's urban default is Wiedemann 74)",
        ],
        ["Saturation flow", saturation, "not stated"],
        [
            "Queued vehicle",
            f"at or below {QUEUE_SPEED_M_S * 3.6:.0f} km/h, one threshold to enter and leave",
            "10 km/h stated; VISSIM's default queue counter enters below 5 km/h and leaves "
            "above 10 km/h",
        ],
        [
            "Stop",
            "speed drops to 0.1 m/s or below (SUMO's `waitingCount`, no hysteresis)",
            "VISSIM's stop count",
        ],
        [
            "Delay",
            "SUMO's timeLoss + departDelay, over every demanded vehicle, including those "
            "still queued or not yet inserted at the end",
            "VISSIM's node delay (actual minus ideal travel time)",
        ],
        [
            "Evaluation area",
            AREA_TEXT[intersection.evaluation.area],
            'a VISSIM node evaluation "such that ... the QLs never extend beyond the evaluation '
            'area"; whether it takes in the upstream signal is not stated',
        ],
        [
            "Platoon arrivals",
            f"fixed-time signal {geo.upstream_distance_m:g} m upstream, {up.cycle_s:g} s cycle, "
            f"{up.major_green_s:g} s major green; two lanes for {geo.upstream_two_lane_m:g} m "
            "after it, then one",
            "the same signal and distance; two lanes at the upstream signal narrowing to one, "
            "where is not stated",
        ],
        [
            "Parameter search",
            f"Optuna, sampler {samplers}, pruner {pruners}, "
            f"{'/'.join(str(n) for n in training)} training seeds per trial",
            "grid search with fixed increments",
        ],
        [
            "Robustness seeds",
            "held out: disjoint from the training seeds",
            "30 seeds; whether they differ from the tuning runs is not stated",
        ],
    ]
    if not paper:
        return "\n".join(["## Simulator", "", md.table(["", "Here"], [r[:2] for r in rows], "ll")])
    return "\n".join(
        [
            "## Simulator",
            "",
            md.table(["", "Here", "Paper"], rows, "lll"),
            "",
            "So absolute numbers should not be expected to match: SUMO's Krauss drivers "
            "discharge a queue at a different rate from VISSIM's drivers, SUMO counts "
            "stop-and-go creeping in a long queue as extra stops, and this delay includes "
            "vehicles still queued when the run ends. What should carry over is the comparison "
            "between the controllers: the sign and rough size of each % improvement.",
        ]
    )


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


def _validation_summary(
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


def _areas_section(by_area: Mapping[str, Sequence[ScoreRow]]) -> list[str]:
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
    summary_headers, summary = _validation_summary(by_area)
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
            *_areas_section(by_area),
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


def _mean(values: Iterable[float]) -> float:
    values = list(values)
    return stats.fmean(values) if values else math.nan


def scenario_1_1(
    results: pd.DataFrame,
    source: str,
    cycles: Mapping[tuple[str, str], Sequence[Cycle]],
) -> dict[tuple[str, str], dict[str, Any]]:
    """Scenario 1-1 under each arrival type and controller: minor-street delay
    and queue, max-outs per street, mean greens and cycle (from `cycles`, keyed
    (arrivals, controller), one list of complete cycles over all runs)."""
    wanted = results[
        (results["profile"] == "profile1")
        & (results["scenario"] == "1-1")
        & (results["params_source"] == source)
    ]
    out: dict[tuple[str, str], dict[str, Any]] = {}
    for (arrivals, controller), group in wanted.groupby(["arrivals", "controller"], sort=False):
        by_street = {s: g for s, g in group.groupby("street")}
        minor, major = by_street.get("minor"), by_street.get("major")
        overall = by_street.get("overall")
        cyc = cycles.get((arrivals, controller), [])

        def mean(frame: pd.DataFrame | None, column: str) -> float:
            return frame[column].mean() if frame is not None else math.nan

        out[(arrivals, controller)] = {
            "params": json.loads(group["params"].iloc[0]) if "params" in group else {},
            "runs": len(overall) if overall is not None else 0,
            "delay_s": mean(overall, "delay_s"),
            "minor_delay_s": mean(minor, "delay_s"),
            "minor_queue_m": mean(minor, "queue_m"),
            "minor_max_queue_m": mean(minor, "max_queue_m"),
            "major_max_outs": mean(major, "max_outs"),
            "minor_max_outs": mean(minor, "max_outs"),
            "major_green_s": _mean(c.green("major").green_s for c in cyc),
            "minor_green_s": _mean(c.green("minor").green_s for c in cyc),
            "cycle_s": _mean(c.length_s for c in cyc),
        }
    return out


def scenario_1_1_section(
    table: Mapping[tuple[str, str], Mapping[str, Any]],
    saturation_veh_h: float | None,
    profile: Profile,
    timing: Timing,
    perturbation: float,
    paper_typical: Mapping[str, float],
) -> str:
    """What the simulated intersection does in 1-1, against the paper. `profile`:
    profile 1 (its peak demand), `timing`: the intersection's, `paper_typical`: the
    paper's Table 4 typical parameters for profile 1."""
    if not table:
        return ""
    quoted_queue = pv.TEXT_TYPICAL_MINOR_QUEUE_M["1-1"]
    rows = []
    for (arrivals, controller), r in table.items():
        paper = pv.paper_row(arrivals, "1-1") or {}
        baseline = controller == registry.BASELINE
        quoted = pv.TEXT_MAX_OUTS.get(("1-1", arrivals), {}) if baseline else {}
        paper_delay = paper.get(PAPER_DELAY[controller]) if controller in PAPER_DELAY else None
        rows.append(
            [
                arrivals,
                registry.get(controller).short_label,
                str(r["runs"]),
                f"{md.num(r['delay_s'])} ({md.num(paper_delay)})",
                md.num(r["minor_delay_s"]),
                md.num(r["minor_queue_m"], 1)
                + (f" ({quoted_queue:.0f})" if baseline and arrivals == "platoon" else ""),
                md.num(r["minor_max_queue_m"], 0),
                md.num(r["major_max_outs"], 1) + (f" ({quoted['major']})" if quoted else ""),
                md.num(r["minor_max_outs"], 1) + (f" ({quoted['minor']})" if quoted else ""),
                md.num(r["major_green_s"], 1),
                md.num(r["minor_green_s"], 1),
                md.num(r["cycle_s"], 1),
            ]
        )
    typical = table.get(("random", registry.BASELINE)) or next(iter(table.values()))
    minor_gmax_s = typical["params"].get("gmax2")
    up = 1 + perturbation
    peak_veh_h = {street: max(profile.volumes_veh_h(street)) * up for street in ("major", "minor")}
    capacity = ""
    if saturation_veh_h and minor_gmax_s and not math.isnan(typical["cycle_s"]):
        per_hour = saturation_veh_h * minor_gmax_s / typical["cycle_s"]
        capacity = (
            f" At {saturation_veh_h:,.0f} veh/h and the simulated mean cycle of "
            f"{typical['cycle_s']:.0f} s, a minor green held to its {minor_gmax_s:g} s max "
            f"serves at most about {per_hour:,.0f} veh/h (less its start-up loss) against the "
            f"{peak_veh_h['minor']:,.0f} veh/h demanded in the peak."
        )
    used = sorted({(c, json.dumps(r["params"], sort_keys=True)) for (_, c), r in table.items()})
    params_text = "; ".join(
        f"{registry.get(c).short_label} "
        + ", ".join(f"{k} {v:.3g}" for k, v in json.loads(p).items())
        for c, p in used
    )
    gmax1, gmax2 = paper_typical["gmax1"], paper_typical["gmax2"]
    max_cycle_s = gmax1 + gmax2 + 2 * (timing.yellow_s + timing.all_red_s)
    random_mo, platoon_mo = (pv.TEXT_MAX_OUTS[("1-1", a)] for a in ("random", "platoon"))
    paper_delay_s = pv.TABLE5_RANDOM["1-1"][0][0]
    pct = f"{perturbation * 100:.0f} %"
    return "\n".join(
        [
            f"## Scenario 1-1 (+{pct} on both streets), explained",
            "",
            f"The paper's largest QL-B gain. Under typical control (gmax1 {gmax1:g} s, gmax2 "
            f"{gmax2:g} s) its minor street maxes out about {random_mo['minor']} times an hour "
            f"({platoon_mo['minor']} with platoons), the minor queue grows to about "
            f"{quoted_queue:.0f} m (its Figs. 7 and 9) and the overall delay is "
            f"{paper_delay_s:.2f} s/veh (random). Here, means per one-hour run; the "
            "paper's numbers in brackets (Tables 5-6; max-outs and the queue quoted in its text "
            f"and read off its Fig. 7). Parameters here: {params_text}.",
            "",
            md.table(
                [
                    "Arrivals",
                    "Control",
                    "Runs",
                    "Delay s/veh",
                    "Minor delay",
                    "Minor queue m",
                    "Minor max queue m",
                    "Major max-outs",
                    "Minor max-outs",
                    "Major green s",
                    "Minor green s",
                    "Cycle s",
                ],
                rows,
                "lllrrrrrrrrr",
            ),
            "",
            "Whether the minor street blows up depends on how long the major green runs: a "
            f"minor green capped at {gmax2:g} s serves a fixed number of cars per cycle, so the "
            "minor queue grows when the cycle is long, i.e. when the major street keeps "
            f"extending its green to the {gmax1:g} s max (the paper's {random_mo['major']} "
            "major max-outs an hour with random arrivals: about one per cycle of the peak, a "
            f"{max_cycle_s:g} s cycle)."
            + capacity
            + " Here the major green gaps out as soon as its queue clears: with Poisson arrivals "
            f"at {peak_veh_h['major']:,.0f} veh/h about a fifth of the headways exceed the "
            f"{timing.gap_s:g} s gap plus the time a car covers the loop.",
            "",
            "Why no calibration of SUMO's vehicles reproduces this row without breaking the "
            "others: docs/fidelity.md.",
        ]
    )
