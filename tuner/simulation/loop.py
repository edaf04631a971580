"""The one module that talks to SUMO: run a scenario under a controller via libsumo.

`run` drives the subject signal from tuner's controller; `run_sumo_program`
lets SUMO run one of its own programs there (`sumo_programs`). Both record the
same measures and green intervals.

Python touches SUMO only when something can change: `run` advances SUMO in one
call to the controller's next possible decision (`SignalController.next_decision_s`)
or the next queue sample, whichever comes first, and every step only where a rule
needs it (the CVs' queue joining times, vehicles entering from the upstream signal).
The greens and measures are those of stepping every step, bit for bit (tests;
`benchmarks/decision_digests.py`).

libsumo runs one simulation per process (two threads fail or, worse, return
wrong numbers), so parallel work must use processes. A site whose SUMO results
depend on what the process ran before (RESCO's cologne1) runs each simulation
in a fresh process (`ScenarioFiles.fresh_process`, `tuner.simulation.fresh_process`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import gc
import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import libsumo as traci
import numpy as np

from tuner.controllers.base import GREEN, RED, YELLOW, GreenRecord, SignalController
from tuner.controllers.sumo_programs import NetworkProgram, ProgramPhase, SumoProgram
from tuner.errors import InputError
from tuner.simulation import approaches, fresh_process, measures
from tuner.simulation.estimators import (
    TRUE_QUEUES,
    CVObservation,
    QueueSource,
    estimate_queue_veh,
    is_connected,
)
from tuner.simulation.network import (
    APPROACH,
    ENTRY_DETECTOR,
    QUEUE_DETECTOR,
    QUEUE_MAX_GAP_M,
    QUEUE_SPEED_M_S,
    SERVED_DETECTOR,
    VEHICLE_TYPE,
    ScenarioFiles,
    program_additional,
    queue_detector,
    stop_bar_detector,
    sumo_binary,
)
from tuner.site.intersection import Intersection
from tuner.site.network_site import NetworkSite
from tuner.site.signal import Signal
from tuner.vocabulary import STREETS

# The queue is measured once a second (every step at steps of 1 s or more): at
# shorter steps, sampling every step costs run time and barely moves the mean queue;
# the controller's own end-of-red queues are read when needed.
QUEUE_SAMPLE_S = 1.0


@dataclass(frozen=True)
class Entry:
    """What each major vehicle brought into the subject approach, read as it entered:
    its time loss (s) and stops so far, by vehicle id (`measured_from_entry` runs)."""

    time_loss_s: dict[str, float]
    waiting_count: dict[str, int]


@dataclass(frozen=True)
class RawRun:
    """What one simulation recorded, before any averaging: queues by street (the
    paper's site) or by phase, and on a SUMO-network site by approach too."""

    trips: list[measures.Trip]
    queue_m: dict[str, np.ndarray]
    served: dict[str, int]
    greens: list[GreenRecord]
    queue_sample_s: float
    end_s: float
    approach_queue_m: dict[str, np.ndarray]


@contextlib.contextmanager
def _cycle_collection_paused() -> Iterator[None]:
    """Pause Python's cycle collector for the block, a run and its tripinfo read.

    A run makes thousands of short-lived objects, freed as they go, and a few hundred
    in cycles (sumolib's network objects); the former trigger collections that scan
    the whole process, and in a tuning worker, which holds many objects, a full one
    costs a sizeable share of a run. The collector runs again after the block, on
    whatever it left.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


@contextlib.contextmanager
def _running(
    files: ScenarioFiles, seed: int, tripinfo: Path | str = "NUL", program: Path | None = None
) -> Iterator[None]:
    """Run libsumo on a scenario for the block, and always close it; SUMO writes
    `tripinfo` on closing ("NUL": nowhere)."""
    traci.start(sumo_args(files, seed, tripinfo, program))
    try:
        yield
    finally:
        traci.close()


def sumo_args(
    files: ScenarioFiles, seed: int, tripinfo: Path | str, program: Path | None = None
) -> list[str]:
    """Command line shared by libsumo runs and the bare-`sumo` benchmark; a
    `program` file is loaded after the scenario's own additional file."""
    args = [
        sumo_binary("sumo"),
        "--configuration-file",
        str(files.sumocfg),
        "--seed",
        str(seed),
        "--tripinfo-output",
        str(tripinfo),
        "--tripinfo-output.write-unfinished",
        "true",
        "--tripinfo-output.write-undeparted",
        "true",
        "--no-warnings",
        "true",
    ]
    if program is not None:
        args += ["--additional-files", f"{files.additional},{program}"]
    return args


class _Lane:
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


class _PhaseLanes:
    """The incoming lanes of each green phase (a lane two phases serve is one
    `_Lane`) and, of those, the ones whose every movement it lets go (`whole`; a
    lane of left and through movements is not whole in a protected-left phase).

    A phase's queue, in vehicles or metres, is its longest lane's: the lane that
    needs the most green decides how long the phase must be served, and a sum
    would favour phases with many lanes. Its approaching vehicles are those on
    its whole lanes (a through vehicle at the head of a shared lane is not going
    in a left-turn phase); those its green holds at red are on the lanes it does
    not serve at all. The paper's phases have one lane each."""

    def __init__(
        self,
        lanes: list[list[_Lane]],
        whole: list[list[_Lane]],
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


class _Observation:
    """The controller's view of one step (`tuner.controllers.base.Observation`), read
    from SUMO only when asked; `read_queue` applies the run's queue source."""

    def __init__(
        self, signal: Signal, phases: _PhaseLanes, read_queue: Callable[[int], float]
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


class _ConnectedQueue:
    """What the CVs in one approach's queue show at the end of red: (l, t, m, R).

    Each step of the red, every CV newly at or below 10 km/h is noted with the
    time it joined the queue; CVs already queued when the red began joined at
    t = 0. At the end of red the queued vehicles are counted from the stop line;
    `observe` first notes that step's joiners, so it does not depend on whether
    the caller has run the step's `update` yet.
    """

    def __init__(self, approach: _Lane, seed: int, penetration: float) -> None:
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


def _state_string(signal: Signal, controller: SignalController) -> str:
    """SUMO's state for what a controller shows: its phase's interval, and in a
    change interval the phase it leads to."""
    return signal.state(
        controller.phase, controller.signal()[controller.phase], controller.upcoming_phase
    )


class _Recorder:
    """What every run measures each step, whoever drives the signal: each
    phase's queue once a second (its street's approach on the paper's site, its
    longest lane's on a SUMO-network site), and, `from_entry`, the time loss and
    stops each major vehicle brings into the subject approach."""

    def __init__(
        self, files: ScenarioFiles, phases: _PhaseLanes, step_s: float, from_entry: bool
    ) -> None:
        self.streets, self.phases = files.streets, phases
        self.names = files.streets or tuple(phase.name for phase in files.signal.phases)
        self.steps_per_sample = max(1, round(QUEUE_SAMPLE_S / step_s))
        self.lanes_queue_m: list[list[float]] = []  # a row of `phases.every` a sample
        self.entry = Entry({}, {}) if from_entry else None

    def next_step(self, done: int) -> int:
        """The next step to record after `done` steps: the next queue sample, or, while
        entering major vehicles are read from the entry detector, the next step."""
        if self.entry is not None:
            return done + 1
        return (done // self.steps_per_sample + 1) * self.steps_per_sample

    def after_step(self, done: int) -> None:
        """Record after `done` steps (the steps between since the last call recorded
        nothing: `next_step`)."""
        if done % self.steps_per_sample == 0:
            self.lanes_queue_m.append(self.phases.lanes_queue_m())
        if self.entry is not None:
            for vid in traci.inductionloop.getLastStepVehicleIDs(ENTRY_DETECTOR):
                if vid not in self.entry.time_loss_s:
                    self.entry.time_loss_s[vid] = traci.vehicle.getTimeLoss(vid)
                    self.entry.waiting_count[vid] = int(
                        traci.vehicle.getParameter(vid, "device.tripinfo.waitingCount")
                    )

    def result(self, greens: list[GreenRecord], step_s: float, end_s: float) -> RawRun:
        """The run as recorded, its trips yet to be read (`_read_trips`, after SUMO
        writes them on closing): queues by street, or by phase where no street is
        measured."""
        served = {
            street: traci.inductionloop.getIntervalVehicleNumber(SERVED_DETECTOR[street])
            for street in self.streets
        }
        samples_m = np.array(self.lanes_queue_m, dtype=float).reshape(
            len(self.lanes_queue_m), len(self.phases.every)
        )
        phases_m, approaches_m = self.phases.longest(samples_m)
        return RawRun(
            trips=[],
            queue_m=dict(zip(self.names, phases_m, strict=True)),
            served=served,
            greens=greens,
            queue_sample_s=self.steps_per_sample * step_s,
            end_s=end_s,
            approach_queue_m={} if self.streets else approaches_m,
        )


def run(
    files: ScenarioFiles,
    intersection: Intersection | NetworkSite,
    controller: SignalController,
    seed: int,
    end_s: float,
    from_entry: bool,
    queue_source: QueueSource = TRUE_QUEUES,
    arrival_rate_veh_s: Callable[[str, float], float] | None = None,
) -> RawRun:
    """Simulate until `end_s` with `controller`, a fresh one, driving the subject signal.

    With `from_entry` a major vehicle is measured from its entry to the subject
    approach: one still upstream of it is left out, and what it lost before is
    not its delay (platoon arrivals, the `subject` evaluation area). The
    controller's queues come from `queue_source`; estimator est1 is also given
    the true demand rate, `arrival_rate_veh_s(street, t)`.
    """
    args = (files, controller, seed, end_s, from_entry, queue_source, arrival_rate_veh_s)
    return fresh_process.call(_run, *args) if files.fresh_process else _run(*args)


def _run(
    files: ScenarioFiles,
    controller: SignalController,
    seed: int,
    end_s: float,
    from_entry: bool,
    queue_source: QueueSource,
    arrival_rate_veh_s: Callable[[str, float], float] | None,
) -> RawRun:
    with _cycle_collection_paused(), tempfile.TemporaryDirectory(prefix="tuner-") as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        with _running(files, seed, tripinfo):
            raw, entry = _simulate(
                files, controller, end_s, from_entry, seed, queue_source, arrival_rate_veh_s
            )
        return dataclasses.replace(raw, trips=_read_trips(tripinfo, files, end_s, entry))


def _start(files: ScenarioFiles) -> _PhaseLanes:
    """Set the upstream signal's program, if any; the lanes of each phase: the
    paper's street approaches with their queue detectors, or every incoming lane
    of a SUMO-network site with its own (`queue_detector`)."""
    if files.upstream_tls is not None:
        traci.trafficlight.setProgram(files.upstream_tls, "tuner")
    phases = files.signal.phases
    if files.streets:
        length_m = traci.vehicletype.getLength(VEHICLE_TYPE)
        lanes = [
            [_Lane(f"{APPROACH[street]}_0", QUEUE_DETECTOR[street], lambda _: length_m)]
            for street in files.streets
        ]
    else:
        names = dict.fromkeys(lane for phase in phases for lane in phase.lanes)
        lengths_m: dict[str, float] = {}  # a vehicle's length never changes: read it once

        def length_m(vehicle: str) -> float:
            if vehicle not in lengths_m:
                lengths_m[vehicle] = traci.vehicle.getLength(vehicle)
            return lengths_m[vehicle]

        sensed = {n: _Lane(n, queue_detector(n), length_m) for n in names}
        lanes = [[sensed[name] for name in phase.lanes] for phase in phases]
    links = traci.trafficlight.getControlledLinks(files.signal.tls_id)  # (in, out, via) each
    whole = []
    for phase, phase_lanes in zip(phases, lanes):
        held = {link[0][0] for k, link in enumerate(links) if link and k not in phase.green_links}
        whole.append([lane for lane in phase_lanes if lane.lane not in held])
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
    return _PhaseLanes(lanes, whole, reach)


def _simulate(
    files: ScenarioFiles,
    controller: SignalController,
    end_s: float,
    from_entry: bool,
    seed: int,
    queue_source: QueueSource,
    arrival_rate_veh_s: Callable[[str, float], float] | None,
) -> tuple[RawRun, Entry | None]:
    """Times are counted from the scenario's begin."""
    step_s = traci.simulation.getDeltaT()
    subject, tls_id = files.signal, files.signal.tls_id
    phases = _start(files)
    signal = controller.signal()
    traci.trafficlight.setRedYellowGreenState(tls_id, _state_string(subject, controller))
    n_steps = int(round(end_s / step_s))
    recorder = _Recorder(files, phases, step_s, from_entry)

    cv_queues = None
    if queue_source.estimator != "true":  # the paper's approaches, one lane each
        cv_queues = [
            _ConnectedQueue(lanes[0], seed, queue_source.penetration) for lanes in phases.lanes
        ]

    def read_queue(phase: int) -> float:
        if cv_queues is None:
            return phases.queue_veh(phase)
        observation = cv_queues[phase].observe(time_s)
        rate = arrival_rate_veh_s(files.streets[phase], time_s) if arrival_rate_veh_s else 0.0
        return estimate_queue_veh(
            queue_source.estimator, observation, queue_source.penetration, rate
        )

    observation = _Observation(subject, phases, read_queue)
    begin_s = traci.simulation.getTime()
    done, decision_step = 0, 1  # steps run; the next step the controller must see
    while done < n_steps:
        # every step while CVs are watched joining the queue, else at the controller's
        # next possible decision or the recorder's next sample, whichever comes first
        wake = done + 1 if cv_queues is not None else min(decision_step, recorder.next_step(done))
        done = min(wake, n_steps)
        traci.simulationStep(begin_s + done * step_s)  # runs SUMO's steps up to it
        time_s = done * step_s
        if done >= decision_step:
            new_signal = controller.step(time_s, observation)
            if new_signal != signal:
                if cv_queues is not None:
                    for phase, (old, new) in enumerate(zip(signal, new_signal)):
                        if new == RED and old != RED:
                            cv_queues[phase].start_red(time_s)
                signal = new_signal
                traci.trafficlight.setRedYellowGreenState(
                    tls_id, _state_string(subject, controller)
                )
            decision_s = controller.next_decision_s(time_s, observation)
            # the last step at or before it (a hair's tolerance: waking early is harmless)
            decision_step = max(done + 1, math.floor(decision_s / step_s + 1e-9))
        if cv_queues is not None:
            for phase, state in enumerate(signal):
                if state == RED:
                    cv_queues[phase].update(time_s)
        recorder.after_step(done)
    controller.finish(end_s)
    return recorder.result(controller.greens, step_s, end_s), recorder.entry


def run_sumo_program(
    files: ScenarioFiles,
    program: SumoProgram | NetworkProgram,
    seed: int,
    end_s: float,
    from_entry: bool,
) -> RawRun:
    """Simulate until `end_s` with SUMO running `program` at the subject signal
    (`from_entry` as for `run`).

    One of SUMO's programs is written to a file for this run only; the network's
    own program runs as the network has it. Greens are recorded from the phase
    SUMO shows: start and end at SUMO's switch times, max green = maxDur (the
    planned green of the network's pretimed program, which never maxes out), a
    max-out when the green lasted its maxDur (within half a step), and the queue
    at the end of red read at the last step before the green, as `run` reads it
    for tuner's controller.
    """
    args = (files, program, seed, end_s, from_entry)
    return fresh_process.call(_run_program, *args) if files.fresh_process else _run_program(*args)


def _run_program(
    files: ScenarioFiles,
    program: SumoProgram | NetworkProgram,
    seed: int,
    end_s: float,
    from_entry: bool,
) -> RawRun:
    with _cycle_collection_paused(), tempfile.TemporaryDirectory(prefix="tuner-") as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        if isinstance(program, NetworkProgram):
            additional, program_id, phases = None, None, _network_phases(files.signal)
        else:
            additional, program_id = Path(tmp) / "program.add.xml", program.program_id
            additional.write_text(program_additional(program, files.signal))
            phases = program.phases()
        with _running(files, seed, tripinfo, additional):
            raw, entry = _simulate_program(files, phases, program_id, end_s, from_entry)
        return dataclasses.replace(raw, trips=_read_trips(tripinfo, files, end_s, entry))


def _network_phases(signal: Signal) -> list[ProgramPhase]:
    """The network's own program as `ProgramPhase`s: a green phase's green lasts its
    planned duration; a change after it is its yellow (or its red, without a y)."""
    greens = {signal.state(k, GREEN): k for k in range(len(signal.phases))}
    last = next(greens[p.state] for p in reversed(signal.program) if p.state in greens)
    phases = []
    for p in signal.program:
        if p.state in greens:
            last = greens[p.state]
            phases.append(ProgramPhase(last, GREEN, p.duration_s, None, p.duration_s))
        else:
            phases.append(ProgramPhase(last, YELLOW if YELLOW in p.state else RED, p.duration_s))
    return phases


def _simulate_program(
    files: ScenarioFiles,
    phases: list[ProgramPhase],
    program_id: str | None,
    end_s: float,
    from_entry: bool,
) -> tuple[RawRun, Entry | None]:
    """SUMO runs `program_id` (None: the network's own, pretimed, program)."""
    step_s = traci.simulation.getDeltaT()
    tls_id = files.signal.tls_id
    lanes = _start(files)
    if program_id is not None:
        traci.trafficlight.setProgram(tls_id, program_id)
    n_steps = int(round(end_s / step_s))
    recorder = _Recorder(files, lanes, step_s, from_entry)
    greens: list[GreenRecord] = []
    index = traci.trafficlight.getPhase(tls_id)
    start_s, queue_at_red_end_veh, queue_now_veh = 0.0, 0.0, 0.0
    for k in range(n_steps):
        time_s = k * step_s  # SUMO switches the signal at the start of the step
        upcoming = phases[(index + 1) % len(phases)]
        if upcoming.interval == GREEN:
            queue_now_veh = lanes.queue_veh(upcoming.phase)
        traci.simulationStep()
        new_index = traci.trafficlight.getPhase(tls_id)
        if new_index != index:
            green = phases[index]
            if green.interval == GREEN:
                max_out = program_id is not None and time_s - start_s >= green.max_s - step_s / 2
                greens.append(
                    GreenRecord(
                        green.phase, start_s, time_s, green.max_s, max_out, queue_at_red_end_veh
                    )
                )
            if phases[new_index].interval == GREEN:
                start_s, queue_at_red_end_veh = time_s, queue_now_veh
            index = new_index
        recorder.after_step(k + 1)
    green = phases[index]
    if green.interval == GREEN:  # still running at the end
        greens.append(
            GreenRecord(green.phase, start_s, end_s, green.max_s, False, queue_at_red_end_veh)
        )
    return recorder.result(greens, step_s, end_s), recorder.entry


def _read_trips(
    tripinfo: Path,
    files: ScenarioFiles,
    end_s: float,
    entry: Entry | None,
) -> list[measures.Trip]:
    """Each vehicle's trip, its times counted from the scenario's begin (as `end_s` is):
    its street (the paper's site) or its approach and movement (a SUMO-network site);
    with `entry`, a major vehicle's is measured from its entry to the subject approach."""
    begin_s, movement = files.begin_s, ""
    trips = []
    for element in ET.parse(tripinfo).getroot().iter("tripinfo"):
        vid = element.attrib["id"]
        if files.streets:
            street = vid.split(".", 1)[0]
        else:
            street, movement = approaches.movement_of(files.movements, vid)
        if entry is not None and street == "major" and vid not in entry.time_loss_s:
            continue  # still upstream of the subject approach
        depart_delay_s = float(element.attrib["departDelay"])
        depart_s = float(element.attrib["depart"])
        trips.append(
            measures.Trip(
                street=street,
                # an undeparted vehicle's departDelay is its wait so far, to the end
                desired_arrival_s=(depart_s - begin_s if depart_s >= 0 else end_s) - depart_delay_s,
                delay_s=measures.vehicle_delay_s(
                    float(element.get("timeLoss", 0.0)),
                    depart_delay_s,
                    entry.time_loss_s.get(vid, 0.0) if entry else 0.0,
                ),
                stops=measures.vehicle_stops(
                    int(element.get("waitingCount", 0)),
                    entry.waiting_count.get(vid, 0) if entry else 0,
                ),
                movement=movement,
            )
        )
    return trips


def measure_saturation_flow(
    intersection: Intersection,
    seeds: Iterable[int] = range(10),
    red_s: float = 150.0,
    first: int = 5,
    last: int = 35,
) -> float:
    """Stop-line saturation flow (veh/h/lane), pooled over seeds.

    The minor approach is held red for `red_s` under 1,500 veh/h (a queue of
    about 60), then given a long green; the flow is 3,600 over the mean
    discharge headway at the exit detector between the `first`-th and `last`-th
    queued vehicles (past the start-up loss). Crossing times are whole steps, so
    the window is long and pooled over seeds. Fewer than `last` crossings is an
    InputError: the intersection's vehicles discharge implausibly slowly.
    """
    from tuner.simulation.network import SERVED_DETECTOR, build_scenario
    from tuner.site.demand import Demand
    from tuner.site.profile import Profile

    profile = Profile("saturation", "", red_s + 200.0, (0.0,), (1500.0,))
    demand = Demand(profile)
    files = build_scenario(intersection, demand)
    red = files.signal.state(STREETS.index("major"), GREEN)  # the minor approach's red
    green = files.signal.state(STREETS.index("minor"), GREEN)
    spans_s = []
    for seed in seeds:
        with _running(files, seed):
            traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, red)
            crossings: dict[str, float] = {}
            while traci.simulation.getTime() < demand.end_s:
                if traci.simulation.getTime() >= red_s:
                    traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, green)
                traci.simulationStep()
                for vid in traci.inductionloop.getLastStepVehicleIDs(SERVED_DETECTOR["minor"]):
                    crossings.setdefault(vid, traci.simulation.getTime())
        times = sorted(crossings.values())
        if len(times) < last:
            green_s = demand.end_s - red_s
            raise InputError(
                f"saturation flow: only {len(times)} vehicles crossed the minor stop line in "
                f"a {green_s:g} s green (seed {seed}); the measurement needs {last}: check the "
                "intersection's [simulation] vehicle settings"
            )
        spans_s.append(times[last - 1] - times[first - 1])
    return 3600.0 * (last - first) / float(np.mean(spans_s))


def observe_fixed_time_queues(
    files: ScenarioFiles,
    seed: int,
    green_s: float,
    red_s: float,
    end_s: float,
    penetrations: Sequence[float],
) -> list[dict[str, Any]]:
    """The paper's estimator experiment: the minor approach alone under a
    fixed-time signal (green, then red). At the end of every red, the true queue
    (vehicles at or below 10 km/h, plus any waiting to enter) and, for each
    penetration rate, the CV observation (l, t, m, R). CV draws are coupled
    across rates and independent of the arrivals, so one run serves every p.
    """
    rows = []
    minor = STREETS.index("minor")
    minor_green, all_red = files.signal.state(minor, GREEN), files.signal.state(minor, RED)
    with _running(files, seed):
        length_m = traci.vehicletype.getLength(VEHICLE_TYPE)
        approach = _Lane(f"{APPROACH['minor']}_0", QUEUE_DETECTOR["minor"], lambda _: length_m)
        cv_queues = {p: _ConnectedQueue(approach, seed, p) for p in penetrations}
        cycle_s = green_s + red_s
        in_red = False
        for k in range(int(round(end_s / traci.simulation.getDeltaT()))):
            time_s = traci.simulation.getTime()
            red_now = time_s % cycle_s >= green_s
            if red_now and not in_red:
                traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, all_red)
                for cv_queue in cv_queues.values():
                    cv_queue.start_red(time_s)
            elif not red_now and (in_red or k == 0):
                if in_red:
                    rows.append(
                        {
                            "seed": seed,
                            "end_of_red_s": time_s,
                            "true_veh": approach.queue_veh(),
                            "observations": {p: q.observe(time_s) for p, q in cv_queues.items()},
                        }
                    )
                traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, minor_green)
            in_red = red_now
            traci.simulationStep()
            if in_red:
                for cv_queue in cv_queues.values():
                    cv_queue.update(traci.simulation.getTime())
    return rows
