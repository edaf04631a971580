"""What one evaluation measured (`Evaluation`): a typed record of every measure of a
run, overall, per street, phase, approach and movement, with its cycles and time
series; as JSON for `tuner evaluate --json` and the robustness stage's database, and
back (`to_dict`, `from_dict`). Reading it needs no SUMO.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tuner.simulation import measures
from tuner.simulation.estimators import QueueSource
from tuner.vocabulary import STREETS

# A SUMO-network site's demand is its route files, as given.
ROUTE_FILES = "route files"


@dataclass(frozen=True)
class Evaluation:
    """The measures of one run, overall and per street (on a SUMO-network site: the
    queue per green phase, and delay, stops and queue per approach and movement; on a
    site of several lights, each light's cycles and own measures), with cycles and
    time series."""

    controller: str
    params: dict[str, float]
    seed: int
    arrivals: str
    major_scale: float
    minor_scale: float
    queue_source: QueueSource
    overall: measures.StreetMeasures
    streets: dict[str, measures.StreetMeasures]
    cycles: list[measures.Cycle]
    time_series: list[measures.TimeSeriesBin]
    phases: dict[str, measures.QueueMeasures] = dataclasses.field(default_factory=dict)
    approaches: dict[str, measures.ApproachMeasures] = dataclasses.field(default_factory=dict)
    movements: dict[str, dict[str, measures.ApproachMeasures]] = dataclasses.field(
        default_factory=dict
    )
    # on a site of several lights, each light's cycles by its id (`cycles` is empty)
    light_cycles: dict[str, list[measures.Cycle]] = dataclasses.field(default_factory=dict)
    # on a site of several lights, each light's own measures by its id
    lights: dict[str, measures.LightMeasures] = dataclasses.field(default_factory=dict)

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
        out["cycles"] = [dataclasses.asdict(cycle) for cycle in self.cycles]
        if self.light_cycles:
            out["light_cycles"] = {
                light: [dataclasses.asdict(cycle) for cycle in cycles]
                for light, cycles in self.light_cycles.items()
            }
        if self.lights:
            out["lights"] = {light: dataclasses.asdict(m) for light, m in self.lights.items()}
        out["time_series"] = [dataclasses.asdict(b) for b in self.time_series]
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Evaluation:
        """An evaluation from its `to_dict` (a stored run)."""
        approach = measures.ApproachMeasures
        return cls(
            controller=data["controller"],
            params=data["params"],
            seed=data["seed"],
            arrivals=data["arrivals"],
            major_scale=data["major_scale"],
            minor_scale=data["minor_scale"],
            queue_source=QueueSource(**data["queue_source"]),
            overall=measures.StreetMeasures(**data["overall"]),
            streets={s: measures.StreetMeasures(**data[s]) for s in STREETS if s in data},
            cycles=[measures.Cycle.from_dict(cycle) for cycle in data["cycles"]],
            time_series=[measures.TimeSeriesBin(**b) for b in data["time_series"]],
            phases={n: measures.QueueMeasures(**q) for n, q in data.get("phases", {}).items()},
            approaches={a: approach(**m) for a, m in data.get("approaches", {}).items()},
            movements={
                a: {turn: approach(**m) for turn, m in by_turn.items()}
                for a, by_turn in data.get("movements", {}).items()
            },
            light_cycles={
                light: [measures.Cycle.from_dict(cycle) for cycle in cycles]
                for light, cycles in data.get("light_cycles", {}).items()
            },
            lights={
                light: measures.LightMeasures(**m) for light, m in data.get("lights", {}).items()
            },
        )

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
        complete = [c for c in self.cycles if c.complete]
        if complete:
            mean_s = sum(c.length_s for c in complete) / len(complete)
            lines.append(f"{len(complete)} complete cycles, mean length {mean_s:.1f} s")
        if self.lights:
            lines.append("light: delay on its incoming edges, max-outs, queue, cycles")
        for light, own in self.lights.items():
            delay = "-" if own.delay_s is None else f"{own.delay_s:.2f}"
            length = "" if own.cycle_s is None else f" of {own.cycle_s:.1f} s"
            lines.append(
                f"  {light}: {delay} s/veh over {own.vehicles} veh, {own.max_outs} max-outs, "
                f"{own.queue_m:.1f} m, {own.cycles} cycles{length}"
            )
        for light, cycles in self.light_cycles.items():
            complete = [c for c in cycles if c.complete]
            if complete and light not in self.lights:
                mean_s = sum(c.length_s for c in complete) / len(complete)
                lines.append(f"{light}: {len(complete)} complete cycles, mean {mean_s:.1f} s")
        return "\n".join(lines)


def _shown(value: float | None, width: int, spec: str) -> str:
    """A measure right-aligned in `width`, a dash where it was not measured."""
    return f"{'-':>{width}}" if value is None else f"{value:{width}{spec}}"
