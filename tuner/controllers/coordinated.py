"""Coordinated control, fixed time (`coordinated`) or actuated inside the pattern
(`coordinated-actuated`): every light on one common cycle, each light's greens split
in its own program's proportions (a light without program greens, as the paper's
site's, in proportion to its min greens), and each light's coordinated phase starting
its green at the light's offset in every cycle.

The coordinated phase is a light's first green phase (phase 0). Its offset follows
NTCIP 1202's reference: the time from the start of the site's common cycle (the
run's time 0, and every `cycle_s` after) to the start of the coordinated phase's
green. It is tuned as `offset_pct`, a share of the cycle, so that every value of
the search box is an offset whatever the cycle; each light has its own even where a
study shares the cycle (`ParameterSpec.per_light`).

The greens of a light with green phases k = 0 ... N-1, clearances L (every phase's
yellow plus all-red) and program greens p_k fill the cycle C exactly: g_k is
(C - L) p_k / sum(p), a green below its min green raised to it and the rest of
C - L split again among the others in their proportions. A cycle shorter than the
light's min greens plus L is refused; a study's search box starts at the longest
such cycle of the site's lights (`fit_ranges`).

On the simulation's step grid (`on_step`) each green is cut to whole steps, the
coordinated phase taking what that frees, and the offset is rounded to a step. The
phases run in order, every green ending at its time in the cycle counted from the
coordinated phase's scheduled start, so the cycle never drifts. The run starts in
the coordinated phase's green, which lasts until its first scheduled end at least
its min green after the start (between its min green and its min green plus a
cycle): from then on every cycle is in step. No green is a max-out.

Actuated inside the pattern (NTCIP 1202's coordination): the coordinated phase is held
to its yield point (its green's scheduled end) and then yields only to a phase with a
call; with none it rests in green, the yield point moving on a cycle at a time. Any
other phase is served only when called (a detection since its red began) and only if
its min green ends by its force-off (its green's scheduled end), so an uncalled phase
is skipped; past its min green it ends on a gap-out (`gap_s` without a detection) or
at its force-off (a max-out when it was not gapping): fixed, the scheduled end, so a
phase may use the time an earlier one left; or floating (`floating = 1`), its split's
length after its start, so what the others leave goes to the coordinated phase. The
next called phase that fits follows, else the coordinated phase (an early return to
green, its yield point still the cycle's). No phase is ever forced off past its
force-off, and the coordinated phase's green starts on the offset in every cycle in
which the other phases use all their time.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace

from tuner.controllers.base import Observation, ParameterSpec, PerPhase, SignalController
from tuner.controllers.fixed_time import lost_time_s
from tuner.errors import InputError
from tuner.site.intersection import Light, Timing

TOLERANCE_S = 1e-9  # for times summed from steps such as 0.1 s, not exact in binary
PARAMETERS = (
    ParameterSpec("cycle_s", "s", True, (40, 180), "the common cycle of every light"),
    ParameterSpec(
        "offset_pct",
        "% of the cycle",
        False,
        (0, 100),
        "from the common cycle's start to the start of the light's coordinated phase's "
        "green (phase 0)",
        per_light=True,
    ),
)
# Actuated inside the pattern also chooses its force-offs.
ACTUATED_PARAMETERS = (
    *PARAMETERS,
    ParameterSpec(
        "floating",
        "0 fixed, 1 floating",
        True,
        (0, 1),
        "force-offs: fixed at each split's end in the cycle (0), or floating, a split's "
        "length after the green's start (1)",
    ),
)


def shortest_cycle_s(timing: Timing) -> float:
    """The shortest cycle that holds every min green and clearance."""
    return sum(timing.min_green_s) + lost_time_s(timing)


def split_greens_s(cycle_s: float, program_s: Sequence[float], timing: Timing) -> tuple[float, ...]:
    """Greens that fill `cycle_s` with its clearances, in proportion to `program_s`,
    none below its min green (module docstring); ValueError for a cycle too short."""
    budget_s = cycle_s - lost_time_s(timing)
    if budget_s < sum(timing.min_green_s) - 1e-9:
        raise ValueError(
            f"{cycle_s:g} s is below the shortest cycle {shortest_cycle_s(timing):g} s"
        )
    at_min: set[int] = set()
    # each round raises the greens below their min greens and splits the rest again: at
    # most one round a phase, and one phase is always left to split among
    for _ in program_s:
        free = [k for k in range(len(program_s)) if k not in at_min]
        left_s = budget_s - sum(timing.min_green_s[k] for k in at_min)
        weight = sum(program_s[k] for k in free)
        greens = {k: left_s * program_s[k] / weight for k in free}
        low = {k for k, g in greens.items() if g < timing.min_green_s[k]}
        if not low:
            break
        at_min |= low
    return tuple(timing.min_green_s[k] if k in at_min else greens[k] for k in range(len(program_s)))


def on_step(greens_s: Sequence[float], step_s: float, timing: Timing) -> tuple[float, ...]:
    """`greens_s` in whole steps with the same sum: each cut down to a step but not
    below its min green (rounded up to one), the coordinated phase (0) given the rest;
    ValueError when the min greens leave it too little."""
    steps = [
        max(math.floor(g / step_s + 1e-9), math.ceil(m / step_s - 1e-9))
        for g, m in zip(greens_s, timing.min_green_s)
    ]
    steps[0] += round(sum(greens_s) / step_s) - sum(steps)
    if steps[0] * step_s < timing.min_green_s[0] - 1e-9:
        raise ValueError(f"min greens in whole steps of {step_s:g} s overfill the cycle")
    return tuple(k * step_s for k in steps)


class CoordinatedController(SignalController):
    """Fixed greens on a common cycle, the coordinated phase's green starting at
    `offset_s` into every cycle."""

    _cycle_start_s: float  # the coordinated phase's scheduled start, this cycle
    _end_s: float  # the running green's scheduled end

    def __init__(
        self, timing: Timing, cycle_s: float, offset_s: float, greens_s: Sequence[float]
    ) -> None:
        self.cycle_s, self.offset_s = cycle_s, offset_s % cycle_s
        self.greens_s = tuple(greens_s)
        change_s = timing.yellow_s + timing.all_red_s
        # each green's end, from the coordinated phase's green start
        self._ends_s = [
            sum(self.greens_s[: k + 1]) + k * change_s for k in range(len(self.greens_s))
        ]
        super().__init__(timing)

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        if self._phase == 0:
            # the first scheduled end at least a min green away
            earliest_s = time_s + self.timing.min_green_s[0] - self.greens_s[0] - self.offset_s
            n = math.ceil(earliest_s / self.cycle_s - 1e-9)
            self._cycle_start_s = self.offset_s + n * self.cycle_s
        self._end_s = self._cycle_start_s + self._ends_s[self._phase]
        self._max_green_s = self._end_s - time_s

    def _time_green(self, time_s: float, observation: Observation) -> None:
        if time_s >= self._end_s - TOLERANCE_S:
            self._end_green(time_s, max_out=False)

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        return self._end_s


class CoordinatedActuatedController(CoordinatedController):
    """Actuated inside the pattern (`coordinated-actuated`, module docstring): the
    coordinated phase held to its yield point, the others served when called and
    ended by a gap-out or their force-off, fixed or floating."""

    _chosen: int  # the phase after the green that is ending

    def __init__(
        self,
        timing: Timing,
        cycle_s: float,
        offset_s: float,
        greens_s: Sequence[float],
        floating: bool = False,
    ) -> None:
        self.floating = floating
        super().__init__(timing, cycle_s, offset_s, greens_s)

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        super()._green_started(time_s, observation)
        if self.floating and self._phase != 0:  # its split's length, within its fixed one
            self._end_s = min(self._end_s, time_s + self.greens_s[self._phase])
            self._max_green_s = self._end_s - time_s

    def _time_green(self, time_s: float, observation: Observation) -> None:
        gaps_s = observation.time_since_detection_s
        if self._phase == 0:
            # resting past a yield point: the latest one is this green's
            passed = math.floor((time_s - self._end_s) / self.cycle_s + TOLERANCE_S)
            if passed > 0:
                self._cycle_start_s += passed * self.cycle_s
                self._end_s = self._cycle_start_s + self._ends_s[0]
            if time_s >= self._end_s - TOLERANCE_S:  # the yield point: to a called phase that fits
                chosen = self._called_after(0, time_s, gaps_s)
                if chosen is not None:
                    self._chosen = chosen
                    self._end_green(time_s, max_out=False)
            return
        if time_s - self._interval_start_s < self.timing.min_green_s[self._phase]:
            return
        forced = time_s >= self._end_s - TOLERANCE_S
        if forced or gaps_s[self._phase] >= self.timing.gap_s:
            after = self._called_after(self._phase, time_s, gaps_s)
            self._chosen = 0 if after is None else after
            self._end_green(time_s, max_out=forced and gaps_s[self._phase] < self.timing.gap_s)

    def _called_after(self, phase: int, time_s: float, gaps_s: PerPhase) -> int | None:
        """The first phase after `phase` in the cycle with a call whose min green ends
        before its force-off if its green starts after this one's yellow and all-red;
        None for none (back to the coordinated phase)."""
        change_s = self.timing.yellow_s + self.timing.all_red_s
        for k in range(phase + 1, self.n_phases):
            called = gaps_s[k] <= time_s - self._red_since_s[k]
            force_off_s = self._cycle_start_s + self._ends_s[k]
            if (
                called
                and time_s + change_s + self.timing.min_green_s[k] <= force_off_s + TOLERANCE_S
            ):
                return k
        return None

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        return self._chosen

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        return time_s  # calls and gaps are watched every step


def fit_ranges(
    specs: Sequence[ParameterSpec], lights: Sequence[Light]
) -> tuple[ParameterSpec, ...]:
    """The search box on a site: the cycle from the longest of its lights' shortest
    cycles up (so that every cycle in it holds every light's min greens)."""
    low_s = math.ceil(max(shortest_cycle_s(light.timing) for light in lights))
    fitted = []
    for spec in specs:
        if spec.name == "cycle_s":
            low, high = spec.search_range
            spec = replace(spec, search_range=(max(low, low_s), max(high, low_s + 60)))
        fitted.append(spec)
    return tuple(fitted)


def build(
    params: Mapping[str, float],
    timing: Timing,
    light: Light | None,
    *,
    step_length_s: float,
    actuated: bool = False,
) -> CoordinatedController:
    """A fresh coordinated controller for a light of `timing` (on a SUMO-network site
    `light`, whose program greens give the split; the paper's site has none and splits
    in proportion to its min greens) on a simulation of `step_length_s` steps, its
    parameters checked; `actuated` inside the pattern."""
    cycle_s, offset_pct = params["cycle_s"], params["offset_pct"]
    if not 0 <= offset_pct <= 100:
        raise InputError(
            f"params.offset_pct: {offset_pct:g} is outside the cycle; give 0 to 100 "
            "(100 is 0: the next cycle's start)"
        )
    program_s = light.program_green_s if light else ()
    proportions = program_s if sum(program_s) > 0 else timing.min_green_s
    where = f" of light {light.tls_id!r}" if light else ""
    try:
        greens_s = split_greens_s(cycle_s, proportions, timing)
        greens_s = on_step(greens_s, step_length_s, timing)
    except ValueError as error:
        raise InputError(
            f"params.cycle_s: {error}{where} (its min greens and clearances); raise it"
        ) from None
    offset_s = round(offset_pct / 100 * cycle_s / step_length_s) * step_length_s
    if not actuated:
        return CoordinatedController(timing, cycle_s, offset_s, greens_s)
    floating = params["floating"]
    if floating not in (0, 1):
        raise InputError(f"params.floating: {floating:g}; give 0 (fixed) or 1 (floating)")
    return CoordinatedActuatedController(timing, cycle_s, offset_s, greens_s, floating == 1)
