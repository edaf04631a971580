"""Pretimed control: a tuned fixed plan (`fixed`) and Webster's plan (`webster`).

Both serve the phases in turn, each green lasting its planned time whatever
the traffic, then yellow and all-red; no green is a max-out.

`fixed` tunes the two greens, green1_s and green2_s (the cycle is their sum
plus the lost time). Greens rather than a cycle and a split, because then the
only constraints are each green's own bounds (its min green and UB), so a
tuner's box holds no invalid plan; a cycle and a split would couple them.

`webster` is computed, not tuned (Webster, "Traffic signal settings", Road
Research Technical Paper 39, 1958): for each demand interval of the profile,
y_i = q_i / s, Y = sum y_i, the cycle C0 = (1.5 L + 5) / (1 - Y) and the greens
g_i = (y_i / Y)(C0 - L), with q_i the phase's demand (veh/h), s the
intersection's measured saturation flow (veh/h, one lane per approach) and L
the lost time per cycle. Each phase loses its yellow plus all-red: the start-up
loss is taken as equal to the part of the yellow that vehicles still use (HCM's
2 s each), so effective and displayed greens are equal and L = 2 x (2 + 1) =
6 s here. A green below its min green is raised to it (the cycle grows by as
much); with no demand at all both greens are their min greens. An interval's
plan starts with the first cycle that starts in it (cycles start with phase 0's
green), so plans change only at cycle boundaries.

On a SUMO-network site (any number of phases, several lanes each) q_i is the
phase's critical lane volume and s a lane's saturation flow: each movement's demand
on each incoming lane per interval comes from the route files (`LaneDemand`), is
served in the phases that protect it (else in those that permit it), and a phase's
q_i is the largest over its lanes of what it serves there (`critical_volumes_veh_h`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from tuner.controllers.base import (
    Observation,
    ParameterSpec,
    SignalController,
    check_green_s,
)
from tuner.errors import InputError
from tuner.site.intersection import Timing
from tuner.vocabulary import STREETS

if TYPE_CHECKING:
    from tuner.site.demand import Demand

# A fixed plan's two greens (`build_fixed`); Webster's plan takes no parameters.
FIXED_PARAMETERS = (
    ParameterSpec("green1_s", "s", True, (10, 120), "green of the major street, every cycle"),
    ParameterSpec("green2_s", "s", True, (5, 60), "green of the minor street, every cycle"),
)


class FixedTimeController(SignalController):
    """Each green lasts its planned time; the plan is chosen at each cycle start
    from `plans_s` (one tuple of greens per interval of `interval_s`)."""

    def __init__(
        self, timing: Timing, plans_s: Sequence[Sequence[float]], interval_s: float = math.inf
    ) -> None:
        self.plans_s = [tuple(plan) for plan in plans_s]
        self.interval_s = interval_s
        self._plan_s = self.plans_s[0]
        super().__init__(timing)

    def _green_started(self, time_s: float, observation: Observation | None) -> None:
        if self._phase == 0:
            k = min(int(time_s // self.interval_s), len(self.plans_s) - 1)
            self._plan_s = self.plans_s[k]
        self._max_green_s = self._plan_s[self._phase]

    def _time_green(self, time_s: float, observation: Observation) -> None:
        if time_s - self._interval_start_s >= self._max_green_s:
            self._end_green(time_s, max_out=False)

    def _green_decision_s(self, time_s: float, observation: Observation) -> float:
        return self._interval_start_s + self._max_green_s


def lost_time_s(timing: Timing) -> float:
    """L: each phase's yellow plus all-red (module docstring)."""
    return len(timing.min_green_s) * (timing.yellow_s + timing.all_red_s)


def webster_greens_s(
    volumes_veh_h: Sequence[float], saturation_flow_veh_h: float, timing: Timing, where: str
) -> tuple[float, ...]:
    """Webster's greens for one interval's demand, raised to the min greens;
    Y >= 1 is an InputError naming `where`."""
    ratios = [q / saturation_flow_veh_h for q in volumes_veh_h]
    total = sum(ratios)
    if total >= 1:
        raise InputError(
            f"webster: {where} has Y = sum q/s = {total:.3f} >= 1 at a saturation flow of "
            f"{saturation_flow_veh_h:g} veh/h: oversaturated, Webster's cycle is undefined; "
            "lower the demand"
        )
    if total == 0:
        return tuple(timing.min_green_s)
    lost_s = lost_time_s(timing)
    cycle_s = (1.5 * lost_s + 5.0) / (1.0 - total)
    return tuple(
        max(min_s, y / total * (cycle_s - lost_s)) for y, min_s in zip(ratios, timing.min_green_s)
    )


