"""What a signal controller is, and the paper's two: a fully actuated phase
machine with NEMA semantics and its max-green policies, in plain Python.

A controller knows nothing about SUMO. Every simulation step it is given the
time and an `Observation` (each phase's stop-bar detector reading, a phase's
queue, the vehicles approaching a phase) and returns each phase's signal
('G', 'y' or 'r') for the next step. Every `SignalController` here shows one
green at a time, each followed by yellow and all-red, and records each green
it showed as a `GreenRecord`, so cycles, greens and max-outs are measured the
same way whatever the rule.

The actuated phase machine (paper section 2 and 3):
- a green lasts at least its min green;
- past the min green it ends on a gap-out (no detection for `gap_s`) only if
  another phase has a call; with no conflicting call it rests in green;
- the max-green timer starts when a conflicting call arrives (at green start if
  one is already waiting) and ends the green at max green (a max-out);
- then yellow, then all-red, then the next phase with a call.
A call on a red phase is any detection since its red began (locking memory).

The max green in force for each green is set by a `MaxGreenPolicy` at green
start, from the queues seen at the end of each phase's red; the policy is told
how each green ended.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from tuner.errors import InputError
from tuner.scenario import Timing

GREEN, YELLOW, RED = "G", "y", "r"


@dataclass(frozen=True)
class ParameterSpec:
    """One parameter of a controller, as a registry and a tuning space read it.
    (The paper tuned only typical and QL control; their optima, one per profile,
    are in the profile files.)"""

    name: str
    unit: str
    integer: bool
    search_range: tuple[float, float]  # the default [low, high] to tune over
    meaning: str
    default: float | None = None  # the value a program uses untuned (SUMO's default)


# The paper's two controllers (their optima, one per profile, are in the profile files).
PARAMETERS = {
    "typical": (
        ParameterSpec("gmax1", "s", True, (20, 120), "major max green"),
        ParameterSpec("gmax2", "s", True, (5, 60), "minor max green"),
    ),
    "ql": (
        ParameterSpec("beta", "s/veh", False, (0.5, 8.0), "max green per queued vehicle share"),
        ParameterSpec("lb1", "s", True, (10, 120), "major max green's lower bound LB1"),
        ParameterSpec("lb2", "s", True, (5, 60), "minor max green's lower bound LB2"),
    ),
}


class Observation(Protocol):
    """What a controller may read at one step; the simulation reads each item
    from SUMO only when the controller asks for it."""

    time_since_detection_s: Sequence[float]  # per phase, 0 while the detector is occupied

    def queue_veh(self, phase: int) -> float:
        """The phase's queue now, from the run's queue source (true counts, or a
        connected-vehicle estimate, which is meant for the end of the phase's red)."""

    def approaching_veh(self, phase: int, within_m: float) -> int:
        """Vehicles on the phase's approach lane within `within_m` of the stop line."""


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
    once per simulation step and `finish` at the end.

    A subclass decides when a green ends (`_time_green`, which calls
    `_end_green`), which phase comes next (`_next_phase`) and sets up each green
    (`_green_started`, which sets `_max_green_s`). It sets its own state before
    calling `SignalController.__init__`, which starts phase 0's green.
    """

    def __init__(self, timing: Timing, start_s: float = 0.0):
        self.timing = timing
        self.n_phases = len(timing.min_green_s)
        self.greens: list[GreenRecord] = []
        # the other phases after each phase, in turn
        self._others = [
            tuple((phase + k) % self.n_phases for k in range(1, self.n_phases))
            for phase in range(self.n_phases)
        ]
        self._phase = 0
        self._red_since_s = [start_s] * self.n_phases
        self._max_green_s = timing.max_green_upper_bound_s
        self._start_green(start_s, None)

    def signal(self) -> tuple[str, ...]:
        """Each phase's signal now."""
        return self._signal

    def step(self, time_s: float, observation: Observation) -> tuple[str, ...]:
        """Advance to `time_s` and return the signal to show from now on."""
        if self._interval == GREEN:
            self._time_green(time_s, observation)
        elif self._interval == YELLOW and time_s - self._interval_start_s >= self.timing.yellow_s:
            self._set_interval(RED, time_s)
            self._red_since_s[self._phase] = time_s
        if self._interval == RED and time_s - self._interval_start_s >= self.timing.all_red_s:
            self._phase = self._next_phase(time_s, observation)
            self._start_green(time_s, observation)
        return self._signal

    def finish(self, time_s: float) -> None:
        """Close the green that is running when the simulation ends."""
        if self._interval == GREEN:
            self._record_green(time_s, max_out=False)

    @abc.abstractmethod
    def _time_green(self, time_s: float, observation: Observation) -> None:
        """One step of the current green: call `_end_green` to end it now."""

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        """The phase to serve after the all-red: the next one in turn."""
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


class MaxGreenPolicy(abc.ABC):
    """Sets the max green of a phase at the start of its green."""

    @abc.abstractmethod
    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        """Max green for `phase`, given the latest end-of-red queue of every phase.

        `queues_veh[phase]` was counted just now, at the end of this phase's red
        (N_i,k+1 in the paper); the others at the end of their latest red (N_j,k).
        """

    def green_ended(self, green: GreenRecord) -> None:  # noqa: B027 - most policies ignore it
        """Hear how a green ended (a max-out or a gap-out); by default, ignore it."""


@dataclass(frozen=True)
class FixedMaxGreen(MaxGreenPolicy):
    """Typical actuated control: the same max green every cycle (gmax1, gmax2)."""

    max_greens_s: tuple[float, ...]

    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        return self.max_greens_s[phase]


@dataclass(frozen=True)
class QueueLengthMaxGreen(MaxGreenPolicy):
    """QL-based control, paper Eqs. 1-2.

    Gmax_i,k+1 = max(LB_i, min(UB, beta * N_i,k+1^2 / (N_i,k+1 + sum_j N_j,k))).
    A third phase only adds its queue to the denominator. With no queue at all
    the fraction is taken as 0, so the max green is LB_i.
    """

    beta: float
    lower_bounds_s: tuple[float, ...]
    upper_bound_s: float

    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        total_veh = sum(queues_veh)
        own_veh = queues_veh[phase]
        demand_s = self.beta * own_veh**2 / total_veh if total_veh > 0 else 0.0
        return max(self.lower_bounds_s[phase], min(self.upper_bound_s, demand_s))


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


def make_policy(controller: str, params: Mapping[str, float], timing: Timing) -> MaxGreenPolicy:
    """Build and validate the max-green policy of a controller by name."""
    if controller not in PARAMETERS:
        raise InputError(f"controller: unknown controller {controller!r}; choose typical or ql")
    check_names(controller, params, [p.name for p in PARAMETERS[controller]])
    if controller == "typical":
        names = ("gmax1", "gmax2")
    else:
        if params["beta"] <= 0:
            raise InputError(f"params.beta: must be > 0, got {params['beta']}")
        names = ("lb1", "lb2")
    for phase, name in enumerate(names):
        check_green_s(name, params[name], phase, timing)
    bounds = tuple(params[name] for name in names)
    if controller == "typical":
        return FixedMaxGreen(bounds)
    return QueueLengthMaxGreen(params["beta"], bounds, timing.max_green_upper_bound_s)


class ActuatedController(SignalController):
    """The actuated phase machine (module docstring) with a max-green policy."""

    def __init__(self, timing: Timing, policy: MaxGreenPolicy, start_s: float = 0.0):
        self.policy = policy
        self._latest_queues_veh = [0.0] * len(timing.min_green_s)
        self._max_timer_start_s: float | None = None
        super().__init__(timing, start_s)

    def _time_green(self, time_s: float, observation: Observation) -> None:
        gaps_s = observation.time_since_detection_s
        if self._max_timer_start_s is None:
            if not self._has_call(time_s, gaps_s):
                return  # no conflicting call: nothing ends the green
            self._max_timer_start_s = time_s
        if time_s - self._interval_start_s >= self.timing.min_green_s[self._phase]:
            max_out = time_s - self._max_timer_start_s >= self._max_green_s
            gapped = gaps_s[self._phase] >= self.timing.gap_s
            if max_out or (gapped and self._has_call(time_s, gaps_s)):
                self._end_green(time_s, max_out)

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        """The next phase in turn with a call, else the next in turn."""
        gaps_s = observation.time_since_detection_s
        others = self._others[self._phase]
        return next((p for p in others if self._is_called(p, time_s, gaps_s)), others[0])

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        phase = self._phase
        self._latest_queues_veh[phase] = self._queue_at_red_end_veh
        self._max_green_s = self.policy.max_green_s(phase, self._latest_queues_veh)
        self._max_timer_start_s = None
        if observation is not None and self._has_call(time_s, observation.time_since_detection_s):
            self._max_timer_start_s = time_s

    def _end_green(self, time_s: float, max_out: bool) -> None:
        super()._end_green(time_s, max_out)
        self.policy.green_ended(self.greens[-1])

    def _is_called(self, phase: int, time_s: float, gaps_s: Sequence[float]) -> bool:
        """A red phase has a call if its detector saw a vehicle since its red began."""
        return gaps_s[phase] <= time_s - self._red_since_s[phase]

    def _has_call(self, time_s: float, gaps_s: Sequence[float]) -> bool:
        """Whether any phase but the current one has a call."""
        return any(self._is_called(phase, time_s, gaps_s) for phase in self._others[self._phase])
