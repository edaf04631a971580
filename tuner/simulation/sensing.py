"""What a run senses at one traffic light through libsumo, read only when asked.

A light's incoming lanes (`Lane`: its queue in metres and vehicles, the vehicles
near its stop line), each green phase's lanes (`PhaseLanes`, built by `phase_lanes`),
the controller's view of a step (`Observation`: stop-bar gaps, queues, approaching
vehicles, the earliest a vehicle can reach a stop bar) and what the connected
vehicles in a queue show at the end of red (`ConnectedQueue`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from tuner.simulation import measures
from tuner.simulation.estimators import CVObservation, is_connected
from tuner.simulation.network import (
    APPROACH,
    QUEUE_DETECTOR,
    QUEUE_MAX_GAP_M,
    QUEUE_SPEED_M_S,
    VEHICLE_TYPE,
    ScenarioFiles,
    queue_detector,
    stop_bar_detector,
)
from tuner.simulation.simulator import traci
from tuner.site.signal import Signal


class Lane:
    """Cheap per-step sensing of one incoming lane of the subject signal by its
    lane-area detector `detector` (vehicles at or below 10 km/h)."""

    def __init__(self, lane: str, detector: str, vehicle_length_m: Callable[[str], float]) -> None:
        self.lane = lane
        self.edge = traci.lane.getEdgeID(lane)
        self.length_m = traci.lane.getLength(lane)
        self.vehicle_length_m = vehicle_length_m
        self.queue_detector = detector

    def queue_m(self) -> float:
        """Back of queue from the stop line (measures.queue_length_m)."""
        queued = traci.lanearea.getJamLengthVehicle(self.queue_detector)
        if queued == 0:
            return 0.0
        return measures.queue_length_m(
            reversed(traci.lane.getLastStepVehicleIDs(self.lane)),  # front first
            traci.vehicle.getLanePosition,
            traci.vehicle.getSpeed,
            self.length_m,
            self.vehicle_length_m,
            QUEUE_SPEED_M_S,
            QUEUE_MAX_GAP_M,
            queued,
        )

    def queue_veh(self) -> float:
        """Vehicles at or below 10 km/h on the lane, plus those waiting to enter its edge."""
        return traci.lanearea.getJamLengthVehicle(self.queue_detector) + len(
            traci.edge.getPendingVehicles(self.edge)
        )

    def approaching_veh(self, within_m: float) -> int:
        """Vehicles on the lane whose front is within `within_m` of the stop line."""
        count = 0
        for vid in reversed(traci.lane.getLastStepVehicleIDs(self.lane)):  # front first
            if self.length_m - traci.vehicle.getLanePosition(vid) > within_m:
                break
            count += 1
        return count


class _StopBarReach:
    """How soon a vehicle can reach a lane's stop-bar detector (s), on a scenario whose
    vehicles enter a lane only at its start (`ScenarioFiles.enters_at_lane_start`) and
    on a lane that is its edge's only one (no lane changes into it): no vehicle passes
    the lane's front one or drives faster than the fastest vehicle type's max speed,
    and one entering an empty lane has its front at most the longest type's length in."""

    def __init__(self, lane: str, top_speed_m_s: float, longest_m: float) -> None:
        self.lane, self.top_speed_m_s = lane, top_speed_m_s
        self.detector_m = traci.inductionloop.getPosition(stop_bar_detector(lane))
        self.empty_s = max(0.0, self.detector_m - longest_m) / top_speed_m_s

    def earliest_s(self) -> float:
        vehicles = traci.lane.getLastStepVehicleIDs(self.lane)  # the front one last
        if not vehicles:
            return self.empty_s
        ahead_m = self.detector_m - traci.vehicle.getLanePosition(vehicles[-1])
        return max(0.0, ahead_m) / self.top_speed_m_s


