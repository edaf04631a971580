"""Self-organizing traffic lights, Gershenson's sotl-platoon.

Source: Gershenson, "Self-organizing traffic lights", Complex Systems 16
(2005); Cools, Gershenson and D'Hooghe, "Self-organizing traffic lights: a
realistic simulation" (2008); LibSignal's SOTL baseline. While a phase is
green, a counter kappa integrates the vehicles approaching the red phases
(on their approach lanes within `KAPPA_RANGE_M` of the stop line, moving or
waiting; on N phases, on every incoming lane the green does not serve, so a
lane two phases share counts only while neither is green), in vehicle-seconds.
Past the min green the light switches when
kappa > theta, unless a platoon is crossing: 0 < n <= mu vehicles approach
the green within omega metres (more than mu is no platoon to keep whole; none
leaves nothing to break). Kappa restarts from 0 at each switch, i.e. it counts
from the start of each green; phases are served in turn.

Sotl-platoon has no max green; as a safeguard a green ends at the timing's
upper bound UB (`max_green_upper_bound_s`, 300 s) from green start if any
vehicle has approached a red phase meanwhile (kappa > 0), and only such a
green is a max-out.
"""

from __future__ import annotations

from collections.abc import Mapping

from tuner.controllers.base import Observation, ParameterSpec, SignalController
from tuner.errors import InputError
from tuner.site.intersection import Timing

# How far from the stop line kappa counts (m): about 14 s of travel at the
# 50 km/h speed limit, a radar's or camera's detection zone, and longer than
# the minor street's red queue at the paper's volumes (about 20 vehicles).
KAPPA_RANGE_M = 200.0
PARAMETERS = (
    ParameterSpec(
        "theta",
        "veh*s",
        False,
        (10.0, 600.0),
        "past the min green the light switches when kappa, the vehicle-seconds of "
        f"the vehicles approaching the red within {KAPPA_RANGE_M:g} m of its stop "
        "line since the green began, passes theta",
    ),
    ParameterSpec(
        "omega",
        "m",
        True,
        (0, 150),
        "platoon range: only vehicles within omega of the green's stop line can hold the green",
    ),
    ParameterSpec(
        "mu",
        "veh",
        True,
        (0, 10),
        "largest platoon that holds the green: 0 < n <= mu vehicles within omega "
        "keep it from switching",
    ),
)


class SotlController(SignalController):
    """Switches when the vehicle-seconds waited on red pass theta, keeping platoons whole."""

    def __init__(self, timing: Timing, theta: float, omega_m: float, mu_veh: float) -> None:
        self.theta = theta
        self.omega_m = omega_m
        self.mu_veh = mu_veh
        self.kappa = 0.0
        self._counted_to_s = 0.0
        super().__init__(timing)

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        self.kappa = 0.0
        self._counted_to_s = time_s
        self._max_green_s = self.timing.max_green_upper_bound_s

    def _time_green(self, time_s: float, observation: Observation) -> None:
        approaching_red = observation.approaching_red_veh(self._phase, KAPPA_RANGE_M)
        self.kappa += approaching_red * (time_s - self._counted_to_s)
        self._counted_to_s = time_s
        elapsed_s = time_s - self._interval_start_s
        if elapsed_s >= self._max_green_s and self.kappa > 0:
            self._end_green(time_s, max_out=True)
        elif elapsed_s >= self.timing.min_green_s[self._phase] and self.kappa > self.theta:
            platoon_veh = observation.approaching_veh(self._phase, self.omega_m)
            if not 0 < platoon_veh <= self.mu_veh:
                self._end_green(time_s, max_out=False)


def validate(params: Mapping[str, float], timing: Timing) -> None:
    """Check SOTL parameters (their names the registry checks); an InputError names the
    field."""
    for name, unit in (("theta", "veh*s"), ("omega", "m"), ("mu", "veh")):
        if not params[name] >= 0:
            raise InputError(f"params.{name}: must be >= 0 {unit}, got {params[name]:g}")
    if not float(params["mu"]).is_integer():
        raise InputError(f"params.mu: a number of vehicles, must be whole, got {params['mu']:g}")


def build(params: Mapping[str, float], timing: Timing) -> SotlController:
    """A fresh SOTL controller, its parameters checked."""
    validate(params, timing)
    return SotlController(timing, params["theta"], params["omega"], params["mu"])
