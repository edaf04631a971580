"""Report sections on the simulated intersection: its calibration, and scenario 1-1.

Reads what `tuner calibrate` stored (the intersection's `[calibration]` table
and its held-out scores file) and the robustness results; simulates nothing.
"""

from __future__ import annotations

import csv
import json
import math
import statistics as stats
from pathlib import Path

import pandas as pd

from tuner import paper_values as pv

MEASURE_NAMES = {"delay_s": "delay (s/veh)", "stops": "stops/veh", "queue_m": "queue (m)",
                 "saturation_flow_veh_h": "saturation flow (veh/h)"}  # fmt: skip
VALIDATION_GROUPS = (("random", "ql", "Table 5, QL-B (random)"),
                     ("platoon", "typical", "Table 6, typical (platoon)"),
                     ("platoon", "ql", "Table 6, QL-B (platoon)"))  # fmt: skip


def _num(text: str) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def load_scores(intersection_file: Path, provenance: dict) -> list[dict] | None:
    """The held-out scores written beside a calibrated intersection, or None."""
    name = provenance.get("scores")
    path = Path(intersection_file).parent / name if name else None
    if path is None or not path.exists():
        return None
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        for key in ("observed", "simulated", "ci_low", "ci_high", "error_pct", "weight"):
            row[key] = _num(row.get(key))
    return rows


def _table(headers: list[str], rows: list[list[str]], align: str) -> str:
    marks = {"l": ":--", "r": "--:"}
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join(marks[a] for a in align) + "|"]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def _g(value: float, digits: int = 2) -> str:
    return "–" if value is None or math.isnan(value) else f"{value:,.{digits}f}"


def _score_rows(rows: list[dict], weights: bool) -> list[list[str]]:
    out = []
    for r in rows:
        digits = 0 if r["measure"] == "saturation_flow_veh_h" else 2
        ci = f"[{_g(r['ci_low'], digits)}, {_g(r['ci_high'], digits)}]"
        out.append([r["label"], MEASURE_NAMES.get(r["measure"], r["measure"]), r["street"],
                    *([f"{r['weight']:g}"] if weights else []),
                    _g(r["observed"], digits), _g(r["simulated"], digits), ci,
                    f"{r['error_pct']:+.1f} %"])  # fmt: skip
    return out


def delay_errors(rows: list[dict]) -> dict:
    """|error| of the calibration delays: median, largest, largest except 1-1."""
    delays = {r["label"]: abs(r["error_pct"]) for r in rows
              if r["role"] == "calibration" and r["measure"] == "delay_s"}  # fmt: skip
    if not delays:
        return {}
    others = [e for label, e in delays.items() if label != "1-1"]
    return {"n": len(delays), "median": stats.median(delays.values()),
            "max": max(delays.values()), "max_label": max(delays, key=delays.get),
            "max_except_1_1": max(others) if others else math.nan}  # fmt: skip


