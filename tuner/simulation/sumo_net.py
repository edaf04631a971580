"""Read one traffic light of a SUMO network (`.net.xml`) into a `Signal`, with sumolib.

The green phases are the phases of the light's program that show a G or g and no
y or u (yellow, red-yellow: those are changes between greens, which tuner times
itself) to a link some incoming lane enters (a phase green only to links without a
lane, as a crossing's with no walkers modelled, serves no vehicle: tuner leaves it
out, and the network's own program still runs it), in program order, each named by
its index in the program ("phase 0", "phase 2", ...) unless the program names it. A
phase's min green is its minDur where the program gives one, else `min_green_s`. The
program itself is kept, durations and all, as the `fixed` reference.

Every letter SUMO shows is read. A link's letter where a green phase does not show it
G or g is its red letter (`Signal.red_state`), shown wherever tuner shows it neither
green nor yellow: r; s (stop, then go: a right turn on red, kept in other phases'
greens and in tuner's changes and all-reds); o or O (signal off) for a link off in
every green phase, unsignalised, the same letter in every interval. So each green
phase tuner shows is the program's phase as it is. A program that tuner cannot show
so is refused, naming the phase and the letter: a link shown two different red
letters (r in one phase, s in another), or off in one phase and green in another.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import xml.sax
from pathlib import Path
from typing import Any

import sumolib

from tuner.errors import InputError
from tuner.paths import shown
from tuner.site.signal import (
    OFF,
    OFF_YIELDING,
    PERMITTED,
    RED_LETTERS,
    GreenPhase,
    ProgramStep,
    Signal,
)
from tuner.vocabulary import GREEN, RED, YELLOW

# netconvert's default min duration of an actuated phase (--tls.min-dur).
DEFAULT_MIN_GREEN_S = 5.0
_GREENS = GREEN + PERMITTED
_CHANGING = YELLOW + "u"  # yellow, red-yellow: a phase with either is a change, not a green
_SUMO_LETTERS = _GREENS + _CHANGING + RED_LETTERS
_MEANING = {"r": "red", "s": "stop, then go", "o": "signal off, yield", "O": "signal off"}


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
    net = _read_net(net_path)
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
    sumo_phases = programs[program_id].getPhases()
    program = [
        ProgramStep(p.state, float(p.duration), _given(p.minDur), _given(p.maxDur))
        for p in sumo_phases
    ]
    lanes: dict[int, list[str]] = {}
    for in_lane, _out_lane, link in tls.getConnections():
        lanes.setdefault(link, []).append(in_lane.getID())
    greens = [
        (index, step.state)
        for index, step in enumerate(program)
        if any(c in step.state for c in _GREENS) and not any(c in step.state for c in _CHANGING)
    ]
    phases = []
    for index, state in greens:
        unknown = sorted(set(state) - set(_SUMO_LETTERS))
        if unknown:
            raise InputError(
                f"{where}: traffic light {tls_id!r} phase {index} shows {''.join(unknown)!r}, "
                f"none of SUMO's signal letters ({' '.join(_SUMO_LETTERS)}); correct its program"
            )
        green = [link for link, c in enumerate(state) if c in _GREENS]
        phases.append(
            GreenPhase(
                name=sumo_phases[index].name or f"phase {index}",
                protected_links=tuple(k for k, c in enumerate(state) if c == GREEN),
                permitted_links=tuple(k for k, c in enumerate(state) if c == PERMITTED),
                lanes=tuple(dict.fromkeys(lane for link in green for lane in lanes.get(link, []))),
                min_green_s=program[index].min_duration_s or min_green_s,
            )
        )
    phases = [p for p in phases if p.lanes]  # a phase no vehicle lane enters is no phase
    if not phases:
        raise InputError(
            f"{where}: traffic light {tls_id!r} has no green phase (none of its program's "
            "phases shows G or g without y or u to a link a lane enters); give a signal "
            "that serves its links"
        )
    signal = Signal(tls_id, len(program[0].state), tuple(phases), tuple(program))  # lengths
    red_state = (_red_letter(where, tls_id, link, greens) for link in range(signal.link_count))
    return dataclasses.replace(signal, red_state="".join(red_state))


def _read_net(net_path: Path) -> Any:
    """The network at `net_path` with its programs, read once per file version (a
    site of many lights reads each light from it)."""
    if not net_path.is_file():
        raise InputError(
            f"{shown(net_path)}: no such network file; give the path of a SUMO .net.xml"
        )
    stat = net_path.stat()
    return _read_net_version(str(net_path.resolve()), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=4)
def _read_net_version(path: str, _mtime_ns: int, _size: int) -> Any:
    try:
        return sumolib.net.readNet(path, withPrograms=True)
    except (xml.sax.SAXException, KeyError, ValueError) as error:
        raise InputError(
            f"{shown(Path(path))}: not a SUMO network SUMO can read ({error})"
        ) from None


@dataclasses.dataclass(frozen=True)
class NetLights:
    """A network's traffic lights as reading a site needs them
    (`tuner.site.network_site.NetLights`)."""

    net_path: Path

    def ids(self) -> list[str]:
        """Every traffic light's id, sorted."""
        return sorted(tls.getID() for tls in _read_net(self.net_path).getTrafficLights())

    def headings_deg(self, tls_ids: tuple[str, ...]) -> dict[str, float]:
        """Each incoming edge of the lights -> its compass heading where it meets the
        light (degrees clockwise from north, of its shape's last segment)."""
        net = _read_net(self.net_path)
        headings = {}
        for tls_id in tls_ids:
            for edge in net.getTLS(tls_id).getEdges():
                (x0, y0), (x1, y1) = edge.getShape()[-2:]
                headings[edge.getID()] = math.degrees(math.atan2(x1 - x0, y1 - y0)) % 360
        return dict(sorted(headings.items()))

    def program_greens(self, tls_id: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Each green phase's min green (minDur, else netconvert's default) and its
        duration in the light's program."""
        signal = read_signal(self.net_path, tls_id)
        durations = {step.state: step.duration_s for step in signal.program}
        greens = tuple(durations[signal.state(k, GREEN)] for k in range(len(signal.phases)))
        return tuple(p.min_green_s for p in signal.phases), greens


