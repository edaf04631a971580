"""SUMO's own signal programs as peer controllers: `sumo-actuated` and `sumo-delay-based`.

SUMO runs them at the subject signal in place of tuner's phase machine
(`simulation.run_sumo_program`), and the run is measured by the same code. Both
cycle major green, yellow, all-red, minor green, yellow, all-red (an all-red of
0 s is left out) with the intersection's min greens (minDur), yellow and
all-red; gmax1 and gmax2 are the greens' maxDur. SUMO 1.28's rules, read in its
sources and checked in runs:

On a SUMO-network site the cycle is the light's green phases in program order, each
followed by its yellow and all-red, with gmax1 ... gmaxN; SUMO places its detectors
on the lanes of each phase itself (its `actuated` one loop per lane, its
`delay_based` one lane-area detector per lane).

`sumo-actuated`, type "actuated": SUMO's own point loop on each approach,
`detector_gap_s` of travel at the speed limit upstream of the stop line but no
farther than (minDur / `passing_time_s` + 0.5) x 7.5 m, extends a green past
its minDur while the time since its last detection is below `max_gap_s`. Where
it differs from the paper's controller (`controller.ActuatedController`):
- max green counts from the start of the green, not from the conflicting call;
- no rest in green (SUMO rests only with `next` phase lists, not used here): a
  gap-out ends a green with or without a call on the other street, and every
  cycle gives each street at least its min green;
- its gap clock is its own upstream loop (on the paper's site at SUMO's
  defaults 27.8 m up the major approach, 23.5 m up the minor one), not tuner's
  5 m stop-bar loop, read only at whole seconds of green; after a detection the
  green runs at least `detector_gap_s` more, for the vehicle seen to reach the
  stop line.
With the same max greens it has less delay than typical control on the paper's
site, and about as much given tuner's stop-bar loops instead (SUMO's per-lane
detector parameter): the gain is the loop's position; the rules above cost a
little (docs/benchmarks.md has the figures).

`sumo-delay-based`, type "delay_based" (Oertel and Wagner, TRB 2011): a
lane-area detector `detector_range_m` long upstream of each stop line (silently
clipped to the lane) sees the approaching vehicles. Past its minDur a green is
extended while a vehicle on the detector has lost more than `min_time_loss_s`
and can still reach the stop line by maxDur, so a green may end just before its
maxDur. While no vehicle is on the red approach's detector the green is
extended to maxDur but not past it (SUMO's `extendMaxDur` is off), a max-out
with nobody waiting. Its greens need not be whole seconds.

SUMO takes `detector_gap_s` and `passing_time_s` only when a program is loaded,
and libsumo's `setProgramLogic` ignored the parameters given with a program
(max-gap 1 and 5 ran alike), so each run loads the program from a small
additional file (`network.program_additional`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from tuner.controllers.base import (
    GREEN,
    RED,
    YELLOW,
    ParameterSpec,
    check_green_s,
)
from tuner.errors import InputError
from tuner.site.intersection import Timing

_MAX_GREENS = (
    ParameterSpec(
        "gmax1",
        "s",
        True,
        (20, 120),
        "maxDur of the major street's green: its max green, counted from its start",
        per_phase="maxDur of phase {k}'s green: its max green, counted from its start",
    ),
    ParameterSpec(
        "gmax2",
        "s",
        True,
        (5, 60),
        "maxDur of the minor street's green: its max green, counted from its start",
    ),
)


@dataclass(frozen=True)
class ProgramType:
    """One of SUMO's program types: its tlLogic type and the parameters it takes,
    the max greens first."""

    sumo_type: str
    parameters: tuple[ParameterSpec, ...]

    @property
    def defaults(self) -> dict[str, float]:
        """SUMO's default of each parameter that has one (all but the max greens)."""
        return {p.name: p.default for p in self.parameters if p.default is not None}


