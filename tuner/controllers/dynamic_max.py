"""NTCIP 1202 dynamic max: actuated control whose max green follows its max-outs.

Source: NTCIP 1202 (Object Definitions for Actuated Signal Controllers),
phaseDynamicMaxLimit and phaseDynamicMaxStep. Each phase has a running max
that starts at its max green (gmax). When the phase maxes out twice in a row
the running max rises by one step, and by another at each further consecutive
max-out; when it gaps out twice in a row it falls by one step, and by another
at each further consecutive gap-out; a gap-out after a max-out (or the
reverse) leaves it. It stays between the max green and the limit: the limit
bounds it from above when it is larger than the max green (the usual setting),
from below when smaller; a step that would pass a bound stops at it. The phase
machine is the paper's (`tuner.controllers.actuated.ActuatedController`), with its min
greens, gap, yellow and all-red; only the max green in force differs from
typical actuated control.

Each phase has its own limit (limit1, limit2), as in NTCIP, because the major
and minor max greens differ several-fold (75 s and 15 s at the paper's
profile-1 optimum); one step serves both phases, since it sets how fast the
controller adapts rather than how long a street's green may be, and a sixth
parameter would cost tuning trials.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from tuner.controllers.actuated import ActuatedController, MaxGreenPolicy
from tuner.controllers.base import GreenRecord, ParameterSpec, check_green_s
from tuner.errors import InputError
from tuner.site.intersection import Timing

PARAMETERS = (
    ParameterSpec(
        "gmax1",
        "s",
        True,
        (20, 120),
        "max green of the major street: its running max starts here and stays "
        "between it and limit1",
        per_phase="max green of phase {k}: its running max starts here and stays "
        "between it and limit{k}",
    ),
    ParameterSpec(
        "gmax2",
        "s",
        True,
        (5, 60),
        "max green of the minor street: its running max starts here and stays "
        "between it and limit2",
    ),
    ParameterSpec(
        "limit1",
        "s",
        True,
        (10, 180),
        "phaseDynamicMaxLimit of the major street: the running max's other bound "
        "(its upper one when above gmax1)",
        per_phase="phaseDynamicMaxLimit of phase {k}: the running max's other "
        "bound (its upper one when above gmax{k})",
    ),
    ParameterSpec(
        "limit2",
        "s",
        True,
        (5, 90),
        "phaseDynamicMaxLimit of the minor street: the running max's other bound "
        "(its upper one when above gmax2)",
    ),
    ParameterSpec(
        "step",
        "s",
        True,
        (1, 5),
        "phaseDynamicMaxStep, both streets: the running max rises this much at "
        "each max-out from the second in a row, falls as much at each gap-out "
        "from the second in a row",
    ),
)


class DynamicMaxGreen(MaxGreenPolicy):
    """The running max of each phase, moved by consecutive max-outs and gap-outs."""

    def __init__(
        self, max_greens_s: Sequence[float], limits_s: Sequence[float], step_s: float
    ) -> None:
        self.bounds_s = [(min(g, lim), max(g, lim)) for g, lim in zip(max_greens_s, limits_s)]
        self.step_s = step_s
        self.running_max_s = list(max_greens_s)
        self._streak: list[tuple[bool, int]] = [(False, 0)] * len(max_greens_s)

    def max_green_s(self, phase: int, queues_veh: Sequence[float]) -> float:
        return self.running_max_s[phase]

    def green_ended(self, green: GreenRecord) -> None:
        phase, max_out = green.phase, green.max_out
        last_max_out, count = self._streak[phase]
        count = count + 1 if count and last_max_out == max_out else 1
        self._streak[phase] = (max_out, count)
        if count >= 2:
            low_s, high_s = self.bounds_s[phase]
            moved_s = self.running_max_s[phase] + (self.step_s if max_out else -self.step_s)
            self.running_max_s[phase] = min(high_s, max(low_s, moved_s))


def validate(params: Mapping[str, float], timing: Timing) -> None:
    """Check dynamic-max parameters against the timing (a gmax and a limit per
    phase: gmax1 ... gmaxN, limit1 ... limitN, and the step: the registry checks the
    names); an InputError names the field."""
    for phase in range(len(timing.min_green_s)):
        for name in (f"gmax{phase + 1}", f"limit{phase + 1}"):
            check_green_s(name, params[name], phase, timing)
    step_s = params["step"]
    if not step_s > 0:
        raise InputError(f"params.step: must be > 0 s, got {step_s:g}")
    for phase in range(len(timing.min_green_s)):
        limit_s = params[f"limit{phase + 1}"]
        if step_s > limit_s:
            raise InputError(
                f"params.step: {step_s:g} s is above limit{phase + 1} = {limit_s:g} s; "
                "lower the step (a few seconds is usual)"
            )


def build(params: Mapping[str, float], timing: Timing) -> ActuatedController:
    """A fresh dynamic-max controller, its parameters checked."""
    validate(params, timing)
    phases = range(1, len(timing.min_green_s) + 1)
    policy = DynamicMaxGreen(
        [params[f"gmax{k}"] for k in phases], [params[f"limit{k}"] for k in phases], params["step"]
    )
    return ActuatedController(timing, policy)
