"""The paper's two controllers: a fully actuated phase machine with NEMA
semantics and its max-green policies, fixed (typical) and queue-length (QL-B).

The actuated phase machine (paper section 2 and 3):
- a green lasts at least its min green;
- past the min green it ends on a gap-out (no detection for `gap_s`) only if
  another phase has a call; with no conflicting call it rests in green;
- the max-green timer starts when a conflicting call arrives (at green start if
  one is already waiting) and ends the green at max green (a max-out, also when
  the green gaps out on that same step);
- then yellow, then all-red, then the next phase with a call, chosen as the green
  ends (NTCIP 1202's phase next), so that a link green in both stays green between.
A call on a red phase is any detection since its red began (locking memory).

The max green in force for each green is set by a `MaxGreenPolicy` at green
start, from the queues seen at the end of each phase's red; the policy is told
how each green ended.

Which queue of another phase Eq. 2 reads is the intersection's
`timing.queue_index`. A cycle serves phase 1 (the major street) first, then
phase 2. Eq. 2 as printed takes the other phase's queue of the previous cycle,
N_j,k ("paper"); the default ("latest") takes its latest one, which for the
minor street's max green is the major queue counted earlier in the same cycle,
N_1,k+1. For the major street's max green both read the minor queue of cycle k.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from tuner.controllers.base import (
    GreenRecord,
    Observation,
    ParameterSpec,
    PerPhase,
    SignalController,
    check_green_s,
)
from tuner.errors import InputError
from tuner.site.intersection import Timing

# Typical actuated control's parameters, a fixed max green per street (`fixed_max_green`;
# the paper's optima of its two controllers, one per profile, are in the profile files).
FIXED_MAX_GREEN_PARAMETERS = (
    ParameterSpec(
        "gmax1",
        "s",
        True,
        (20, 120),
        "max green of the major street, the same every cycle",
        per_phase="max green of phase {k}, the same every cycle",
    ),
    ParameterSpec(
        "gmax2", "s", True, (5, 60), "max green of the minor street, the same every cycle"
    ),
)
# QL-B's: the weight of the queues and a lower bound per street (`queue_length_max_green`).
QUEUE_LENGTH_PARAMETERS = (
    ParameterSpec(
        "beta",
        "s/veh",
        False,
        (0.5, 8.0),
        "weight of the queues in the paper's Eq. 1 (Eq. 2 for the minor street): "
        "max green of street i = max(LB_i, min(UB, beta N_i^2 / (N_i + N_j))), "
        "N_i its queue (veh) at the end of its red, N_j the other street's at the "
        "end of its latest red",
    ),
    ParameterSpec(
        "lb1",
        "s",
        True,
        (10, 120),
        "lower bound LB_1 of the major street's max green (Eq. 1)",
        per_phase="lower bound LB_{k} of phase {k}'s max green (Eq. 1, every "
        "phase's queue in the denominator)",
    ),
    ParameterSpec(
        "lb2", "s", True, (5, 60), "lower bound LB_2 of the minor street's max green (Eq. 2)"
    ),
)


class MaxGreenPolicy(abc.ABC):
    """Sets the max green of a phase at the start of its green."""

    @abc.abstractmethod
    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        """Max green for `phase`, given an end-of-red queue of every phase.

        `queues_veh[phase]` was counted just now, at the end of this phase's red
        (N_i,k+1 in the paper); the others are those the controller's
        `timing.queue_index` picks (module docstring).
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

    Gmax_i,k+1 = max(LB_i, min(UB, beta * N_i,k+1^2 / (N_i,k+1 + sum_j N_j))), N_j
    the other phases' queues as the controller picks them: N_j,k as printed, or
    the latest count (`timing.queue_index`). A third or fourth phase only adds its
    queue to the denominator, as the paper says of more than two phases (section 2,
    after Eqs. 1-2); a phase of several lanes counts its longest lane's queue
    (`Observation.queue_veh`). With no queue at all the fraction is taken as 0, so
    the max green is LB_i.
    """

    beta: float
    lower_bounds_s: tuple[float, ...]
    upper_bound_s: float

    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        total_veh = sum(queues_veh)
        own_veh = queues_veh[phase]
        demand_s = self.beta * own_veh**2 / total_veh if total_veh > 0 else 0.0
        return max(self.lower_bounds_s[phase], min(self.upper_bound_s, demand_s))


def fixed_max_green(params: Mapping[str, float], timing: Timing) -> FixedMaxGreen:
    """Typical actuated control's policy from its parameters, one max green per phase
    (gmax1, gmax2, ...: the registry checks the names), each checked against the
    phase's min green and UB."""
    names = _per_phase("gmax", timing)
    _check_greens_s(names, params, timing)
    return FixedMaxGreen(tuple(params[name] for name in names))