@dataclass(frozen=True)
class LaneDemand:
    """A SUMO-network site's demand for Webster: per interval of `interval_s`, each
    movement's volume on each incoming lane, (lane, movement) -> veh/h; and per green
    phase the (lane, movement)s it serves protected and those it serves permitted."""

    veh_h: tuple[Mapping[tuple[str, str], float], ...]
    protected: tuple[frozenset[tuple[str, str]], ...]
    permitted: tuple[frozenset[tuple[str, str]], ...]
    interval_s: float


def critical_volumes_veh_h(
    veh_h: Mapping[tuple[str, str], float],
    protected: Sequence[frozenset],
    permitted: Sequence[frozenset],
) -> tuple[float, ...]:
    """Each phase's critical lane volume (veh/h): the largest, over its lanes, of what it
    must serve there. A lane's movement is served by the phases that give it right of
    way, its volume shared equally among them; one no phase protects, by those that let
    it go permitted (a left with a protected phase needs its green there: a permitted
    left finds few gaps in busy oncoming traffic)."""
    load = [dict[str, float]() for _ in protected]
    for key, volume in veh_h.items():
        phases = [i for i, served in enumerate(protected) if key in served] or [
            i for i, served in enumerate(permitted) if key in served
        ]
        for i in phases:
            load[i][key[0]] = load[i].get(key[0], 0.0) + volume / len(phases)
    return tuple(max(lanes.values(), default=0.0) for lanes in load)


def site_webster_plans_s(
    demand: LaneDemand, saturation_flow_veh_h: float, timing: Timing
) -> list[tuple[float, ...]]:
    """Webster's greens for each interval of a SUMO-network site's `demand`, at a
    lane's saturation flow."""
    if not saturation_flow_veh_h > 0:
        raise InputError(f"saturation_flow_veh_h: must be > 0, got {saturation_flow_veh_h:g}")
    plans = []
    for k, veh_h in enumerate(demand.veh_h):
        begin_s = k * demand.interval_s
        where = f"demand interval {k} ({begin_s:g}-{begin_s + demand.interval_s:g} s)"
        volumes = critical_volumes_veh_h(veh_h, demand.protected, demand.permitted)
        plans.append(webster_greens_s(volumes, saturation_flow_veh_h, timing, where))
    return plans


def build_site_webster(
    params: Mapping[str, float],
    timing: Timing,
    *,
    demand: LaneDemand,
    saturation_flow_veh_h: float,
) -> FixedTimeController:
    """A fresh Webster controller for a SUMO-network site's lane demand, checked."""
    plans = site_webster_plans_s(demand, saturation_flow_veh_h, timing)
    return FixedTimeController(timing, plans, demand.interval_s)


def validate_fixed(params: Mapping[str, float], timing: Timing) -> None:
    """Check a fixed plan's greens against the min greens and UB."""
    for phase, spec in enumerate(FIXED_PARAMETERS):
        check_green_s(spec.name, params[spec.name], phase, timing)


def build_fixed(params: Mapping[str, float], timing: Timing) -> FixedTimeController:
    """A fresh fixed-time controller, its parameters checked."""
    validate_fixed(params, timing)
    return FixedTimeController(timing, [(params["green1_s"], params["green2_s"])])


def webster_plans_s(
    demand: Demand, saturation_flow_veh_h: float, timing: Timing
) -> list[tuple[float, ...]]:
    """Webster's greens for each interval of `demand`'s profile, at its scales."""
    if not saturation_flow_veh_h > 0:
        raise InputError(f"saturation_flow_veh_h: must be > 0, got {saturation_flow_veh_h:g}")
    profile = demand.profile
    plans = []
    for k in range(len(profile.major_veh_h)):
        volumes = [profile.volumes_veh_h(s)[k] * demand.scale(s) for s in STREETS]
        begin_s = k * profile.interval_s
        where = f"demand interval {k} ({begin_s:g}-{begin_s + profile.interval_s:g} s)"
        plans.append(webster_greens_s(volumes, saturation_flow_veh_h, timing, where))
    return plans


def build_webster(
    params: Mapping[str, float], timing: Timing, *, demand: Demand, saturation_flow_veh_h: float
) -> FixedTimeController:
    """A fresh Webster controller for `demand` at the measured saturation flow, checked
    as its plans are computed (a positive saturation flow, Y < 1 in every interval);
    Webster takes no parameters (the registry checks none is given)."""
    plans = webster_plans_s(demand, saturation_flow_veh_h, timing)
    return FixedTimeController(timing, plans, demand.profile.interval_s)
