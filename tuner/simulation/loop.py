"""One run of a scenario through libsumo (or TraCI: `simulator`), the signal driven by a controller.

`run` drives the subject signal from tuner's controller; `run_sumo_program`
lets SUMO run one of its own programs there (`sumo_programs`). Both sense the
light's lanes the same way (`tuner.simulation.sensing`) and record the same
measures and green intervals (`tuner.simulation.recording`); on a site of several
lights SUMO also writes its edge data on the lights' incoming edges, to the run's
temporary directory (`recording.write_edge_data`).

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
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

from tuner.controllers.base import GREEN, RED, YELLOW, GreenRecord, SignalController
from tuner.controllers.sumo_programs import NetworkProgram, ProgramPhase, SumoProgram
from tuner.errors import InputError
from tuner.simulation import fresh_process, gui, simulator
from tuner.simulation.estimators import TRUE_QUEUES, QueueSource, estimate_queue_veh
from tuner.simulation.network import ScenarioFiles, program_additional, sumo_binary
from tuner.simulation.recording import (
    EDGE_DATA_FILE,
    Entry,
    RawRun,
    Recorder,
    read_edge_data,
    read_trips,
    write_edge_data,
)
from tuner.simulation.sensing import ConnectedQueue, Observation, PhaseLanes, phase_lanes
from tuner.simulation.simulator import traci
from tuner.site.signal import Signal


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
def running(
    files: ScenarioFiles,
    seed: int,
    tripinfo: Path | str = "NUL",
    additional: Sequence[Path] = (),
    end_s: float | None = None,
) -> Iterator[None]:
    """Run SUMO on a scenario for the block, and always close it; SUMO writes
    `tripinfo` on closing ("NUL": nowhere). Shown in sumo-gui (`simulator.in_gui`),
    the window is framed on the scenario's signals and a screenshot asked for is
    saved just before `end_s` (counted from the scenario's begin)."""
    if not simulator.in_gui():
        simulator.start(sumo_args(files, seed, tripinfo, additional))
        try:
            yield
        finally:
            traci.close()
        return
    with tempfile.TemporaryDirectory(prefix="tuner-gui-") as tmp:
        at_end_s = None if end_s is None else files.begin_s + end_s
        simulator.start(
            sumo_args(files, seed, tripinfo, additional) + gui.options(at_end_s, Path(tmp))
        )
        try:
            gui.frame(files.signals)
            yield
        except traci.exceptions.FatalTraCIError:
            raise InputError("--gui: sumo-gui was closed before the run's end") from None
        finally:
            with contextlib.suppress(traci.exceptions.FatalTraCIError):
                traci.close()


def sumo_args(
    files: ScenarioFiles, seed: int, tripinfo: Path | str, additional: Sequence[Path] = ()
) -> list[str]:
    """Command line shared by libsumo runs and the bare-`sumo` benchmark; the
    `additional` files (a run's programs, its edge data) are loaded after the
    scenario's own additional file."""
    args = [
        sumo_binary("sumo"),
        "--configuration-file",
        str(files.sumocfg),
        "--seed",
        str(seed),
        "--tripinfo-output",
        str(tripinfo),
        *simulator.tripinfo_options(),
        "--no-warnings",
        "true",
    ]
    if additional:
        args += ["--additional-files", ",".join(map(str, (files.additional, *additional)))]
    return args


def _state_string(signal: Signal, controller: SignalController) -> str:
    """SUMO's state for what a controller shows: its phase's interval, and in a
    change interval the phase it leads to."""
    return signal.state(
        controller.phase, controller.signal()[controller.phase], controller.upcoming_phase
    )


def run(
    files: ScenarioFiles,
    controllers: Sequence[SignalController],
    seed: int,
    end_s: float,
    from_entry: bool,
    queue_source: QueueSource = TRUE_QUEUES,
    arrival_rate_veh_s: Callable[[str, float], float] | None = None,
) -> RawRun:
    """Simulate until `end_s` with `controllers`, fresh ones, driving the scenario's
    signals (one each, in `files.signals` order).

    With `from_entry` a major vehicle is measured from its entry to the subject
    approach: one still upstream of it is left out, and what it lost before is
    not its delay (platoon arrivals, the `subject` evaluation area). The
    controllers' queues come from `queue_source`; estimator est1 is also given
    the true demand rate, `arrival_rate_veh_s(street, t)`.
    """
    if len(controllers) != len(files.signals):
        raise ValueError(f"{len(controllers)} controllers for {len(files.signals)} signals")
    args = (files, tuple(controllers), seed, end_s, from_entry, queue_source, arrival_rate_veh_s)
    return fresh_process.call(_run, *args) if files.fresh_process else _run(*args)


def _run(
    files: ScenarioFiles,
    controllers: tuple[SignalController, ...],
    seed: int,
    end_s: float,
    from_entry: bool,
    queue_source: QueueSource,
    arrival_rate_veh_s: Callable[[str, float], float] | None,
) -> RawRun:
    with _cycle_collection_paused(), tempfile.TemporaryDirectory(prefix="tuner-") as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        edge_data = write_edge_data(files, Path(tmp))
        with running(files, seed, tripinfo, [edge_data] if edge_data else [], end_s):
            raw, entry = _simulate(
                files, controllers, end_s, from_entry, seed, queue_source, arrival_rate_veh_s
            )
        return _finished(raw, tripinfo, files, end_s, entry, edge_data)


def _finished(
    raw: RawRun,
    tripinfo: Path,
    files: ScenarioFiles,
    end_s: float,
    entry: Entry | None,
    edge_data: Path | None,
) -> RawRun:
    """The run with the trips and edge data SUMO wrote on closing."""
    edges = read_edge_data(None if edge_data is None else edge_data.parent / EDGE_DATA_FILE)
    return dataclasses.replace(raw, trips=read_trips(tripinfo, files, end_s, entry), edges=edges)


def _start(files: ScenarioFiles) -> list[PhaseLanes]:
    """Switch each fixed-time light to tuner's plan (the last program loaded is
    active already; this says so); the lanes of each signal's phases (`phase_lanes`)."""
    for tls_id in files.fixed_tls:
        traci.trafficlight.setProgram(tls_id, "tuner")
    return [phase_lanes(files, signal) for signal in files.signals]


@dataclasses.dataclass
class _Driven:
    """A signal tuner's controller drives in a run: what it reads, what it shows, and
    the next step it must see."""

    signal: Signal
    controller: SignalController
    observation: Observation
    shown: tuple[str, ...]
    decision_step: int = 1

    def show(self) -> None:
        traci.trafficlight.setRedYellowGreenState(
            self.signal.tls_id, _state_string(self.signal, self.controller)
        )


def _simulate(
    files: ScenarioFiles,
    controllers: tuple[SignalController, ...],
    end_s: float,
    from_entry: bool,
    seed: int,
    queue_source: QueueSource,
    arrival_rate_veh_s: Callable[[str, float], float] | None,
) -> tuple[RawRun, Entry | None]:
    """Times are counted from the scenario's begin."""
    step_s = traci.simulation.getDeltaT()
    lanes = _start(files)
    n_steps = int(round(end_s / step_s))
    recorder = Recorder(files, lanes, step_s, from_entry)

    cv_queues = None
    if queue_source.estimator != "true":  # the paper's approaches, one lane each
        cv_queues = [
            ConnectedQueue(phase[0], seed, queue_source.penetration) for phase in lanes[0].lanes
        ]

    def read_queue(phase: int) -> float:
        if cv_queues is None:
            return lanes[0].queue_veh(phase)
        observation = cv_queues[phase].observe(time_s)
        rate = arrival_rate_veh_s(files.streets[phase], time_s) if arrival_rate_veh_s else 0.0
        return estimate_queue_veh(
            queue_source.estimator, observation, queue_source.penetration, rate
        )

    driven = [
        _Driven(
            signal,
            controller,
            Observation(signal, phases, read_queue if k == 0 else phases.queue_veh),
            controller.signal(),
        )
        for k, (signal, controller, phases) in enumerate(zip(files.signals, controllers, lanes))
    ]
    for light in driven:
        light.show()
    begin_s = traci.simulation.getTime()
    done = 0  # steps run
    time_s = 0.0
    while done < n_steps:
        # every step while CVs are watched joining the queue, else at a controller's
        # next possible decision or the recorder's next sample, whichever comes first
        if cv_queues is not None:
            wake = done + 1
        else:
            wake = min(min(light.decision_step for light in driven), recorder.next_step(done))
        done = min(wake, n_steps)
        traci.simulationStep(begin_s + done * step_s)  # runs SUMO's steps up to it
        time_s = done * step_s
        for light in driven:
            if done < light.decision_step:
                continue
            new_signal = light.controller.step(time_s, light.observation)
            if new_signal != light.shown:
                if cv_queues is not None:
                    for phase, (old, new) in enumerate(zip(light.shown, new_signal)):
                        if new == RED and old != RED:
                            cv_queues[phase].start_red(time_s)
                light.shown = new_signal
                light.show()
            decision_s = light.controller.next_decision_s(time_s, light.observation)
            # the last step at or before it (a hair's tolerance: waking early is harmless)
            light.decision_step = max(done + 1, math.floor(decision_s / step_s + 1e-9))
        if cv_queues is not None:
            for phase, state in enumerate(driven[0].shown):
                if state == RED:
                    cv_queues[phase].update(time_s)
        recorder.after_step(done)
    greens = {}
    for light in driven:
        light.controller.finish(end_s)
        greens[light.signal.tls_id] = light.controller.greens
    return recorder.result(greens, step_s, end_s), recorder.entry


def run_sumo_program(
    files: ScenarioFiles,
    programs: Sequence[SumoProgram | NetworkProgram],
    seed: int,
    end_s: float,
    from_entry: bool,
) -> RawRun:
    """Simulate until `end_s` with SUMO running `programs` at the scenario's signals
    (one each, in `files.signals` order; `from_entry` as for `run`).

    SUMO's programs are written to a file for this run only; the network's own
    programs run as the network has them. Greens are recorded from the phase SUMO
    shows: start and end at SUMO's switch times, max green = maxDur (the planned
    green of the network's pretimed program, which never maxes out), a max-out when
    the green lasted its maxDur (within half a step), and the queue at the end of
    red read at the last step before the green, as `run` reads it for tuner's
    controller.
    """
    if len(programs) != len(files.signals):
        raise ValueError(f"{len(programs)} programs for {len(files.signals)} signals")
    args = (files, tuple(programs), seed, end_s, from_entry)
    return fresh_process.call(_run_program, *args) if files.fresh_process else _run_program(*args)


def _run_program(
    files: ScenarioFiles,
    programs: tuple[SumoProgram | NetworkProgram, ...],
    seed: int,
    end_s: float,
    from_entry: bool,
) -> RawRun:
    with _cycle_collection_paused(), tempfile.TemporaryDirectory(prefix="tuner-") as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        additional: Path | None = None
        program_ids: list[str | None] = []
        phases: list[list[ProgramPhase]] = []
        sumo_run = {
            s.tls_id: p for s, p in zip(files.signals, programs) if isinstance(p, SumoProgram)
        }
        for signal, program in zip(files.signals, programs):
            if isinstance(program, SumoProgram):
                program_ids.append(program.program_id)
                phases.append(program.phases())
            else:
                program_ids.append(None)
                phases.append(_network_phases(signal))
        if sumo_run:
            additional = Path(tmp) / "program.add.xml"
            signals = tuple(s for s in files.signals if s.tls_id in sumo_run)
            additional.write_text(program_additional(sumo_run, signals))
        edge_data = write_edge_data(files, Path(tmp))
        extra = [path for path in (additional, edge_data) if path is not None]
        with running(files, seed, tripinfo, extra, end_s):
            raw, entry = _simulate_program(files, phases, program_ids, end_s, from_entry)
        return _finished(raw, tripinfo, files, end_s, entry, edge_data)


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


class _Watched:
    """A signal SUMO runs a program at: the green intervals it shows, recorded as SUMO
    switches its phases (`run_sumo_program`)."""

    def __init__(
        self, tls_id: str, phases: list[ProgramPhase], lanes: PhaseLanes, program_id: str | None
    ) -> None:
        self.tls_id, self.phases, self.lanes = tls_id, phases, lanes
        self.judged_max_out = program_id is not None  # a pretimed green never maxes out
        if program_id is not None:
            traci.trafficlight.setProgram(tls_id, program_id)
        self.greens: list[GreenRecord] = []
        self.index = traci.trafficlight.getPhase(tls_id)
        self.start_s, self.queue_at_red_end_veh, self.queue_now_veh = 0.0, 0.0, 0.0

    def before_step(self) -> None:
        """Read the queue of the phase whose green may start at the step (the end of
        its red)."""
        upcoming = self.phases[(self.index + 1) % len(self.phases)]
        if upcoming.interval == GREEN:
            self.queue_now_veh = self.lanes.queue_veh(upcoming.phase)

    def after_step(self, time_s: float, step_s: float) -> None:
        new_index = traci.trafficlight.getPhase(self.tls_id)
        if new_index == self.index:
            return
        green = self.phases[self.index]
        if green.interval == GREEN:
            lasted_max = time_s - self.start_s >= green.max_s - step_s / 2
            self.greens.append(
                GreenRecord(
                    green.phase,
                    self.start_s,
                    time_s,
                    green.max_s,
                    self.judged_max_out and lasted_max,
                    self.queue_at_red_end_veh,
                )
            )
        if self.phases[new_index].interval == GREEN:
            self.start_s, self.queue_at_red_end_veh = time_s, self.queue_now_veh
        self.index = new_index

    def finish(self, end_s: float) -> list[GreenRecord]:
        green = self.phases[self.index]
        if green.interval == GREEN:  # still running at the end
            self.greens.append(
                GreenRecord(
                    green.phase, self.start_s, end_s, green.max_s, False, self.queue_at_red_end_veh
                )
            )
        return self.greens


def _simulate_program(
    files: ScenarioFiles,
    phases: list[list[ProgramPhase]],
    program_ids: list[str | None],
    end_s: float,
    from_entry: bool,
) -> tuple[RawRun, Entry | None]:
    """SUMO runs `program_ids` (None: the network's own, pretimed, program), one a
    signal."""
    step_s = traci.simulation.getDeltaT()
    lanes = _start(files)
    watched = [
        _Watched(signal.tls_id, signal_phases, signal_lanes, program_id)
        for signal, signal_phases, signal_lanes, program_id in zip(
            files.signals, phases, lanes, program_ids
        )
    ]
    n_steps = int(round(end_s / step_s))
    recorder = Recorder(files, lanes, step_s, from_entry)
    for k in range(n_steps):
        time_s = k * step_s  # SUMO switches the signal at the start of the step
        for light in watched:
            light.before_step()
        traci.simulationStep()
        for light in watched:
            light.after_step(time_s, step_s)
        recorder.after_step(k + 1)
    greens = {light.tls_id: light.finish(end_s) for light in watched}
    return recorder.result(greens, step_s, end_s), recorder.entry
