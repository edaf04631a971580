"""One run of a scenario through libsumo, the signal driven by a controller.

`run` drives the subject signal from tuner's controller; `run_sumo_program`
lets SUMO run one of its own programs there (`sumo_programs`). Both sense the
light's lanes the same way (`tuner.simulation.sensing`) and record the same
measures and green intervals (`tuner.simulation.recording`).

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
from collections.abc import Callable, Iterator
from pathlib import Path

import libsumo as traci

from tuner.controllers.base import GREEN, RED, YELLOW, GreenRecord, SignalController
from tuner.controllers.sumo_programs import NetworkProgram, ProgramPhase, SumoProgram
from tuner.simulation import fresh_process
from tuner.simulation.estimators import TRUE_QUEUES, QueueSource, estimate_queue_veh
from tuner.simulation.network import ScenarioFiles, program_additional, sumo_binary
from tuner.simulation.recording import Entry, RawRun, Recorder, read_trips
from tuner.simulation.sensing import ConnectedQueue, Observation, PhaseLanes, phase_lanes
from tuner.site.intersection import Intersection
from tuner.site.network_site import NetworkSite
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


def _state_string(signal: Signal, controller: SignalController) -> str:
    """SUMO's state for what a controller shows: its phase's interval, and in a
    change interval the phase it leads to."""
    return signal.state(
        controller.phase, controller.signal()[controller.phase], controller.upcoming_phase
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
        with running(files, seed, tripinfo):
            raw, entry = _simulate(
                files, controller, end_s, from_entry, seed, queue_source, arrival_rate_veh_s
            )
        return dataclasses.replace(raw, trips=read_trips(tripinfo, files, end_s, entry))


def _start(files: ScenarioFiles) -> PhaseLanes:
    """Set the upstream signal's program, if any; the lanes of each phase (`phase_lanes`)."""
    if files.upstream_tls is not None:
        traci.trafficlight.setProgram(files.upstream_tls, "tuner")
    return phase_lanes(files)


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
    recorder = Recorder(files, phases, step_s, from_entry)

    cv_queues = None
    if queue_source.estimator != "true":  # the paper's approaches, one lane each
        cv_queues = [
            ConnectedQueue(lanes[0], seed, queue_source.penetration) for lanes in phases.lanes
        ]

    def read_queue(phase: int) -> float:
        if cv_queues is None:
            return phases.queue_veh(phase)
        observation = cv_queues[phase].observe(time_s)
        rate = arrival_rate_veh_s(files.streets[phase], time_s) if arrival_rate_veh_s else 0.0
        return estimate_queue_veh(
            queue_source.estimator, observation, queue_source.penetration, rate
        )

    observation = Observation(subject, phases, read_queue)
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
        with running(files, seed, tripinfo, additional):
            raw, entry = _simulate_program(files, phases, program_id, end_s, from_entry)
        return dataclasses.replace(raw, trips=read_trips(tripinfo, files, end_s, entry))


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
    recorder = Recorder(files, lanes, step_s, from_entry)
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
