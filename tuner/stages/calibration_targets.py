"""Calibration targets: observed values read from a CSV file, how one simulation
measures them, and the objective that says how far a simulation is from them.

Each row (columns TARGET_COLUMNS; see the README) is one measure of one street
in one simulated situation: a profile at some demand scale, an arrival type, a
controller with its parameters, optionally over a period (begin_s, end_s) of
the 5-minute time series; or the stop-line saturation flow. Targets with one
run key come from one simulation per seed.

The objective, over the relative errors e_i = mean_s m_is / o_i - 1 of the targets
(o_i observed, m_is simulated on training seed s; paired: every trial sees the
same seeds), one of:

    rms       E = sqrt( sum_i w_i e_i^2 / sum_i w_i )   (the default)
    mean_abs  E = sum_i w_i |e_i| / sum_i w_i

Relative errors put seconds, stops and metres on one scale and make a 2 s miss
on a 10 s delay cost what an 8 s miss on a 40 s delay does. `rms` makes one
badly missed row cost more than several near misses; `mean_abs` lets a few rows
that trade against each other stay off so that the typical row fits closely.
"""

from __future__ import annotations

import math
import statistics as stats
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.config import Table, read_csv
from tuner.controllers import registry
from tuner.controllers.base import parse_params
from tuner.errors import InputError
from tuner.site.demand import ARRIVALS, Demand
from tuner.site.intersection import Intersection
from tuner.site.profile import Profile
from tuner.vocabulary import RUN_MEASURES, STREET_ROWS, STREETS

if TYPE_CHECKING:
    from tuner.simulation.outcome import Evaluation

SATURATION_FLOW = "saturation_flow_veh_h"
# Per-run measures (tuner.simulation.measures.StreetMeasures), and the stop-line saturation flow.
MEASURES = (*RUN_MEASURES, SATURATION_FLOW)
# Measures that a period (begin_s, end_s) can restrict, from the 5-minute time series.
PERIOD_MEASURES = ("delay_s", "stops", "queue_m", "vehicles")
TARGET_COLUMNS = (
    "label",
    "profile",
    "major_scale",
    "minor_scale",
    "arrivals",
    "controller",
    "params",
    "street",
    "measure",
    "value",
    "weight",
    "begin_s",
    "end_s",
)


@dataclass(frozen=True)
class Target:
    """One observed value: a measure of one street in one simulated situation."""

    label: str
    profile: Profile | None  # None for the saturation flow
    major_scale: float
    minor_scale: float
    arrivals: str
    controller: str
    params: tuple[tuple[str, float], ...]
    street: str
    measure: str
    value: float
    weight: float
    begin_s: float | None = None
    end_s: float | None = None

    @property
    def run_key(self) -> tuple:
        """Targets with one run key are measured from one simulation per seed."""
        if self.measure == SATURATION_FLOW:
            return (SATURATION_FLOW,)
        assert self.profile is not None, "every target but the saturation flow has a profile"
        return (
            self.profile.name,
            self.major_scale,
            self.minor_scale,
            self.arrivals,
            self.controller,
            self.params,
        )

    def row(self) -> dict:
        """The target as a flat record (for the scores file and the report)."""
        return {
            "label": self.label,
            "profile": self.profile.name if self.profile else "",
            "arrivals": self.arrivals,
            "controller": self.controller,
            "street": self.street,
            "measure": self.measure,
            "period": "" if self.begin_s is None else f"{self.begin_s:g}-{self.end_s:g}",
            "observed": self.value,
            "weight": self.weight,
        }


def load_targets(path: Path, base: Intersection) -> tuple[Target, ...]:
    """Read a targets CSV, every row validated (errors name `<file>:<line>: <column>`)."""
    profiles: dict[str, Profile] = {}
    targets = [_target(row, base, profiles) for row in read_csv(path, TARGET_COLUMNS, "targets")]
    if sum(t.weight for t in targets) <= 0:
        raise InputError(f"{Path(path).name}: weight: every weight is 0; give at least one > 0")
    return tuple(targets)


