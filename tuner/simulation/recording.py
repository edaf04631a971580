"""What a run records, whoever drives the signal: the raw record (`RawRun`), the
`Recorder` that fills it as SUMO steps, each vehicle's trip read from SUMO's
tripinfo output (`read_trips`) and, on a site of several lights, SUMO's edge data on
the lights' incoming edges (`write_edge_data`, `read_edge_data`)."""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from tuner.controllers.base import GreenRecord
from tuner.simulation import approaches, measures
from tuner.simulation.network import ENTRY_DETECTOR, SERVED_DETECTOR, ScenarioFiles
from tuner.simulation.sensing import PhaseLanes
from tuner.simulation.simulator import traci
from tuner.site.signal import Signal

# The queue is measured once a second (every step at steps of 1 s or more): at
# shorter steps, sampling every step costs run time and barely moves the mean queue;
# the controller's own end-of-red queues are read when needed.
QUEUE_SAMPLE_S = 1.0
EDGE_DATA_FILE = "edgedata.xml"  # SUMO's edge data, in the run's temporary directory


@dataclass(frozen=True)
class Entry:
    """What each major vehicle brought into the subject approach, read as it entered:
    its time loss (s) and stops so far, by vehicle id (`measured_from_entry` runs)."""

    time_loss_s: dict[str, float]
    waiting_count: dict[str, int]


@dataclass(frozen=True)
class RawRun:
    """What one simulation recorded, before any averaging: queues by street (the
    paper's site) or by phase (`phase_key`), and on a SUMO-network site by approach
    too; the greens each signal showed, by its id; on a site of several lights, SUMO's
    edge data on the lights' incoming edges, by edge id (`read_edge_data`)."""

    trips: list[measures.Trip]
    queue_m: dict[str, np.ndarray]
    served: dict[str, int]
    greens: dict[str, list[GreenRecord]]
    queue_sample_s: float
    end_s: float
    approach_queue_m: dict[str, np.ndarray]
    edges: dict[str, measures.EdgeTotals] = dataclasses.field(default_factory=dict)

    @property
    def all_greens(self) -> list[GreenRecord]:
        """Every signal's greens, signal by signal in the scenario's order."""
        return [green for greens in self.greens.values() for green in greens]


def phase_key(files: ScenarioFiles, tls_id: str, phase: str) -> str:
    """A phase's name in a run's queues: its own on a site of one signal,
    "<light id> <phase>" on a site of several."""
    return phase if len(files.signals) == 1 else f"{tls_id} {phase}"


class Recorder:
    """What every run measures each step, whoever drives the signals: each
    phase's queue once a second (its street's approach on the paper's site, its
    longest lane's on a SUMO-network site), and, `from_entry`, the time loss and
    stops each major vehicle brings into the subject approach."""

    def __init__(
        self, files: ScenarioFiles, lanes: list[PhaseLanes], step_s: float, from_entry: bool
    ) -> None:
        self.streets, self.lanes = files.streets, lanes
        self.names = files.streets or tuple(
            phase_key(files, signal.tls_id, phase.name)
            for signal in files.signals
            for phase in signal.phases
        )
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
            self.lanes_queue_m.append([q for lanes in self.lanes for q in lanes.lanes_queue_m()])
        if self.entry is not None:
            for vid in traci.inductionloop.getLastStepVehicleIDs(ENTRY_DETECTOR):
                if vid not in self.entry.time_loss_s:
                    self.entry.time_loss_s[vid] = traci.vehicle.getTimeLoss(vid)
                    self.entry.waiting_count[vid] = int(
                        traci.vehicle.getParameter(vid, "device.tripinfo.waitingCount")
                    )

    def result(self, greens: dict[str, list[GreenRecord]], step_s: float, end_s: float) -> RawRun:
        """The run as recorded, its trips yet to be read (`read_trips`, after SUMO
        writes them on closing): queues by street, or by phase where no street is
        measured."""
        served = {
            street: traci.inductionloop.getIntervalVehicleNumber(SERVED_DETECTOR[street])
            for street in self.streets
        }
        samples_m = np.array(self.lanes_queue_m, dtype=float).reshape(
            len(self.lanes_queue_m), sum(len(lanes.every) for lanes in self.lanes)
        )
        phases_m: list[np.ndarray] = []
        approaches_m: dict[str, np.ndarray] = {}
        first = 0
        for lanes in self.lanes:  # each signal's columns, in turn
            columns = samples_m[:, first : first + len(lanes.every)]
            first += len(lanes.every)
            signal_phases_m, signal_approaches_m = lanes.longest(columns)
            phases_m += signal_phases_m
            approaches_m.update(signal_approaches_m)
        return RawRun(
            trips=[],
            queue_m=dict(zip(self.names, phases_m, strict=True)),
            served=served,
            greens=greens,
            queue_sample_s=self.steps_per_sample * step_s,
            end_s=end_s,
            approach_queue_m={} if self.streets else approaches_m,
        )


def read_trips(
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
                arrived=float(element.get("arrival", -1)) >= 0,
            )
        )
    return trips


def light_edges(signal: Signal) -> tuple[str, ...]:
    """A light's incoming edges: those of the lanes its green phases serve, each once,
    in phase order (SUMO names a lane `<edge id>_<index>`)."""
    lanes = (lane for phase in signal.phases for lane in phase.lanes)
    return tuple(dict.fromkeys(lane.rsplit("_", 1)[0] for lane in lanes))


def write_edge_data(files: ScenarioFiles, directory: Path) -> Path | None:
    """On a site of several lights, an additional file in `directory` that has SUMO
    write its edge data (time loss, vehicles left) over the whole run for the lights'
    incoming edges only, to `directory`/EDGE_DATA_FILE as it closes; None on a site of
    one light (its records carry no per-light measures)."""
    if len(files.signals) < 2:
        return None
    edges = dict.fromkeys(edge for signal in files.signals for edge in light_edges(signal))
    path = directory / "edgedata.add.xml"
    path.write_text(
        "<additional>\n"
        f'    <edgeData id="tuner-lights" file={quoteattr(str(directory / EDGE_DATA_FILE))} '
        f'edges={quoteattr(" ".join(edges))} writeAttributes="timeLoss left" '
        'excludeEmpty="false"/>\n'
        "</additional>\n"
    )
    return path


def read_edge_data(path: Path | None) -> dict[str, measures.EdgeTotals]:
    """Each edge's totals over the run from SUMO's edge data at `path` (summed over its
    intervals); none where there is no file to read (None)."""
    if path is None:
        return {}
    time_loss_s: dict[str, float] = {}
    left: dict[str, int] = {}
    for element in ET.parse(path).getroot().iter("edge"):
        edge = element.attrib["id"]
        time_loss_s[edge] = time_loss_s.get(edge, 0.0) + float(element.get("timeLoss", 0.0))
        left[edge] = left.get(edge, 0) + int(element.get("left", 0))
    return {edge: measures.EdgeTotals(time_loss_s[edge], left[edge]) for edge in time_loss_s}