ACTUATED = ProgramType(
    "actuated",
    (
        *_MAX_GREENS,
        ParameterSpec(
            "max_gap_s",
            "s",
            False,
            (1.0, 6.0),
            "SUMO's max-gap: past its minDur a green is extended while the time since "
            "its loop's last detection is below this",
            3.0,
        ),
        ParameterSpec(
            "detector_gap_s",
            "s",
            False,
            (0.5, 5.0),
            "SUMO's detector-gap: each loop lies this much travel time at the speed "
            "limit upstream of the stop line",
            2.0,
        ),
        ParameterSpec(
            "passing_time_s",
            "s",
            False,
            (0.5, 4.0),
            "SUMO's passing-time: a loop lies no farther than (minDur / passing-time "
            "+ 0.5) x 7.5 m upstream of the stop line",
            1.9,
        ),
    ),
)
DELAY_BASED = ProgramType(
    "delay_based",
    (
        *_MAX_GREENS,
        ParameterSpec(
            "detector_range_m",
            "m",
            False,
            (20.0, 300.0),
            "SUMO's detectorRange: length of the detector upstream of each stop line "
            "that sees the approaching vehicles",
            100.0,
        ),
        ParameterSpec(
            "min_time_loss_s",
            "s",
            False,
            (0.0, 10.0),
            "SUMO's minTimeloss: past its minDur a green is extended while a vehicle "
            "on its detector has lost more time than this",
            1.0,
        ),
    ),
)

# The parameters besides the max greens are > 0, or >= 0 for these.
_MAY_BE_ZERO = ("detector_gap_s", "min_time_loss_s")


@dataclass(frozen=True)
class ProgramPhase:
    """One phase of a SUMO program: green phase `phase` (0 major, 1 minor on the
    paper's site) shows `interval` (a green, its yellow, or the all-red after it)
    and every other link red; a yellow or all-red leads to green phase `upcoming`
    (`Signal.state`: links green in both stay green)."""

    phase: int
    interval: str
    duration_s: float
    min_s: float | None = None
    max_s: float | None = None
    upcoming: int | None = None


@dataclass(frozen=True)
class SumoProgram:
    """One of SUMO's programs for the subject signal, with validated parameters, loaded
    under `program_id`."""

    program_id: str
    sumo_type: str  # its tlLogic type
    params: Mapping[str, float]
    timing: Timing

    @property
    def max_greens_s(self) -> tuple[float, ...]:
        """gmax1 ... gmaxN: one per green phase."""
        return tuple(self.params[f"gmax{k}"] for k in range(1, len(self.timing.min_green_s) + 1))

    def phases(self) -> list[ProgramPhase]:
        """The cycle: each phase's green (minDur = its min green, maxDur = its
        gmax), yellow, then all-red unless the all-red is 0 s."""
        t = self.timing
        phases = []
        for phase, (min_s, max_s) in enumerate(zip(t.min_green_s, self.max_greens_s)):
            upcoming = (phase + 1) % len(t.min_green_s)  # SUMO serves them in turn
            phases.append(ProgramPhase(phase, GREEN, min_s, min_s, max_s))
            phases.append(ProgramPhase(phase, YELLOW, t.yellow_s, upcoming=upcoming))
            if t.all_red_s > 0:
                phases.append(ProgramPhase(phase, RED, t.all_red_s, upcoming=upcoming))
        return phases


@dataclass(frozen=True)
class NetworkProgram:
    """The network's own program at the subject signal of a SUMO-network site, run
    by SUMO as the network file has it: the site's fixed-time reference."""


def make_program(
    program_type: ProgramType, params: Mapping[str, float], timing: Timing, program_id: str
) -> SumoProgram:
    """One of SUMO's programs, its parameters (a max green per phase, gmax1 ... gmaxN,
    and the type's others: the registry checks the names) validated."""
    max_greens = [f"gmax{k}" for k in range(1, len(timing.min_green_s) + 1)]
    others = [p.name for p in program_type.parameters[len(_MAX_GREENS) :]]
    expected = max_greens + others
    values = {name: float(params[name]) for name in expected}
    for name, value in values.items():
        if not math.isfinite(value):
            raise InputError(f"params.{name}: must be a finite number, got {value}")
    for phase, name in enumerate(max_greens):
        check_green_s(name, values[name], phase, timing)
    for name in others:
        if values[name] < 0 or (values[name] == 0 and name not in _MAY_BE_ZERO):
            bound = ">= 0" if name in _MAY_BE_ZERO else "> 0"
            raise InputError(f"params.{name}: must be {bound}, got {values[name]:g}")
    return SumoProgram(program_id, program_type.sumo_type, values, timing)


def actuated_with_max_greens(
    max_greens_s: Mapping[str, float], timing: Timing, program_id: str
) -> SumoProgram:
    """SUMO's actuated program standing in for typical actuated control in sumo-gui:
    its max greens (gmax1 ... gmaxN) as maxDur, the timing's gap as max-gap and
    SUMO's defaults for the rest."""
    params = {**ACTUATED.defaults, **max_greens_s, "max_gap_s": timing.gap_s}
    return make_program(ACTUATED, params, timing, program_id)