def calibration_section(intersection, intersection_file: Path) -> str:
    """Markdown: where the settings came from, each target observed against
    simulated on held-out seeds, and the validation rows (never fitted)."""
    sim = intersection.simulation
    settings = f"step {sim.step_length_s:g} s, " + ", ".join(
        f"{k} {v:g}" for k, v in sim.vehicle.items())
    lines = ["## Calibration of the simulated intersection", ""]
    provenance = intersection.calibration
    if not provenance:
        return "\n".join(lines + [
            f"`{intersection_file.name}` is not calibrated: its settings ({settings}) are as "
            "written. `tuner calibrate` fits them to observed values; the paper's are in "
            "`scenarios/calibration/paper.toml`.",
        ])  # fmt: skip
    lines.append(
        f"`{intersection_file.name}` holds the `{provenance.get('base')}` site with simulation "
        f"settings fitted by `tuner calibrate {provenance.get('source')}` "
        f"({provenance.get('date')}, {provenance.get('sumo')}): {settings}. The search ran "
        f"{provenance.get('trials')} trials ({provenance.get('pruned')} pruned), "
        f"{provenance.get('simulations'):,} simulations on training seeds "
        f"{_seeds(provenance.get('training_seeds'))}, minimising the "
        f"{provenance.get('objective', 'error')} (best "
        f"{provenance.get('objective_value', math.nan):.3f}). "
        f"Saturation flow of these settings: **{provenance.get('saturation_flow_veh_h', 0):,.0f}"
        " veh/h** per lane (queue discharge at the stop line, held-out seeds)."
    )
    scores = load_scores(intersection_file, provenance)
    if scores is None:
        return "\n".join(lines + ["", f"Its scores file ({provenance.get('scores')}) is missing: "
                                  "rerun `make calibrate`."])  # fmt: skip
    calibration = [r for r in scores if r["role"] == "calibration"]
    validation = [r for r in scores if r["role"] == "validation"]
    seeds = calibration[0]["seeds"] if calibration else "?"
    errors = delay_errors(scores)
    lines += ["", f"Every target on {seeds} held-out seeds (simulated mean and 95 % "
              "t-interval over seeds; error = simulated / observed - 1)."]  # fmt: skip
    if errors:
        lines.append(
            f"Delays: median |error| **{errors['median']:.1f} %** over the {errors['n']} targets, "
            f"largest {errors['max']:.1f} % ({errors['max_label']}), largest except 1-1 "
            f"{errors['max_except_1_1']:.1f} %."
        )
    headers = ["Target", "Measure", "Street", "Observed", "Simulated", "95 % CI", "Error"]
    lines += ["", "Weight 0: scored and shown, not fitted.", "",
              _table([*headers[:3], "Weight", *headers[3:]], _score_rows(calibration, True),
                     "lllrrrrr")]  # fmt: skip
    if validation:
        lines += ["", "### Validation: rows the calibration never saw", "",
                  "The paper's other columns, simulated on the calibrated intersection with the "
                  "paper's Table 4 parameters: none of them enters the objective. Table 6's "
                  "platoon delays of 30-37 s with 4-6 stops per vehicle in 1-2, 2-1 and 2-2, "
                  "where the same demands with random arrivals average 12-16 s and about one "
                  "stop, can hardly come from the subject intersection alone: the paper's "
                  "evaluation area seems to include the upstream signal, which tuner leaves out "
                  "(it measures the subject approach).", ""]  # fmt: skip
        summary = []
        for arrivals, controller, title in VALIDATION_GROUPS:
            for measure in ("delay_s", "stops", "queue_m"):
                errs = [abs(r["error_pct"]) for r in validation if r["arrivals"] == arrivals
                        and r["controller"] == controller and r["measure"] == measure]  # fmt: skip
                if errs:
                    summary.append([title, MEASURE_NAMES[measure], str(len(errs)),
                                    f"{stats.median(errs):.1f} %",
                                    f"{max(errs):.1f} %"])  # fmt: skip
        lines += [_table(["Rows", "Measure", "n", "Median |error|", "Largest |error|"], summary,
                         "llrrr"), ""]  # fmt: skip
        rows = [[f"{r['label']} {r['arrivals']} {r['controller']}", *row[1:]]
                for r, row in zip(validation, _score_rows(validation, False))]  # fmt: skip
        lines += ["<details><summary>Every validation row</summary>", "",
                  _table(headers, rows, "lllrrrr"), "", "</details>"]  # fmt: skip
    return "\n".join(lines)


def _seeds(seeds) -> str:
    if not seeds:
        return "?"
    return f"{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])


def scenario_1_1(results: pd.DataFrame, source: str, cycles: dict[tuple, list[dict]]) -> dict:
    """Scenario 1-1 under each arrival type and controller: minor-street delay
    and queue, max-outs per street, mean greens and cycle (from `cycles`, keyed
    (arrivals, controller), one list of complete cycles over all runs)."""
    wanted = results[(results["profile"] == "profile1") & (results["scenario"] == "1-1")
                     & (results["params_source"] == source)]  # fmt: skip
    out = {}
    for (arrivals, controller), group in wanted.groupby(["arrivals", "controller"], sort=False):
        by_street = {s: g for s, g in group.groupby("street")}
        minor, major = by_street.get("minor"), by_street.get("major")
        overall = by_street.get("overall")
        cyc = cycles.get((arrivals, controller), [])
        out[(arrivals, controller)] = {
            "params": json.loads(group["params"].iloc[0]) if "params" in group else {},
            "runs": len(overall) if overall is not None else 0,
            "delay_s": overall["delay_s"].mean() if overall is not None else math.nan,
            "minor_delay_s": minor["delay_s"].mean() if minor is not None else math.nan,
            "minor_queue_m": minor["queue_m"].mean() if minor is not None else math.nan,
            "minor_max_queue_m": minor["max_queue_m"].mean() if minor is not None else math.nan,
            "major_max_outs": major["max_outs"].mean() if major is not None else math.nan,
            "minor_max_outs": minor["max_outs"].mean() if minor is not None else math.nan,
            "major_green_s": _mean(c["major_green_s"] for c in cyc),
            "minor_green_s": _mean(c["minor_green_s"] for c in cyc),
            "cycle_s": _mean(c["length_s"] for c in cyc),
        }
    return out


def _mean(values) -> float:
    values = list(values)
    return stats.fmean(values) if values else math.nan


