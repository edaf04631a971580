"""Max-pressure control at an isolated intersection.

Source: Varaiya, "Max pressure control of a network of signalized
intersections", Transportation Research Part C 36 (2013); the max-pressure
baselines of RESCO (Ault and Sharon, NeurIPS 2021) and LibSignal (Mei et al.
2022). A phase's pressure is the queue upstream of its movements less the
queue downstream; with free exits, as here, it is the phase's queue
(`Observation.queue_veh`: vehicles at or below 10 km/h on the approach plus
those waiting to enter it; on a phase of several lanes, its longest lane's). A
green lasts its min green; then, at the end of the min green and every
`interval_s` after it, the controller compares the queues and switches to the
phase with the largest one, but only when that queue exceeds the current
phase's by more than `margin_veh` (ties go to the next phase in turn). A switch
goes through yellow and all-red to the phase
chosen; with no queue anywhere the green rests. A phase whose lanes are all
another's (a protected left on a lane the through phase also lets go) never has
the longer queue, so its vehicles go in that other phase (a permitted left).

The rule has no max green; as a safeguard a green ends at the timing's upper
bound UB (`max_green_upper_bound_s`, 300 s) from green start if another phase
has a queue (else it rests on), and only such a green is a max-out.
"""

from __future__ import annotations

from collections.abc import Mapping

from tuner.controllers.base import Observation, ParameterSpec, SignalController
from tuner.errors import InputError
from tuner.site.intersection import Timing

PARAMETERS = (
    ParameterSpec(
        "interval_s",
        "s",
        True,
        (1, 20),
        "time between queue comparisons, from the end of the min green on",
    ),
    ParameterSpec(
        "margin_veh",
        "veh",
        True,
        (0, 10),
        "switch to the longest queue only when it exceeds the green street's by more than this",
    ),
)


class MaxPressureController(SignalController):
    """Serves the longest queue, decided every `interval_s` past the min green."""

    def __init__(self, timing: Timing, interval_s: float, margin_veh: float) -> None:
        self.interval_s = interval_s
        self.margin_veh = margin_veh
        self._decisions = 0  # decisions taken in the current green
        self._chosen = 0
        super().__init__(timing)

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        self._decisions = 0
        self._max_green_s = self.timing.max_green_upper_bound_s

    def _time_green(self, time_s: float, observation: Observation) -> None:
        elapsed_s = time_s - self._interval_start_s
        if elapsed_s >= self._max_green_s:
            self._chosen, queue_veh = self._longest_other(observation)
            if queue_veh > 0:
                self._end_green(time_s, max_out=True)
            return
        if elapsed_s < self._next_comparison_s():
            return
        self._decisions += 1
        phase, queue_veh = self._longest_other(observation)
        if queue_veh > observation.queue_veh(self._phase) + self.margin_veh:
            self._chosen = phase
            self._end_green(time_s, max_out=False)

    def _next_comparison_s(self) -> float:
        """When, from green start, the queues are next compared: at the end of the min
        green and every `interval_s` after it."""
        return self.timing.min_green_s[self._phase] + self._decisions * self.interval_s

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        """The next comparison of queues, or the upper bound; past it, every step."""
        if time_s - self._interval_start_s >= self._max_green_s:
            return time_s
        return self._interval_start_s + min(self._next_comparison_s(), self._max_green_s)

    def _next_phase(self, time_s: float, observation: Observation) -> int:
        return self._chosen

    def _longest_other(self, observation: Observation) -> tuple[int, float]:
        """The other phase with the longest queue (the first in turn on a tie), and its queue."""
        queues = [
            (observation.queue_veh(p), -k, p) for k, p in enumerate(self._others[self._phase])
        ]
        queue_veh, _, phase = max(queues)
        return phase, queue_veh


def validate(params: Mapping[str, float], timing: Timing, step_length_s: float) -> None:
    """Check max-pressure parameters (their names the registry checks); an InputError
    names the field."""
    interval_s = params["interval_s"]
    floor_s = max(1.0, step_length_s)
    if not interval_s >= floor_s:
        raise InputError(
            f"params.interval_s: {interval_s:g} s is below {floor_s:g} s (1 s and the "
            f"simulation step of {step_length_s:g} s); raise it"
        )
    if not params["margin_veh"] >= 0:
        raise InputError(f"params.margin_veh: must be >= 0 veh, got {params['margin_veh']:g}")


def build(
    params: Mapping[str, float], timing: Timing, *, step_length_s: float
) -> MaxPressureController:
    """A fresh max-pressure controller, its parameters checked against the step length."""
    validate(params, timing, step_length_s)
    return MaxPressureController(timing, params["interval_s"], params["margin_veh"])