def queue_length_max_green(params: Mapping[str, float], timing: Timing) -> QueueLengthMaxGreen:
    """QL-B's policy from its parameters: beta > 0 and one lower bound per phase (lb1,
    lb2, ...: the registry checks the names), each checked against the phase's min
    green and UB."""
    names = _per_phase("lb", timing)
    if params["beta"] <= 0:
        raise InputError(f"params.beta: must be > 0, got {params['beta']}")
    _check_greens_s(names, params, timing)
    bounds = tuple(params[name] for name in names)
    return QueueLengthMaxGreen(params["beta"], bounds, timing.max_green_upper_bound_s)


def _per_phase(stem: str, timing: Timing) -> tuple[str, ...]:
    return tuple(f"{stem}{k}" for k in range(1, len(timing.min_green_s) + 1))


def _check_greens_s(names: Sequence[str], params: Mapping[str, float], timing: Timing) -> None:
    for phase, name in enumerate(names):
        check_green_s(name, params[name], phase, timing)


class ActuatedController(SignalController):
    """The actuated phase machine (module docstring) with a max-green policy."""

    def __init__(self, timing: Timing, policy: MaxGreenPolicy, start_s: float = 0.0) -> None:
        self.policy = policy
        self._latest_queues_veh = [0.0] * len(timing.min_green_s)
        self._previous_queues_veh = [0.0] * len(timing.min_green_s)  # each one before the latest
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

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        """Before a conflicting call the green rests until a vehicle can reach another
        phase's stop bar (the max timer starts at the call); after it, nothing happens
        before the min green ends, the max green runs out or the gap clock, which
        grows at most as fast as time, reaches the gap."""
        if self._max_timer_start_s is None:
            others = self._others[self._phase]
            return time_s + min(observation.earliest_detection_s(p) for p in others)
        gap_out_s = time_s + self.timing.gap_s - observation.time_since_detection_s[self._phase]
        max_out_s = self._max_timer_start_s + self._max_green_s
        min_end_s = self._interval_start_s + self.timing.min_green_s[self._phase]
        return max(min_end_s, min(max_out_s, gap_out_s))

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        """The next phase in turn with a call, else the next in turn."""
        gaps_s = observation.time_since_detection_s
        others = self._others[self._phase]
        return next((p for p in others if self._is_called(p, time_s, gaps_s)), others[0])

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        phase = self._phase
        self._previous_queues_veh[phase] = self._latest_queues_veh[phase]
        self._latest_queues_veh[phase] = self._queue_at_red_end_veh
        self._max_green_s = self.policy.max_green_s(phase, self._eq2_queues_veh(phase))
        self._max_timer_start_s = None
        if observation is not None and self._has_call(time_s, observation.time_since_detection_s):
            self._max_timer_start_s = time_s

    def _eq2_queues_veh(self, phase: int) -> list[float]:
        """The queues Eq. 2 reads for `phase`'s max green: its own just counted, and
        each other phase's latest ("latest"), or ("paper") that of the previous cycle:
        the count before the latest for a phase already served in this cycle."""
        if self.timing.queue_index == "latest":
            return self._latest_queues_veh
        return [
            self._previous_queues_veh[j] if j < phase else self._latest_queues_veh[j]
            for j in range(self.n_phases)
        ]

    def _end_green(self, time_s: float, max_out: bool) -> None:
        super()._end_green(time_s, max_out)
        self.policy.green_ended(self.greens[-1])

    def _is_called(self, phase: int, time_s: float, gaps_s: PerPhase) -> bool:
        """A red phase has a call if its detector saw a vehicle since its red began."""
        return gaps_s[phase] <= time_s - self._red_since_s[phase]

    def _has_call(self, time_s: float, gaps_s: PerPhase) -> bool:
        """Whether any phase but the current one has a call."""
        return any(self._is_called(phase, time_s, gaps_s) for phase in self._others[self._phase])
