"""Read one traffic light of a SUMO network (`.net.xml`) into a `Signal`, with sumolib.

The green phases are the phases of the light's program that show a G or g and no
y or u (those are changes between greens), in program order, each named by its
index in the program ("phase 0", "phase 2", ...) unless the program names it. A
phase's min green is its minDur where the program gives one, else `min_green_s`.
The program itself is kept, durations and all, as the `fixed` reference.
"""

from __future__ import annotations

import xml.sax
from pathlib import Path

import sumolib

from tuner.errors import InputError
from tuner.paths import shown
from tuner.site.signal import PERMITTED, GreenPhase, ProgramStep, Signal
from tuner.vocabulary import GREEN, RED

# netconvert's default min duration of an actuated phase (--tls.min-dur).
DEFAULT_MIN_GREEN_S = 5.0
_CHANGING = "yu"  # yellow, red-yellow: a phase with either is a change, not a green
_GREEN_PHASE_LETTERS = GREEN + PERMITTED + RED


def read_signal(
    net_path: Path | str,
    tls_id: str,
    min_green_s: float = DEFAULT_MIN_GREEN_S,
    program_id: str | None = None,
) -> Signal:
    """The signal `tls_id` of the network at `net_path`, from its program
    `program_id` (by default its only one)."""
    net_path = Path(net_path)
    where = shown(net_path)
    if not net_path.is_file():
        raise InputError(f"{where}: no such network file; give the path of a SUMO .net.xml")
    try:
        net = sumolib.net.readNet(str(net_path), withPrograms=True)
    except (xml.sax.SAXException, KeyError, ValueError) as error:
        raise InputError(f"{where}: not a SUMO network SUMO can read ({error})") from None
    ids = sorted(tls.getID() for tls in net.getTrafficLights())
    if tls_id not in ids:
        raise InputError(
            f"{where}: no traffic light {tls_id!r}; the network's are "
            f"{', '.join(ids) or 'none: choose a network with a traffic light'}"
        )
    tls = net.getTLS(tls_id)
    programs = tls.getPrograms()
    if program_id is None and len(programs) == 1:
        program_id = next(iter(programs))
    if program_id not in programs:
        raise InputError(
            f"{where}: traffic light {tls_id!r} has programs {', '.join(programs)}; "
            "name the one to read"
        )
    program = [
        ProgramStep(p.state, float(p.duration), _given(p.minDur), _given(p.maxDur))
        for p in programs[program_id].getPhases()
    ]
    lanes: dict[int, list[str]] = {}
    for in_lane, _out_lane, link in tls.getConnections():
        lanes.setdefault(link, []).append(in_lane.getID())
    phases = []
    for index, (step, phase) in enumerate(zip(program, programs[program_id].getPhases())):
        state = step.state
        if not any(c in state for c in GREEN + PERMITTED) or any(c in state for c in _CHANGING):
            continue
        other = sorted(set(state) - set(_GREEN_PHASE_LETTERS))
        if other:
            raise InputError(
                f"{where}: traffic light {tls_id!r} phase {index} shows {''.join(other)!r}; "
                "tuner reads green phases of G, g and r only"
            )
        green = [link for link, c in enumerate(state) if c != RED]
        phases.append(
            GreenPhase(
                name=phase.name or f"phase {index}",
                protected_links=tuple(k for k, c in enumerate(state) if c == GREEN),
                permitted_links=tuple(k for k, c in enumerate(state) if c == PERMITTED),
                lanes=tuple(dict.fromkeys(lane for link in green for lane in lanes.get(link, []))),
                min_green_s=step.min_duration_s or min_green_s,
            )
        )
    if not phases:
        raise InputError(
            f"{where}: traffic light {tls_id!r} has no green phase (none of its program's "
            "phases shows G or g without y); give a signal that serves its links"
        )
    return Signal(tls_id, len(program[0].state), tuple(phases), tuple(program))


def _given(duration_s: float | None) -> float | None:
    """A min or max duration as sumolib reads it (-1 or None: not given)."""
    return None if duration_s is None or float(duration_s) < 0 else float(duration_s)
