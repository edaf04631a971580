"""What a signal controller is, in plain Python: it knows nothing about SUMO.

At a simulation step a controller is given the time and an `Observation` (each
phase's stop-bar detector reading, a phase's queue, the vehicles approaching a
phase) and returns each phase's signal ('G', 'y' or 'r') for the next step; it
also says until when nothing it reads can change its decision
(`next_decision_s`), so the simulation may run that far without asking it.
Every `SignalController` shows one green at a time, each followed by yellow and
all-red, and records each green it showed as a `GreenRecord`, so cycles, greens
and max-outs are measured the same way whatever the rule. `ParameterSpec`
describes one tunable parameter, as the registry and the tuning spaces read it.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Protocol

from tuner.errors import InputError
from tuner.site.intersection import Timing
from tuner.vocabulary import GREEN, RED, YELLOW


@dataclass(frozen=True)
class ParameterSpec:
    """One parameter of a controller, as a registry and a tuning space read it.
    (The paper tuned only typical and QL control; their optima, one per profile,
    are in the profile files.)"""

    name: str
    unit: str
    integer: bool
    search_range: tuple[float, float]  # the default [low, high] to tune over
    meaning: str  # what it does, for help texts and the report's timing sheet
    default: float | None = None  # the value a program uses untuned (SUMO's default)
    # On the major street's spec of a per-phase pair (gmax1 beside gmax2): its meaning
    # for phase {k} of a signal with any number of green phases (`phase_parameters`).
    per_phase: str | None = None
    # One value per light on a site of several, even where a study shares the others
    # (`tuner.controllers.lights`): a light's offset.
    per_light: bool = False

    @property
    def label(self) -> str:
        """Its name with its unit, e.g. "beta (s/veh)"."""
        return f"{self.name} ({self.unit})"


def phase_parameters(specs: Sequence[ParameterSpec], timing: Timing) -> tuple[ParameterSpec, ...]:
    """The parameters on a signal of len(timing.min_green_s) green phases: a per-phase
    pair (gmax1, gmax2 on the paper's two streets) becomes one parameter per phase,
    gmax1 ... gmaxN, each searched from its phase's min green to the upper bound UB;
    the others stay as they are."""
    stems = {spec.name[:-1] for spec in specs if spec.per_phase}
    expanded: list[ParameterSpec] = []
    for spec in specs:
        stem = spec.name[:-1]
        if spec.per_phase:
            upper_s = math.floor(timing.max_green_upper_bound_s)
            expanded += [
                replace(
                    spec,
                    name=f"{stem}{k}",
                    meaning=spec.per_phase.format(k=k),
                    search_range=(math.ceil(min_green_s), upper_s),
                    per_phase=None,
                )
                for k, min_green_s in enumerate(timing.min_green_s, 1)
            ]
        elif stem not in stems:
            expanded.append(spec)
    return tuple(expanded)


class PerPhase(Protocol):
    """A value per phase, read by its index (a tuple, or read from SUMO when asked)."""

    def __getitem__(self, phase: int) -> float: ...

    def __len__(self) -> int: ...


class Observation(Protocol):
    """What a controller may read at one step; the simulation reads each item
    from SUMO only when the controller asks for it."""

    @property
    def time_since_detection_s(self) -> PerPhase:
        """Per phase, the time since its stop-bar detector last saw a vehicle (s), 0
        while the detector is occupied."""

    def queue_veh(self, phase: int) -> float:
        """The phase's queue now, from the run's queue source (true counts, or a
        connected-vehicle estimate, which is meant for the end of the phase's red);
        a phase of several incoming lanes has its longest lane's queue (the lane
        that needs the most green; a sum would favour phases with many lanes)."""

    def approaching_veh(self, phase: int, within_m: float) -> int:
        """Vehicles within `within_m` of the stop line on the phase's incoming
        lanes whose every movement it lets go."""

    def approaching_red_veh(self, green: int, within_m: float) -> int:
        """Vehicles within `within_m` of the stop line on the incoming lanes phase
        `green` does not serve (each lane once): those its green holds at red."""

    def earliest_detection_s(self, phase: int) -> float:
        """A lower bound on the time (s from now) before any vehicle can reach one of
        the phase's stop-bar detectors (0 where the simulation cannot bound it)."""


@dataclass(frozen=True)
class GreenRecord:
    """One green interval as it was displayed.

    `max_green_s` bounds the green: the max green in force, a controller's cap,
    or a pretimed green's planned length. `max_out` is True when the bound cut
    off a green the rule would have run on; a pretimed green never maxes out.
    """

    phase: int
    start_s: float
    end_s: float
    max_green_s: float
    max_out: bool
    queue_at_red_end_veh: float

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


class SignalController(abc.ABC):
    """One green at a time, each followed by yellow and all-red; call `step`
    at every simulation step up to `next_decision_s` and `finish` at the end.

    A subclass decides when a green ends (`_time_green`, which calls
    `_end_green`), which phase comes next (`_next_phase`) and sets up each green
    (`_green_started`, which sets `_max_green_s`); where its rule allows, it says
    how long a green can go unwatched (`_green_decision_s`). It sets its own
    state before calling `SignalController.__init__`, which starts phase 0's green.
    """

    _max_green_s: float  # the bound of the green running, set by `_green_started`

    def __init__(self, timing: Timing, start_s: float = 0.0) -> None:
        self.timing = timing
        self.n_phases = len(timing.min_green_s)
        self.greens: list[GreenRecord] = []
        # the other phases after each phase, in turn
        self._others = [
            tuple((phase + k) % self.n_phases for k in range(1, self.n_phases))
            for phase in range(self.n_phases)
        ]
        self._phase = 0
        self._upcoming: int | None = None
        self._red_since_s = [start_s] * self.n_phases
        self._start_green(start_s, None)

    def signal(self) -> tuple[str, ...]:
        """Each phase's signal now."""
        return self._signal

    @property
    def phase(self) -> int:
        """The phase whose green, yellow or all-red is running."""
        return self._phase

    @property
    def upcoming_phase(self) -> int | None:
        """In the yellow and all-red, the phase they lead to (chosen when the green
        ended); None in a green."""
        return self._upcoming

    def step(self, time_s: float, observation: Observation) -> tuple[str, ...]:
        """Advance to `time_s` and return the signal to show from now on."""
        if self._interval == GREEN:
            self._time_green(time_s, observation)
            if self._interval == YELLOW:  # the green just ended: what comes next
                self._upcoming = self._next_phase(time_s, observation)
        elif self._interval == YELLOW and time_s - self._interval_start_s >= self.timing.yellow_s:
            self._set_interval(RED, time_s)
            self._red_since_s[self._phase] = time_s
        if self._interval == RED and time_s - self._interval_start_s >= self.timing.all_red_s:
            assert self._upcoming is not None  # chosen as the green ended
            self._phase, self._upcoming = self._upcoming, None
            self._start_green(time_s, observation)
        return self._signal

    def next_decision_s(self, time_s: float, observation: Observation) -> float:
        """The time up to which, after a `step` at `time_s`, every `step` would change
        nothing and return the same signal, whatever the vehicles do meanwhile: the
        simulation need not call `step` before the last step at or before it
        (`time_s` itself: at the next step). Yellow and all-red end on time."""
        if self._interval == YELLOW:
            return self._interval_start_s + self.timing.yellow_s
        if self._interval == RED:
            return self._interval_start_s + self.timing.all_red_s
        return self._green_decision_s(time_s, observation)

    def finish(self, time_s: float) -> None:
        """Close the green that is running when the simulation ends."""
        if self._interval == GREEN:
            self._record_green(time_s, max_out=False)

    @abc.abstractmethod
    def _time_green(self, time_s: float, observation: Observation) -> None:
        """One step of the current green: call `_end_green` to end it now."""

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        """`next_decision_s` in a green; by default the next step (a rule that counts
        or watches every step, such as SOTL's kappa)."""
        return time_s

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        """The phase to serve after the yellow and all-red, chosen as the green ends
        (as NTCIP 1202 sets a phase's next at the end of its green): the next one in
        turn."""
        return self._others[self._phase][0]

    @abc.abstractmethod
    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        """Set up the green just started (`observation` is None for the first one)."""

    def _set_interval(self, interval: str, time_s: float) -> None:
        """Start an interval of the current phase; the signal is built once here."""
        self._interval, self._interval_start_s = interval, time_s
        self._signal = tuple(
            interval if phase == self._phase else RED for phase in range(self.n_phases)
        )

    def _start_green(self, time_s: float, observation: Observation | None) -> None:
        self._queue_at_red_end_veh = (
            0.0 if observation is None else observation.queue_veh(self._phase)
        )
        self._set_interval(GREEN, time_s)
        self._green_started(time_s, observation)

    def _end_green(self, time_s: float, max_out: bool) -> None:
        self._record_green(time_s, max_out)
        self._set_interval(YELLOW, time_s)

    def _record_green(self, time_s: float, max_out: bool) -> None:
        self.greens.append(
            GreenRecord(
                phase=self._phase,
                start_s=self._interval_start_s,
                end_s=time_s,
                max_green_s=self._max_green_s,
                max_out=max_out,
                queue_at_red_end_veh=self._queue_at_red_end_veh,
            )
        )


def parse_params(text: str) -> dict[str, float]:
    """Parse 'gmax1=75,gmax2=15' into {'gmax1': 75.0, 'gmax2': 15.0}."""
    params = {}
    for item in filter(None, (part.strip() for part in text.split(","))):
        name, sep, value = item.partition("=")
        try:
            if not sep:
                raise ValueError
            params[name.strip()] = float(value)
        except ValueError:
            raise InputError(
                f"--params: cannot read {item!r}; write name=value pairs separated by commas, "
                "e.g. gmax1=75,gmax2=15"
            ) from None
    return params


def check_names(controller: str, params: Mapping[str, float], expected: Sequence[str]) -> None:
    """A controller's parameters must be exactly the ones it takes."""
    if set(params) != set(expected):
        raise InputError(
            f"params: {controller} takes exactly {', '.join(expected) or 'no parameters'}; got "
            f"{', '.join(params) or 'none'}"
        )


def check_green_s(name: str, value: float, phase: int, timing: Timing) -> None:
    """A green time of `phase` must lie between its min green and the upper bound UB."""
    min_green_s = timing.min_green_s[phase]
    upper_s = timing.max_green_upper_bound_s
    if value < min_green_s:
        raise InputError(
            f"params.{name}: {value:g} s is below the min green of {min_green_s:g} s; raise it"
        )
    if value > upper_s:
        raise InputError(
            f"params.{name}: {value:g} s is above the upper bound UB = {upper_s:g} s; lower it"
        )
