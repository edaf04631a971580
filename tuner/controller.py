"""A fully actuated phase machine with NEMA semantics, in plain Python.

The controller knows nothing about SUMO. Every simulation step it is given the
time, each phase's stop-bar detector reading (seconds since a vehicle was last
over the detector, 0 while occupied) and a way to read a phase's queue; it
returns each phase's signal ('G', 'y' or 'r') for the next step.

Semantics (paper section 2 and 3):
- a green lasts at least its min green;
- past the min green it ends on a gap-out (no detection for `gap_s`) only if
  another phase has a call; with no conflicting call it rests in green;
- the max-green timer starts when a conflicting call arrives (at green start if
  one is already waiting) and ends the green at max green (a max-out);
- then yellow, then all-red, then the next phase with a call.
A call on a red phase is any detection since its red began (locking memory).

The max green in force for each green is set by a `MaxGreenPolicy` at green
start, from the queues seen at the end of each phase's red.
"""

from __future__ import annotations

import abc
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from tuner.errors import InputError
from tuner.scenario import Timing

GREEN, YELLOW, RED = "G", "y", "r"

PARAMETERS = {"typical": ("gmax1", "gmax2"), "ql": ("beta", "lb1", "lb2")}


class MaxGreenPolicy(abc.ABC):
    """Sets the max green of a phase at the start of its green."""

    @abc.abstractmethod
    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        """Max green for `phase`, given the latest end-of-red queue of every phase.

        `queues_veh[phase]` was counted just now, at the end of this phase's red
        (N_i,k+1 in the paper); the others at the end of their latest red (N_j,k).
        """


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


def make_policy(controller: str, params: Mapping[str, float], timing: Timing) -> MaxGreenPolicy:
    """Build and validate the max-green policy of a controller by name."""
    if controller not in PARAMETERS:
        raise InputError(f"controller: unknown controller {controller!r}; choose typical or ql")
    expected = PARAMETERS[controller]
    if set(params) != set(expected):
        raise InputError(
            f"params: {controller} takes exactly {', '.join(expected)}; got "
            f"{', '.join(params) or 'none'}"
        )
    min_green_s = timing.min_green_s
    upper_s = timing.max_green_upper_bound_s
    if controller == "typical":
        bounds = [params["gmax1"], params["gmax2"]]
        names = ("gmax1", "gmax2")
    else:
        if params["beta"] <= 0:
            raise InputError(f"params.beta: must be > 0, got {params['beta']}")
        bounds = [params["lb1"], params["lb2"]]
        names = ("lb1", "lb2")
    for phase, (name, value) in enumerate(zip(names, bounds)):
        if value < min_green_s[phase]:
            raise InputError(
                f"params.{name}: {value:g} s is below the min green of {min_green_s[phase]:g} s; "
                "raise it"
            )
        if value > upper_s:
            raise InputError(
                f"params.{name}: {value:g} s is above the upper bound UB = {upper_s:g} s; lower it"
            )
    if controller == "typical":
        return FixedMaxGreen(tuple(bounds))
    return QueueLengthMaxGreen(params["beta"], tuple(bounds), upper_s)


@dataclass(frozen=True)
class GreenRecord:
    """One green interval as it was displayed."""

    phase: int
    start_s: float
    end_s: float
    max_green_s: float
    max_out: bool
    queue_at_red_end_veh: float

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


class ActuatedController:
    """The phase machine; call `step` once per simulation step."""

    def __init__(self, timing: Timing, policy: MaxGreenPolicy, start_s: float = 0.0):
        self.timing = timing
        self.policy = policy
        self.n_phases = len(timing.min_green_s)
        self.greens: list[GreenRecord] = []
        self._latest_queues_veh = [0.0] * self.n_phases
        # the other phases after each phase, in turn
        self._others = [
            tuple((phase + k) % self.n_phases for k in range(1, self.n_phases))
            for phase in range(self.n_phases)
        ]
        self._phase = 0
        self._red_since_s = [start_s] * self.n_phases
        self._max_timer_start_s: float | None = None
        self._max_green_s = timing.max_green_upper_bound_s
        self._queue_at_red_end_veh = 0.0
        self._start_green(start_s, read_queue=lambda phase: 0.0)

    def signal(self) -> tuple[str, ...]:
        """Each phase's signal now."""
        return self._signal

    def step(
        self,
        time_s: float,
        time_since_detection_s: Sequence[float],
        read_queue: Callable[[int], float],
    ) -> tuple[str, ...]:
        """Advance to `time_s` and return the signal to show from now on."""
        elapsed_s = time_s - self._interval_start_s
        timing = self.timing
        if self._interval == GREEN:
            if self._max_timer_start_s is None:
                if not self._has_call(time_s, time_since_detection_s):
                    return self._signal  # no conflicting call: nothing ends the green
                self._max_timer_start_s = time_s
            if elapsed_s >= timing.min_green_s[self._phase]:
                max_out = time_s - self._max_timer_start_s >= self._max_green_s
                gapped = time_since_detection_s[self._phase] >= timing.gap_s
                gap_out = gapped and self._has_call(time_s, time_since_detection_s)
                if max_out or gap_out:
                    self._end_green(time_s, max_out)
        elif self._interval == YELLOW and elapsed_s >= timing.yellow_s:
            self._set_interval(RED, time_s)
            self._red_since_s[self._phase] = time_s
        if self._interval == RED and time_s - self._interval_start_s >= timing.all_red_s:
            others = self._others[self._phase]
            self._phase = next(
                (p for p in others if self._is_called(p, time_s, time_since_detection_s)),
                (self._phase + 1) % self.n_phases,
            )
            self._start_green(time_s, read_queue)
            if self._has_call(time_s, time_since_detection_s):
                self._max_timer_start_s = time_s
        return self._signal

    def finish(self, time_s: float) -> None:
        """Close the green that is running when the simulation ends."""
        if self._interval == GREEN:
            self._record_green(time_s, max_out=False)

    def _is_called(
        self, phase: int, time_s: float, time_since_detection_s: Sequence[float]
    ) -> bool:
        """A red phase has a call if its detector saw a vehicle since its red began."""
        return time_since_detection_s[phase] <= time_s - self._red_since_s[phase]

    def _has_call(self, time_s: float, time_since_detection_s: Sequence[float]) -> bool:
        """Whether any phase but the current one has a call."""
        return any(
            self._is_called(phase, time_s, time_since_detection_s)
            for phase in self._others[self._phase]
        )

    def _set_interval(self, interval: str, time_s: float) -> None:
        """Start an interval of the current phase; the signal is built once here."""
        self._interval, self._interval_start_s = interval, time_s
        self._signal = tuple(
            interval if phase == self._phase else RED for phase in range(self.n_phases)
        )

    def _start_green(self, time_s: float, read_queue: Callable[[int], float]) -> None:
        phase = self._phase
        self._queue_at_red_end_veh = read_queue(phase)
        self._latest_queues_veh[phase] = self._queue_at_red_end_veh
        self._max_green_s = self.policy.max_green_s(phase, self._latest_queues_veh)
        self._set_interval(GREEN, time_s)
        self._max_timer_start_s = None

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