def scenario_1_1_section(table: dict, saturation_veh_h: float | None) -> str:
    """Markdown: what the simulated intersection does in 1-1, against the paper."""
    if not table:
        return ""
    rows = []
    for (arrivals, controller), r in table.items():
        paper = pv.paper_row(arrivals, "1-1") or {}
        quoted = pv.TEXT_MAX_OUTS.get(("1-1", arrivals), {}) if controller == "typical" else {}
        paper_delay = paper.get("delay_s_typ" if controller == "typical" else "delay_s_ql")
        rows.append([
            arrivals, "Typ" if controller == "typical" else "QL-B", str(r["runs"]),
            f"{_g(r['delay_s'])} ({_g(paper_delay)})", _g(r["minor_delay_s"]),
            f"{_g(r['minor_queue_m'], 1)}"
            + (f" ({pv.TEXT_TYPICAL_MINOR_QUEUE_M['1-1']:.0f})"
               if controller == "typical" and arrivals == "platoon" else ""),
            _g(r["minor_max_queue_m"], 0),
            f"{_g(r['major_max_outs'], 1)}" + (f" ({quoted['major']})" if quoted else ""),
            f"{_g(r['minor_max_outs'], 1)}" + (f" ({quoted['minor']})" if quoted else ""),
            _g(r["major_green_s"], 1), _g(r["minor_green_s"], 1), _g(r["cycle_s"], 1),
        ])  # fmt: skip
    typical = table.get(("random", "typical")) or next(iter(table.values()))
    minor_gmax_s = typical["params"].get("gmax2")
    capacity = ""
    if saturation_veh_h and minor_gmax_s and not math.isnan(typical["cycle_s"]):
        per_hour = saturation_veh_h * minor_gmax_s / typical["cycle_s"]
        capacity = (
            f" At {saturation_veh_h:,.0f} veh/h and the simulated mean cycle of "
            f"{typical['cycle_s']:.0f} s, a minor green held to its {minor_gmax_s:g} s max "
            f"serves at most about {per_hour:,.0f} veh/h (less its start-up loss) against the "
            "480 veh/h demanded in the peak half-hour."
        )
    used = sorted({(c, json.dumps(r["params"], sort_keys=True)) for (_, c), r in table.items()})
    params_text = "; ".join(
        f"{'Typ' if c == 'typical' else 'QL-B'} "
        + ", ".join(f"{k} {v:.3g}" for k, v in json.loads(p).items())
        for c, p in used
    )
    return "\n".join([
        "## Scenario 1-1 (+20 % on both streets), explained", "",
        "The paper's largest QL-B gain. Under typical control (gmax1 75 s, gmax2 15 s) its minor "
        "street maxes out about 30 times an hour (33 with platoons), the minor queue grows to "
        "about 300 m (its Figs. 7 and 9) and the overall delay is 39.94 s/veh (random). Here, "
        "means per one-hour run; the paper's numbers in brackets (Tables 5-6; max-outs and the "
        f"queue quoted in its text and read off its Fig. 7). Parameters here: {params_text}.", "",
        _table(["Arrivals", "Control", "Runs", "Delay s/veh", "Minor delay", "Minor queue m",
                "Minor max queue m", "Major max-outs", "Minor max-outs", "Major green s",
                "Minor green s", "Cycle s"], rows, "lllrrrrrrrrr"), "",
        "Whether the minor street blows up depends on how long the major green runs: a minor "
        "green capped at 15 s serves a fixed number of cars per cycle, so the minor queue grows "
        "when the cycle is long, i.e. when the major street keeps extending its green to the "
        "75 s max (the paper's 17 major max-outs an hour with random arrivals: about one per "
        "cycle of the 30-minute peak, a 96 s cycle)." + capacity + " Here the major green "
        "gaps out as soon as its queue clears: with Poisson arrivals at 1,620 veh/h about a "
        "fifth of the headways exceed the 3 s gap plus the time a car covers the loop.", "",
        "What it would take, from the calibration probe (2026-12-13, 2-6 seeds per setting): "
        "settings that cut capacity (startupDelay 0.5 s, speedDev 0.2, 7.5 m cars) bring 1-1 "
        "to 40-60 s/veh but raise 2-1 and 3-1 as much (startupDelay 0.5: 2-1 36.5 s against "
        "15.34, 3-1 46.6 against 16.48); settings that lengthen the major green without cutting "
        "capacity (a 4-5 s gap, 12-20 m stop-bar loops) raise the 1-1 minor max-outs to 20-26 "
        "but its delay only to about 20 s, while 3-1 rises 26 % and 2-4 34 %; a VISSIM-like "
        "bounded desired-speed distribution raises capacity and still no blow-up. No vType "
        "setting reproduces the row without breaking the others: it seems to need VISSIM's "
        "gap-out behaviour on the major street (its detector or arrival process), which the "
        "paper does not describe, so the calibration scores 1-1 but does not fit it.",
    ])  # fmt: skip
