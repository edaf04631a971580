"""The performance measures, each defined once, from what the simulation recorded.

Population: every vehicle demanded in the run, including vehicles still in the
network at the end and vehicles SUMO could not yet insert (tripinfo's
`write-unfinished` and `write-undeparted`). Leaving them out flatters a plan
that lets queues grow. With platoon arrivals, in the intersection's `subject`
evaluation area, the major street's population is the vehicles that reached the
subject approach (past the upstream signal), measured from there; in the `route`
area it is every major vehicle, over its whole route.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tuner.controllers.base import GreenRecord
from tuner.vocabulary import STREETS

TIME_SERIES_BIN_S = 300.0


@dataclass(frozen=True)
class Trip:
    """One vehicle's record in the evaluation area: its street on the paper's site,
    on a SUMO-network site its approach (the incoming edge) and its movement there
    (`tuner.simulation.approaches`); whether it reached its destination by the run's
    end (tripinfo's `arrival`)."""

    street: str
    desired_arrival_s: float
    delay_s: float
    stops: int
    movement: str = ""
    arrived: bool = True


def vehicle_delay_s(time_loss_s: float, depart_delay_s: float, entry_time_loss_s: float) -> float:
    """Delay of one vehicle at the intersection (s).

    SUMO's `timeLoss` (tripinfo) sums step * (vmax - v) / vmax over the trip,
    i.e. the time lost against driving at the desired speed; it excludes the
    wait before insertion, which SUMO reports as `departDelay`. Delay here is
    timeLoss + departDelay, less the time lost before the vehicle entered the
    subject approach (non-zero only behind the upstream signal, and only in the
    `subject` evaluation area). VISSIM's delay, actual minus ideal travel time,
    is the same quantity; like it, this is never negative.
    """
    return max(0.0, time_loss_s + depart_delay_s - entry_time_loss_s)


def vehicle_stops(waiting_count: int, entry_waiting_count: int) -> int:
    """Stops of one vehicle in the evaluation area (those before its entry to the
    subject approach left out as for `vehicle_delay_s`).

    SUMO's `waitingCount` (tripinfo) counts each time the speed drops to 0.1 m/s
    or below, with no hysteresis. VISSIM counts a stop when a vehicle comes to a
    standstill, so the two agree except for stop-and-go creeping in long queues,
    which SUMO counts as extra stops.
    """
    return max(0, waiting_count - entry_waiting_count)


def queue_length_m(
    vehicles_front_first: Iterable[str],
    position_m: Callable[[str], float],
    speed_m_s: Callable[[str], float],
    lane_length_m: float,
    vehicle_length_m: Callable[[str], float],
    queue_speed_m_s: float,
    max_gap_m: float,
    queued_total: int | None = None,
) -> float:
    """Back of queue measured from the stop line (m), as VISSIM's queue counter.

    The queue is the line of vehicles reaching back from the stop line (the
    lane's end) with gaps of at most `max_gap_m` (VISSIM's max clear distance,
    20 m); its length runs from the stop line to the rear of the farthest of
    them that is queued, i.e. at or below `queue_speed_m_s` (10 km/h). Vehicles
    already moving off at the front of a discharging queue keep the line
    connected; a slow vehicle far upstream, cut off by a longer gap, is not a
    queue at the stop line. VISSIM enters the queue below 5 km/h and leaves it
    above 10 km/h; here one 10 km/h threshold serves both, as the paper states.

    `vehicles_front_first` are the lane's vehicles from the stop line back;
    `position_m` gives a vehicle's front position on the lane, `speed_m_s` its
    speed and `vehicle_length_m` its length, read only as needed. When
    `queued_total`, the number of queued vehicles on the lane, is known, reading
    stops at the last of them.
    """
    back_m = None
    seen = 0
    line_end_m = lane_length_m
    for vehicle in vehicles_front_first:
        front_m = position_m(vehicle)
        if line_end_m - front_m > max_gap_m:
            break
        line_end_m = front_m - vehicle_length_m(vehicle)
        if speed_m_s(vehicle) <= queue_speed_m_s:
            back_m = line_end_m
            seen += 1
            if seen == queued_total:
                break
    return 0.0 if back_m is None else max(0.0, lane_length_m - back_m)


@dataclass(frozen=True)
class StreetMeasures:
    """Averages over one street's vehicles and the run's duration. Served counts the
    vehicles past the street's stop bar; overall on a SUMO-network site (no street
    measured), those that reached their destination by the run's end, so vehicles
    - served is what a gridlock leaves unfinished (None in a network site's runs
    saved before arrivals were counted). The queues are None where no queue is."""

    delay_s: float
    stops: float
    queue_m: float | None
    max_queue_m: float | None
    vehicles: int
    served: int | None
    max_outs: int


def _mean(values: Sequence[float] | np.ndarray) -> float:
    return float(np.mean(values)) if len(values) else 0.0


@dataclass(frozen=True)
class QueueMeasures:
    """One queue's mean and largest back of queue (m) over the run: a phase's on a
    SUMO-network site (its longest lane's at each sample)."""

    queue_m: float
    max_queue_m: float


def queue_measures(queue_m: np.ndarray) -> QueueMeasures:
    """`queue_m` is the back of queue sampled once a second
    (tuner.simulation.recording.QUEUE_SAMPLE_S)."""
    return QueueMeasures(_mean(queue_m), float(queue_m.max()) if len(queue_m) else 0.0)


@dataclass(frozen=True)
class ApproachMeasures:
    """One approach's, or one of its movements', vehicles on a SUMO-network site: mean
    delay and stops over them, their number, and the approach's queue (its longest
    lane's back of queue, mean and largest, m; None for a movement)."""

    delay_s: float
    stops: float
    vehicles: int
    queue_m: float | None = None
    max_queue_m: float | None = None


def approach_measures(
    trips: list[Trip], queue_m: dict[str, np.ndarray]
) -> dict[str, ApproachMeasures]:
    """Each approach's measures, by name: those of `queue_m` (approach -> its queue
    sampled once a second) and any other that vehicles came in on."""
    names = sorted({*queue_m, *(trip.street for trip in trips if trip.street)})
    out: dict[str, ApproachMeasures] = {}
    for name in names:
        mine = [trip for trip in trips if trip.street == name]
        q = queue_measures(queue_m[name]) if name in queue_m else None
        out[name] = ApproachMeasures(
            _mean([t.delay_s for t in mine]),
            _mean([t.stops for t in mine]),
            len(mine),
            q.queue_m if q else None,
            q.max_queue_m if q else None,
        )
    return out


def movement_measures(trips: list[Trip]) -> dict[str, dict[str, ApproachMeasures]]:
    """Approach -> movement -> its vehicles' measures (no queue: a lane may serve
    several movements); vehicles that never reach the signal left out."""
    groups: dict[str, dict[str, list[Trip]]] = {}
    for trip in trips:
        if trip.street:
            groups.setdefault(trip.street, {}).setdefault(trip.movement, []).append(trip)
    return {
        approach: {
            movement: ApproachMeasures(
                _mean([t.delay_s for t in mine]), _mean([t.stops for t in mine]), len(mine)
            )
            for movement, mine in sorted(by_movement.items())
        }
        for approach, by_movement in sorted(groups.items())
    }


def street_measures(
    trips: list[Trip], queue_m: np.ndarray, served: int, greens: list[GreenRecord], phase: int
) -> StreetMeasures:
    """`queue_m` is the back-of-queue length sampled once a second
    (tuner.simulation.recording.QUEUE_SAMPLE_S)."""
    return StreetMeasures(
        delay_s=_mean([trip.delay_s for trip in trips]),
        stops=_mean([trip.stops for trip in trips]),
        queue_m=_mean(queue_m),
        max_queue_m=float(queue_m.max()) if len(queue_m) else 0.0,
        vehicles=len(trips),
        served=served,
        max_outs=sum(1 for green in greens if green.phase == phase and green.max_out),
    )


def overall_measures(
    streets: dict[str, StreetMeasures],
    trips: list[Trip],
    greens: list[GreenRecord],
    phases: Iterable[QueueMeasures] = (),
) -> StreetMeasures:
    """Intersection totals: delay and stops per vehicle over all vehicles; queue
    lengths are the mean over the streets' approaches (VISSIM's node evaluation
    averages its queue counters), or where no street is measured (a SUMO-network
    site) over the `phases`' queues; served sums the streets', or where none is
    measured counts the vehicles that arrived."""
    # Any: a street's row always holds its queues and served count, which StreetMeasures
    # types as optional for the overall row
    street_rows: list[Any] = list(streets.values())
    queues = street_rows or list(phases)
    return StreetMeasures(
        delay_s=_mean([trip.delay_s for trip in trips]),
        stops=_mean([trip.stops for trip in trips]),
        queue_m=_mean([q.queue_m for q in queues]) if queues else None,
        max_queue_m=max(q.max_queue_m for q in queues) if queues else None,
        vehicles=len(trips),
        served=sum(s.served for s in street_rows) if streets else sum(t.arrived for t in trips),
        max_outs=sum(1 for green in greens if green.max_out),
    )


@dataclass(frozen=True)
class EdgeTotals:
    """One edge's SUMO edge data over a run (`<edgeData>`): the time every vehicle lost
    on it against driving at its desired speed (s, `timeLoss`, summed over vehicles)
    and the number of vehicles that left it (`left`)."""

    time_loss_s: float
    left: int


@dataclass(frozen=True)
class LightMeasures:
    """One controlled light's own measures on a site of several lights.

    `delay_s`: the time lost on the light's incoming edges per vehicle that left them
    (s/veh; the sum over its incoming edges of SUMO's edge-data `timeLoss` over the
    sum of `left`; None where no vehicle left them), `vehicles` that sum of `left`;
    a vehicle still on an incoming edge at the end adds its time lost so far and is
    not counted. Unlike the trip delay, it leaves out the wait before insertion and
    the time lost inside the junction. `max_outs`: its greens that maxed out;
    `queue_m`: the mean over its green phases of each phase's mean queue (m, its
    longest lane's); `cycles`: its complete cycles, `cycle_s` their mean length (s;
    None without any)."""

    delay_s: float | None
    vehicles: int
    max_outs: int
    queue_m: float
    cycles: int
    cycle_s: float | None


def light_measures(
    edges: Iterable[EdgeTotals],
    greens: Iterable[GreenRecord],
    phases: Sequence[QueueMeasures],
    light_cycles: Sequence[Cycle],
) -> LightMeasures:
    """A light's measures (`LightMeasures`) from the edge data of its incoming edges,
    its greens, its green phases' queues and its cycles."""
    edges = list(edges)
    time_loss_s = sum(edge.time_loss_s for edge in edges)
    left = sum(edge.left for edge in edges)
    complete = [c.length_s for c in light_cycles if c.complete]
    return LightMeasures(
        delay_s=time_loss_s / left if left else None,
        vehicles=left,
        max_outs=sum(1 for green in greens if green.max_out),
        queue_m=_mean([q.queue_m for q in phases]),
        cycles=len(complete),
        cycle_s=_mean(complete) if complete else None,
    )


@dataclass(frozen=True)
class CycleGreen:
    """One phase's green in a cycle: its length, the max green in force, whether it
    maxed out, and the queue at the end of its red (vehicles); a phase not served in
    the cycle has green_s 0 and no max green or queue."""

    phase: str
    green_s: float
    max_green_s: float | None
    max_out: bool
    queue_at_red_end_veh: float | None


@dataclass(frozen=True)
class Cycle:
    """One cycle, from one start of phase 0's green to the next (the last runs to the
    end of the run and is not `complete`), with each phase's green in phase order."""

    start_s: float
    length_s: float
    complete: bool
    greens: tuple[CycleGreen, ...]

    def green(self, phase: str) -> CycleGreen:
        """The green of the phase called `phase`."""
        return next(green for green in self.greens if green.phase == phase)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Cycle:
        """A cycle from its `dataclasses.asdict` (a stored run)."""
        greens = tuple(CycleGreen(**green) for green in data["greens"])
        return cls(data["start_s"], data["length_s"], data["complete"], greens)


def cycles(greens: list[GreenRecord], end_s: float, phases: Sequence[str] = STREETS) -> list[Cycle]:
    """The run's cycles: a cycle runs from one start of phase 0's green (the major
    street's) to the next; `phases` names the phases."""
    starts = [g.start_s for g in greens if g.phase == 0]
    out = []
    for k, start_s in enumerate(starts):
        next_s = starts[k + 1] if k + 1 < len(starts) else end_s
        served = []
        for phase, name in enumerate(phases):
            green = next(
                (g for g in greens if g.phase == phase and start_s <= g.start_s < next_s), None
            )
            served.append(
                CycleGreen(
                    name,
                    green.duration_s,
                    green.max_green_s,
                    green.max_out,
                    green.queue_at_red_end_veh,
                )
                if green
                else CycleGreen(name, 0.0, None, False, None)
            )
        out.append(Cycle(start_s, next_s - start_s, k + 1 < len(starts), tuple(served)))
    return out


@dataclass(frozen=True)
class TimeSeriesBin:
    """One street's vehicles in one 5-minute bin: the mean delay and stops of those
    whose desired arrival falls in it, their number, and the time-averaged queue."""

    street: str
    begin_s: float
    delay_s: float
    stops: float
    queue_m: float
    vehicles: int


def time_series(
    trips: list[Trip], queue_m: dict[str, np.ndarray], sample_s: float, end_s: float
) -> list[TimeSeriesBin]:
    """Per street (those of `queue_m`), its 5-minute bins (`TimeSeriesBin`)."""
    bins = []
    edges = np.arange(0.0, end_s + TIME_SERIES_BIN_S, TIME_SERIES_BIN_S)
    for street in queue_m:
        street_trips = [t for t in trips if t.street == street]
        samples = queue_m[street]
        sample_times = (np.arange(len(samples)) + 1) * sample_s
        for begin_s, stop_s in zip(edges[:-1].tolist(), edges[1:].tolist()):
            in_bin = [t for t in street_trips if begin_s <= t.desired_arrival_s < stop_s]
            in_samples = samples[(sample_times > begin_s) & (sample_times <= stop_s)]
            bins.append(
                TimeSeriesBin(
                    street=street,
                    begin_s=begin_s,
                    delay_s=_mean([t.delay_s for t in in_bin]),
                    stops=_mean([t.stops for t in in_bin]),
                    queue_m=_mean(in_samples),
                    vehicles=len(in_bin),
                )
            )
    return bins