class PhaseLanes:
    """The incoming lanes of each green phase (a lane two phases serve is one
    `Lane`) and, of those, the ones whose every movement it lets go (`whole`; a
    lane of left and through movements is not whole in a protected-left phase).

    A phase's queue, in vehicles or metres, is its longest lane's: the lane that
    needs the most green decides how long the phase must be served, and a sum
    would favour phases with many lanes. Its approaching vehicles are those on
    its whole lanes (a through vehicle at the head of a shared lane is not going
    in a left-turn phase); those its green holds at red are on the lanes it does
    not serve at all. The paper's phases have one lane each."""

    def __init__(
        self,
        lanes: list[list[Lane]],
        whole: list[list[Lane]],
        reach: list[list[_StopBarReach]] | None = None,
    ) -> None:
        self.lanes, self.whole, self.reach = lanes, whole, reach
        self.every = list({id(lane): lane for phase in lanes for lane in phase}.values())
        self.red_lanes = [[lane for lane in self.every if lane not in served] for served in lanes]

    def earliest_detection_s(self, phase: int) -> float:
        """`Observation.earliest_detection_s`: 0 unless every lane of the phase has a
        `_StopBarReach`."""
        if self.reach is None or not self.reach[phase]:
            return 0.0
        return min(reach.earliest_s() for reach in self.reach[phase])

    def queue_veh(self, phase: int) -> float:
        return max(lane.queue_veh() for lane in self.lanes[phase])

    def lanes_queue_m(self) -> list[float]:
        """Each lane's queue (m) now, in the order of `every`."""
        return [lane.queue_m() for lane in self.every]

    def longest(self, lanes_queue_m: np.ndarray) -> tuple[list[np.ndarray], dict[str, np.ndarray]]:
        """From samples of `lanes_queue_m` (a row each), each phase's queue and each
        approach's (an incoming edge's longest lane's), a value per sample."""
        column = {id(lane): k for k, lane in enumerate(self.every)}
        edges: dict[str, list[int]] = {}
        for k, lane in enumerate(self.every):
            edges.setdefault(lane.edge, []).append(k)
        phases_m = [
            lanes_queue_m[:, [column[id(lane)] for lane in phase]].max(axis=1)
            for phase in self.lanes
        ]
        return phases_m, {edge: lanes_queue_m[:, ks].max(axis=1) for edge, ks in edges.items()}

    def approaching_veh(self, phase: int, within_m: float) -> int:
        return sum(lane.approaching_veh(within_m) for lane in self.whole[phase])

    def approaching_red_veh(self, green: int, within_m: float) -> int:
        return sum(lane.approaching_veh(within_m) for lane in self.red_lanes[green])


class _StopBarGaps:
    """Each phase's time since one of its stop-bar detectors (one per incoming
    lane) last saw a vehicle (s), read from SUMO only when the controller asks."""

    def __init__(self, signal: Signal) -> None:
        self.detectors = [[stop_bar_detector(lane) for lane in p.lanes] for p in signal.phases]

    def __getitem__(self, phase: int) -> float:
        return min(map(traci.inductionloop.getTimeSinceDetection, self.detectors[phase]))

    def __len__(self) -> int:
        return len(self.detectors)


class Observation:
    """The controller's view of one step (`tuner.controllers.base.Observation`), read
    from SUMO only when asked; `read_queue` applies the run's queue source."""

    def __init__(
        self, signal: Signal, phases: PhaseLanes, read_queue: Callable[[int], float]
    ) -> None:
        self.time_since_detection_s = _StopBarGaps(signal)
        self.phases = phases
        self.read_queue = read_queue

    def queue_veh(self, phase: int) -> float:
        return self.read_queue(phase)

    def approaching_veh(self, phase: int, within_m: float) -> int:
        return self.phases.approaching_veh(phase, within_m)

    def approaching_red_veh(self, green: int, within_m: float) -> int:
        return self.phases.approaching_red_veh(green, within_m)

    def earliest_detection_s(self, phase: int) -> float:
        return self.phases.earliest_detection_s(phase)


