"""One evaluation: a controller with given parameters, one demand, one seed.

Everything downstream (tuning, robustness, report) calls `evaluate`. The seed
fixes SUMO's random streams, so two controllers evaluated on the same seed and
demand see the same vehicles with the same desired arrival times and speed
factors (common random numbers).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tuner.controllers import registry
from tuner.controllers.sumo_programs import NetworkProgram, SumoProgram
from tuner.errors import InputError
from tuner.simulation import loop, measures
from tuner.simulation.estimators import TRUE_QUEUES, QueueSource
from tuner.simulation.network import build_scenario
from tuner.simulation.saturation import controller_context
from tuner.site.demand import Demand
from tuner.site.intersection import Intersection
from tuner.site.network_site import NetworkSite

# The controllers a SUMO-network site runs, on any number of phases (SUMO's own
# programs are written for the paper's two so far; Webster refuses, saying why).
# A SUMO-network site's demand is its route files, as given.
ROUTE_FILES = "route files"


@dataclass(frozen=True)
class Evaluation:
    """The measures of one run, overall and per street (on a SUMO-network site: the
    queue per green phase, and delay, stops and queue per approach and movement),
    with cycles and time series."""

    controller: str
    params: dict[str, float]
    seed: int
    arrivals: str
    major_scale: float
    minor_scale: float
    queue_source: QueueSource
    overall: measures.StreetMeasures
    streets: dict[str, measures.StreetMeasures]
    cycles: list[dict[str, Any]]
    time_series: list[dict[str, Any]]
    phases: dict[str, measures.QueueMeasures] = dataclasses.field(default_factory=dict)
    approaches: dict[str, measures.ApproachMeasures] = dataclasses.field(default_factory=dict)
    movements: dict[str, dict[str, measures.ApproachMeasures]] = dataclasses.field(
        default_factory=dict
    )

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "controller": self.controller,
            "params": self.params,
            "seed": self.seed,
            "arrivals": self.arrivals,
            "major_scale": self.major_scale,
            "minor_scale": self.minor_scale,
            "queue_source": dataclasses.asdict(self.queue_source),
            "overall": dataclasses.asdict(self.overall),
        }
        for street, values in self.streets.items():
            out[street] = dataclasses.asdict(values)
        if self.phases:
            out["phases"] = {name: dataclasses.asdict(q) for name, q in self.phases.items()}
        if self.approaches:
            out["approaches"] = {a: dataclasses.asdict(m) for a, m in self.approaches.items()}
            out["movements"] = {
                a: {turn: dataclasses.asdict(m) for turn, m in by_turn.items()}
                for a, by_turn in self.movements.items()
            }
        out["cycles"] = self.cycles
        out["time_series"] = self.time_series
        return out

    def summary(self) -> str:
        """A few readable lines for the terminal."""
        params = ", ".join(f"{k}={v:g}" for k, v in self.params.items())
        demand = (
            "demand from the route files"
            if self.arrivals == ROUTE_FILES
            else f"{self.arrivals} arrivals, scales major x{self.major_scale:g} minor "
            f"x{self.minor_scale:g}"
        )
        w = max(
            [
                8,
                *(len(name) + 1 for name in self.phases),  # the row names' column
                *(len(name) + 3 for name in self.approaches),
                14,
            ]
        )
        lines = [
            f"{self.controller} ({params}), seed {self.seed}, {demand}"
            + (
                ""
                if self.queue_source.estimator == "true"
                else f", queues from {self.queue_source.estimator} at "
                f"p = {self.queue_source.penetration:g}"
            ),
            f"{'':{w}}{'delay s/veh':>12}{'stops/veh':>11}{'queue m':>9}{'max q m':>9}"
            f"{'vehicles':>9}{'served':>8}{'max-outs':>9}",
        ]
        for name, m in [("overall", self.overall), *self.streets.items()]:
            lines.append(
                f"{name:{w}}{m.delay_s:12.2f}{m.stops:11.2f}{_shown(m.queue_m, 9, '.1f')}"
                f"{_shown(m.max_queue_m, 9, '.1f')}{m.vehicles:9d}{_shown(m.served, 8, 'd')}"
                f"{m.max_outs:9d}"
            )
        for name, q in self.phases.items():  # a phase's longest lane
            lines.append(f"{name:{w}}{'-':>12}{'-':>11}{q.queue_m:9.1f}{q.max_queue_m:9.1f}")
        if self.approaches:
            lines.append("approach, movement")
        for approach, a in self.approaches.items():  # an incoming edge's longest lane
            lines.append(
                f"{'  ' + approach:{w}}{a.delay_s:12.2f}{a.stops:11.2f}"
                f"{_shown(a.queue_m, 9, '.1f')}{_shown(a.max_queue_m, 9, '.1f')}"
                f"{a.vehicles:9d}"
            )
            for turn, t in self.movements.get(approach, {}).items():
                lines.append(
                    f"{'    ' + (turn or 'ends here'):{w}}{t.delay_s:12.2f}"
                    f"{t.stops:11.2f}{'':18}{t.vehicles:9d}"
                )
        complete = [c for c in self.cycles if c["complete"]]
        if complete:
            mean_s = sum(c["length_s"] for c in complete) / len(complete)
            lines.append(f"{len(complete)} complete cycles, mean length {mean_s:.1f} s")
        return "\n".join(lines)


def _shown(value: float | None, width: int, spec: str) -> str:
    """A measure right-aligned in `width`, a dash where it was not measured."""
    return f"{'-':>{width}}" if value is None else f"{value:{width}{spec}}"


def evaluate(
    intersection: Intersection | NetworkSite,
    demand: Demand | None,
    controller: str,
    params: Mapping[str, float],
    seed: int,
    queue_source: QueueSource = TRUE_QUEUES,
) -> Evaluation:
    """Simulate one run of a registered controller (`tuner.controllers.registry`) and compute
    every measure.

    `queue_source` says where a queue-reading controller's queues come from: true
    counts (the paper's experiments) or CV-based estimates at rate p. SUMO's own
    programs are run by SUMO. The intersection's evaluation area says where the
    delay and stops are measured (`measured_from_entry`). A SUMO-network site
    (demand None: its route files) runs on true queues.
    """
    spec = registry.get(controller)
    if queue_source != TRUE_QUEUES and not spec.reads_queues:
        raise InputError(f"queue_source: {controller} reads no queues; use true queues")
    if isinstance(intersection, NetworkSite):
        if queue_source != TRUE_QUEUES:
            raise InputError(
                "queue_source: the CV estimators read the paper's one-lane "
                "approaches; use true queues on a SUMO-network site"
            )
    built = spec.build(params, controller_context(intersection, demand, controller))
    files = build_scenario(intersection, demand)
    from_entry = measured_from_entry(intersection, demand)
    if demand is not None:
        end_s = demand.end_s
    elif isinstance(intersection, NetworkSite):
        end_s = intersection.duration_s  # its route files' period
    else:
        raise InputError("demand: the paper's intersection needs a demand profile")
    if isinstance(built, SumoProgram | NetworkProgram):
        raw = loop.run_sumo_program(files, built, seed, end_s, from_entry)
    else:
        raw = loop.run(
            files,
            intersection,
            built,
            seed,
            end_s,
            from_entry=from_entry,
            queue_source=queue_source,
            arrival_rate_veh_s=None if demand is None else demand.rate_veh_s,
        )
    phases = tuple(phase.name for phase in files.signal.phases)
    return _evaluation(raw, demand, controller, params, seed, queue_source, phases)


def measured_from_entry(intersection: Intersection | NetworkSite, demand: Demand | None) -> bool:
    """Whether major vehicles are measured from their entry to the subject approach:
    with platoon arrivals in the `subject` evaluation area; in the `route` area
    they are measured over their whole route, through the upstream signal."""
    platoons = demand is not None and demand.arrivals == "platoon"
    subject = isinstance(intersection, Intersection) and intersection.evaluation.area == "subject"
    return platoons and subject


def _evaluation(
    raw: loop.RawRun,
    demand: Demand | None,
    controller: str,
    params: Mapping[str, float],
    seed: int,
    queue_source: QueueSource,
    phases: tuple[str, ...],
) -> Evaluation:
    """Every measure of a finished run (`phases` names the signal's phases; a
    SUMO-network site, demand None, measures their queues, not streets)."""
    if demand is None:
        queues = {name: measures.queue_measures(raw.queue_m[name]) for name in phases}
        return Evaluation(
            controller=controller,
            params=dict(params),
            seed=seed,
            arrivals=ROUTE_FILES,
            major_scale=1.0,
            minor_scale=1.0,
            queue_source=queue_source,
            overall=measures.overall_measures({}, raw.trips, raw.greens, queues.values()),
            streets={},
            cycles=measures.cycles(raw.greens, raw.end_s, phases),
            time_series=[],
            phases=queues,
            approaches=measures.approach_measures(raw.trips, raw.approach_queue_m),
            movements=measures.movement_measures(raw.trips),
        )
    streets = {
        street: measures.street_measures(
            [t for t in raw.trips if t.street == street],
            raw.queue_m[street],
            raw.served[street],
            raw.greens,
            phase,
        )
        for phase, street in enumerate(raw.queue_m)  # the streets measured
    }
    return Evaluation(
        controller=controller,
        params=dict(params),
        seed=seed,
        arrivals=demand.arrivals,
        major_scale=demand.major_scale,
        minor_scale=demand.minor_scale,
        queue_source=queue_source,
        overall=measures.overall_measures(streets, raw.trips, raw.greens),
        streets=streets,
        cycles=measures.cycles(raw.greens, raw.end_s, phases),
        time_series=measures.time_series(raw.trips, raw.queue_m, raw.queue_sample_s, raw.end_s),
    )