def _target(row: Table, base: Intersection, profiles: dict[str, Profile]) -> Target:
    measure = row.string("measure", choices=MEASURES)
    value = row.number("value")
    row.check(
        value > 0, "value", f"observed values must be > 0 (errors are relative), got {value:g}"
    )
    weight = row.number("weight", 1.0, ge=0)
    label = row.string("label", row.file)
    if measure == SATURATION_FLOW:
        return Target(label, None, 1.0, 1.0, "random", "", (), "minor", measure, value, weight)
    name = row.string("profile")
    if name not in profiles:
        profiles[name] = row.located("profile", registry.load_profile, name)
    major_scale, minor_scale = (row.number(f"{s}_scale", 1.0, ge=0) for s in STREETS)
    controller = row.string("controller")
    params = row.located("params", parse_params, row.string("params", ""))
    row.located(None, _check_controller, controller, params, base)
    begin_s, end_s = row.number("begin_s", None, ge=0), row.number("end_s", None, ge=0)
    if begin_s is not None or end_s is not None:
        _check_period(row, begin_s, end_s, measure, profiles[name])
    return Target(
        label,
        profiles[name],
        major_scale,
        minor_scale,
        row.string("arrivals", "random", choices=ARRIVALS),
        controller,
        tuple(sorted(params.items())),
        row.string("street", "overall", choices=STREET_ROWS),
        measure,
        value,
        weight,
        begin_s,
        end_s,
    )


def _check_controller(controller: str, params: Mapping[str, float], base: Intersection) -> None:
    """A target's controller is one of the paper's two, its parameters theirs."""
    if controller not in registry.PAPER_CONTROLLERS:
        raise InputError(
            f"controller: unknown controller {controller!r}; "
            f"choose {' or '.join(registry.PAPER_CONTROLLERS)}"
        )
    registry.get(controller).validate(params, registry.Context(base))


def _check_period(
    row: Table, begin_s: float | None, end_s: float | None, measure: str, profile: Profile
) -> None:
    from tuner.simulation.measures import TIME_SERIES_BIN_S

    row.check(
        measure in PERIOD_MEASURES,
        "begin_s",
        f"a period applies to {', '.join(PERIOD_MEASURES)}, not {measure}",
    )
    if begin_s is None or end_s is None or not begin_s < end_s <= profile.duration_s:
        raise row.error("end_s", f"give 0 <= begin_s < end_s <= {profile.duration_s:g}")
    for name, t in (("begin_s", begin_s), ("end_s", end_s)):
        row.check(
            float(t / TIME_SERIES_BIN_S).is_integer(),
            name,
            f"{t:g} must be a multiple of {TIME_SERIES_BIN_S:g} s (the time-series bins)",
        )


def groups(targets: tuple[Target, ...]) -> dict[tuple, list[int]]:
    """Target indices by run key: the simulations a trial runs per seed."""
    out: dict[tuple, list[int]] = {}
    for i, target in enumerate(targets):
        out.setdefault(target.run_key, []).append(i)
    return out


def simulate(
    intersection: Intersection, targets: list[Target], seed: int, horizon_s: float | None
) -> list[float]:
    """One simulation (one run key) on one seed: the simulated value of each target."""
    from tuner.simulation.evaluation import evaluate
    from tuner.simulation.probes import measure_saturation_flow

    first = targets[0]
    if first.measure == SATURATION_FLOW:
        return [measure_saturation_flow(intersection, seeds=[seed])] * len(targets)
    assert first.profile is not None, "every target but the saturation flow has a profile"
    demand = Demand(first.profile, first.arrivals, first.major_scale, first.minor_scale, horizon_s)
    result = evaluate(intersection, demand, first.controller, dict(first.params), seed)
    return [_value(result, t) for t in targets]


def _value(result: Evaluation, target: Target) -> float:
    begin_s, end_s = target.begin_s, target.end_s
    if begin_s is None:
        measures = result.overall if target.street == "overall" else result.streets[target.street]
        return float(getattr(measures, target.measure))
    assert end_s is not None, "a period has both ends"
    bins = [
        b
        for b in result.time_series
        if (target.street == "overall" or b.street == target.street)
        and begin_s <= b.begin_s < end_s
    ]
    if target.measure == "vehicles":
        return float(sum(b.vehicles for b in bins))
    if target.measure == "queue_m":  # the approaches' mean, as the overall queue
        return stats.fmean(b.queue_m for b in bins) if bins else 0.0
    vehicles = sum(b.vehicles for b in bins)
    total = sum(getattr(b, target.measure) * b.vehicles for b in bins)
    return total / vehicles if vehicles else 0.0


def relative_error(simulated: float, observed: float) -> float:
    return simulated / observed - 1.0


def objective_value(
    targets: Sequence[Target], values: list[float], objective: str = "rms"
) -> float:
    """The weighted RMS (or mean absolute) relative error of simulated values."""
    total = sum(t.weight for t in targets)
    if total <= 0:
        return 0.0
    errors = [relative_error(v, t.value) for t, v in zip(targets, values)]
    if objective == "mean_abs":
        return sum(t.weight * abs(e) for t, e in zip(targets, errors)) / total
    return math.sqrt(sum(t.weight * e * e for t, e in zip(targets, errors)) / total)