class ConnectedQueue:
    """What the CVs in one approach's queue show at the end of red: (l, t, m, R).

    Each step of the red, every CV newly at or below 10 km/h is noted with the
    time it joined the queue; CVs already queued when the red began joined at
    t = 0. At the end of red the queued vehicles are counted from the stop line;
    `observe` first notes that step's joiners, so it does not depend on whether
    the caller has run the step's `update` yet.
    """

    def __init__(self, approach: Lane, seed: int, penetration: float) -> None:
        self.approach = approach
        self.seed = seed
        self.penetration = penetration
        self._connected: dict[str, bool] = {}
        self._red_start_s = 0.0
        self._joined_s: dict[str, float] = {}

    def is_cv(self, vid: str) -> bool:
        if vid not in self._connected:
            self._connected[vid] = is_connected(self.seed, vid, self.penetration)
        return self._connected[vid]

    def start_red(self, time_s: float) -> None:
        self._red_start_s = time_s
        self._joined_s = {}
        self.update(time_s)

    def update(self, time_s: float) -> None:
        for vid in traci.lane.getLastStepVehicleIDs(self.approach.lane):
            if (
                self.is_cv(vid)
                and vid not in self._joined_s
                and traci.vehicle.getSpeed(vid) <= QUEUE_SPEED_M_S
            ):
                self._joined_s[vid] = time_s

    def observe(self, time_s: float) -> CVObservation:
        self.update(time_s)
        ids = traci.lane.getLastStepVehicleIDs(self.approach.lane)[::-1]  # front first
        queued = [v for v in ids if traci.vehicle.getSpeed(v) <= QUEUE_SPEED_M_S]
        last, cvs, joined_s = 0, 0, self._red_start_s
        for position, vid in enumerate(queued, start=1):
            if self.is_cv(vid):
                last, cvs = position, cvs + 1
                joined_s = self._joined_s.get(vid, self._red_start_s)
        red_s = max(time_s - self._red_start_s, traci.simulation.getDeltaT())
        return CVObservation(last, joined_s - self._red_start_s if last else 0.0, cvs, red_s)


def phase_lanes(files: ScenarioFiles, signal: Signal) -> PhaseLanes:
    """The lanes of each phase of `signal`: the paper's street approaches with their
    queue detectors, or every incoming lane of a SUMO-network site's light with its
    own (`queue_detector`)."""
    phases = signal.phases
    if files.streets:
        length_m = traci.vehicletype.getLength(VEHICLE_TYPE)
        lanes = [
            [Lane(f"{APPROACH[street]}_0", QUEUE_DETECTOR[street], lambda _: length_m)]
            for street in files.streets
        ]
    else:
        names = dict.fromkeys(lane for phase in phases for lane in phase.lanes)
        lengths_m: dict[str, float] = {}  # a vehicle's length never changes: read it once

        def length_m(vehicle: str) -> float:
            if vehicle not in lengths_m:
                lengths_m[vehicle] = traci.vehicle.getLength(vehicle)
            return lengths_m[vehicle]

        sensed = {n: Lane(n, queue_detector(n), length_m) for n in names}
        lanes = [[sensed[name] for name in phase.lanes] for phase in phases]
    links = traci.trafficlight.getControlledLinks(signal.tls_id)  # (in, out, via) each
    whole = []
    for phase, lanes_of_phase in zip(phases, lanes):
        held = {link[0][0] for k, link in enumerate(links) if link and k not in phase.green_links}
        whole.append([lane for lane in lanes_of_phase if lane.lane not in held])
    reach = None
    single_lanes = all(
        traci.edge.getLaneNumber(traci.lane.getEdgeID(name)) == 1
        for phase in phases
        for name in phase.lanes
    )
    if files.enters_at_lane_start and single_lanes:  # else a vehicle may change lanes into it
        types = traci.vehicletype.getIDList()
        top_speed_m_s = max(map(traci.vehicletype.getMaxSpeed, types))
        longest_m = max(map(traci.vehicletype.getLength, types))
        reach = [
            [_StopBarReach(name, top_speed_m_s, longest_m) for name in phase.lanes]
            for phase in phases
        ]
    return PhaseLanes(lanes, whole, reach)