def _red_letter(where: str, tls_id: str, link: int, greens: list[tuple[int, str]]) -> str:
    """The letter a link shows in the green phases (program index, state) that do not
    show it green: one letter (r if every phase does), never o or O for a link a phase
    shows green (module docstring); InputError otherwise."""
    first: dict[str, int] = {}  # letter -> the first phase showing it
    for index, state in greens:
        first.setdefault(state[link], index)
    held = [c for c in first if c not in _GREENS]
    light = f"{where}: traffic light {tls_id!r}"
    if len(held) > 1:
        (a, phase_a), (b, phase_b) = ((c, first[c]) for c in held[:2])
        raise InputError(
            f"{light} phase {phase_b} shows link {link} {b!r} ({_MEANING[b]}) where phase "
            f"{phase_a} shows it {a!r} ({_MEANING[a]}); tuner shows a link one letter wherever "
            f"it is not green: give link {link} the same letter in every green phase that "
            "does not serve it"
        )
    if held and held[0] in OFF_YIELDING + OFF and len(first) > 1:
        off, green = held[0], next(c for c in first if c in _GREENS)
        raise InputError(
            f"{light} phase {first[off]} shows link {link} {off!r} ({_MEANING[off]}) where "
            f"phase {first[green]} shows it {green!r}; tuner keeps a link off only when it "
            f"is off in every phase: show link {link} {off!r} in every phase or signal it in "
            "every phase"
        )
    return held[0] if held else RED


def _given(duration_s: float | None) -> float | None:
    """A min or max duration as sumolib reads it (-1 or None: not given)."""
    return None if duration_s is None or float(duration_s) < 0 else float(duration_s)
