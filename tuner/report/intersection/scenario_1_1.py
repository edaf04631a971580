"""The report's scenario 1-1, explained: what the simulated intersection does in the
paper's largest QL-B gain (delays, queues, max-outs, greens and cycle), against the paper."""

from __future__ import annotations

import json
import math
import statistics as stats
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.simulation.measures import Cycle
from tuner.site.intersection import Timing
from tuner.site.profile import Profile

# The paper's delay of each of its two controllers (`paper_values.paper_row`).
PAPER_DELAY = {registry.BASELINE: "delay_s_typ", registry.CHALLENGER: "delay_s_ql"}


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
