"""A traffic signal as data (no SUMO): its links, its green phases and its own program.

A link is one connection the signal controls, named by its index in SUMO's signal
state. A green phase shows some links protected green ('G': they have right of way)
and some permitted green ('g': they yield, as a left turn across oncoming traffic
does). tuner shows one green phase at a time, then yellow on that phase's green
links, then all red, so any two green phases are shown apart and no conflict table
is needed; a link green in both a phase and the next one stays green through the
change between them. `program` is the signal's own fixed-time program, the `fixed`
reference.

Wherever tuner shows a link neither green nor yellow (in other phases' greens, in
changes, in the all-red) it shows the link's letter in `red_state`: r (red), s (stop,
then go: green after stopping, a right turn on red), o (signal off, blinking yellow:
vehicles yield) or O (signal off: the link keeps its priority, as if unsignalised). A
link that is o or O is not signalised at all: no phase shows it green.
"""

from __future__ import annotations

from dataclasses import dataclass

from tuner.errors import InputError
from tuner.vocabulary import GREEN, RED, YELLOW

PERMITTED = "g"  # SUMO's letter for a permitted (yielding) green
STOP_THEN_GO = "s"  # green after stopping: a right turn on red
OFF_YIELDING, OFF = "o", "O"  # signal off: blinking yellow (yield) or none (keep priority)
RED_LETTERS = RED + STOP_THEN_GO + OFF_YIELDING + OFF  # what a link shows where not served


@dataclass(frozen=True)
class GreenPhase:
    """One green phase: its links and the incoming lanes they leave from (each
    lane once, in link order; the stop-bar detectors of the phase sit on them)."""

    name: str
    protected_links: tuple[int, ...]
    permitted_links: tuple[int, ...]
    lanes: tuple[str, ...]
    min_green_s: float

    @property
    def green_links(self) -> tuple[int, ...]:
        return tuple(sorted(self.protected_links + self.permitted_links))


@dataclass(frozen=True)
class ProgramStep:
    """One phase of the signal's own program as SUMO states it; a min or max
    duration is None where the program gives none."""

    state: str
    duration_s: float
    min_duration_s: float | None = None
    max_duration_s: float | None = None


@dataclass(frozen=True)
class Signal:
    """A signal of `link_count` links, its green phases in cycle order, its own
    program, and `red_state`, each link's letter where tuner shows it neither green nor
    yellow (module docstring; r on every link unless given); invalid data raises
    InputError naming the signal."""

    tls_id: str
    link_count: int
    phases: tuple[GreenPhase, ...]
    program: tuple[ProgramStep, ...] = ()
    red_state: str = ""

    def __post_init__(self) -> None:
        where = f"signal {self.tls_id!r}"
        if not self.red_state:
            object.__setattr__(self, "red_state", RED * self.link_count)
        if len(self.red_state) != self.link_count or not set(self.red_state) <= set(RED_LETTERS):
            raise InputError(
                f"{where}: red state {self.red_state!r} needs {self.link_count} letters, "
                f"each one of {', '.join(RED_LETTERS)}"
            )
        if not self.phases:
            raise InputError(f"{where}: no green phase; its program must show a G or g")
        names = [p.name for p in self.phases]
        if len(set(names)) != len(names):
            raise InputError(f"{where}: phase names repeat ({', '.join(names)}); make them unique")
        for p in self.phases:
            links = p.green_links
            if not links:
                raise InputError(f"{where}: phase {p.name!r} shows no link green")
            if len(set(links)) != len(links):
                raise InputError(f"{where}: phase {p.name!r} shows a link both G and g")
            if links[0] < 0 or links[-1] >= self.link_count:
                raise InputError(
                    f"{where}: phase {p.name!r} names a link outside its links "
                    f"0-{self.link_count - 1}"
                )
            if not p.min_green_s > 0:
                raise InputError(f"{where}: phase {p.name!r} min green must be > 0 s")
            off = [k for k in links if self.red_state[k] in OFF_YIELDING + OFF]
            if off:
                raise InputError(
                    f"{where}: phase {p.name!r} shows link {off[0]} green, which is "
                    f"{self.red_state[off[0]]!r} (signal off): an unsignalised link has no green"
                )
        for k, step in enumerate(self.program):
            if len(step.state) != self.link_count or not step.duration_s > 0:
                raise InputError(
                    f"{where}: program phase {k} ({step.state!r}, {step.duration_s:g} s) needs "
                    f"{self.link_count} letters and a duration > 0 s"
                )

    def state(self, phase: int, interval: str, upcoming: int | None = None) -> str:
        """SUMO's state string for an interval of a phase: its links G or g in the
        green, y in the yellow, and every other link (and every link in the all-red)
        its letter in `red_state` (r, s, o or O); in the yellow and all-red before the
        `upcoming` phase, a link it also shows green keeps its letter (a through
        movement green in both, a left going from permitted to protected: it does not
        stop)."""
        if interval not in (GREEN, YELLOW, RED):
            raise ValueError(f"interval {interval!r} is none of {GREEN}, {YELLOW}, {RED}")
        own = self.phases[phase]
        kept = (
            set()
            if interval == GREEN or upcoming is None
            else set(self.phases[upcoming].green_links)
        )
        letters = list(self.red_state)
        for link in own.green_links:
            if interval == GREEN or link in kept:
                letters[link] = GREEN if link in own.protected_links else PERMITTED
            elif interval == YELLOW:
                letters[link] = YELLOW
        return "".join(letters)
