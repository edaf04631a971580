"""A controller's parameters on a site of several lights: one set per light, one set
shared by every light, or a mix of the two (ties by name).

On a site of one light the parameters are the controller's own (gmax1, beta). On a
site of several, each light's are named `<light id>.<name>` ("gneJ207.gmax1") with
`share = "light"`; with `share = "network"` every light reads one set (but for a
parameter of each light's own, `ParameterSpec.per_light`: an offset): a parameter
that is one number per controller (beta, theta) by its own name, and a per-phase one
(gmax1 ... gmaxN, whose phases differ from light to light) as one multiple of each
phase's green in the light's own program, `<stem>_scale` ("gmax_scale": each light's
gmax_k is gmax_scale times its program's green of phase k, within the phase's min
green and UB). A light reads `<light id>.<name>` where given, else `<name>`, else its
scaled program green (`light_params`), so a study ties whichever lights it names.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Final, Literal

from tuner.controllers.base import ParameterSpec, phase_parameters
from tuner.errors import InputError
from tuner.site.intersection import Light

Share = Literal["light", "network"]
SHARES: Final[tuple[Share, ...]] = ("light", "network")
SCALE_SUFFIX = "_scale"
# The search range of a scale: from half to twice the program's greens.
SCALE_RANGE: Final = (0.5, 2.0)


def site_parameters(
    specs: Sequence[ParameterSpec], lights: Sequence[Light], share: Share
) -> tuple[ParameterSpec, ...]:
    """The parameters a study searches on `lights` (module docstring)."""
    if len(lights) == 1:
        return phase_parameters(specs, lights[0].timing)
    if share == "light":
        return tuple(
            replace(p, name=f"{light.tls_id}.{p.name}", meaning=f"{light.tls_id}: {p.meaning}")
            for light in lights
            for p in phase_parameters(specs, light.timing)
        )
    stems = _per_phase_stems(specs)
    own = [
        replace(p, name=f"{light.tls_id}.{p.name}", meaning=f"{light.tls_id}: {p.meaning}")
        for light in lights
        for p in specs
        if p.per_light
    ]
    shared = [
        ParameterSpec(
            f"{spec.name[:-1]}{SCALE_SUFFIX}",
            "x program green",
            False,
            SCALE_RANGE,
            f"each light's {spec.name[:-1]}k, as a multiple of its program's green of phase k",
        )
        if spec.per_phase
        else spec
        for spec in specs
        if not spec.per_light and (spec.per_phase or spec.name[:-1] not in stems)
    ]
    return (*shared, *own)


def light_params(
    params: Mapping[str, float], specs: Sequence[ParameterSpec], light: Light
) -> dict[str, float]:
    """The values of one light's own parameters (`phase_parameters` names) read from a
    site's `params` (module docstring); InputError naming the first one not given."""
    stems = _per_phase_stems(specs)
    own: dict[str, float] = {}
    for spec in phase_parameters(specs, light.timing):
        for name in (f"{light.tls_id}.{spec.name}", spec.name):
            if name in params:
                own[spec.name] = params[name]
                break
        else:
            stem = spec.name.rstrip("0123456789")
            scale = params.get(f"{stem}{SCALE_SUFFIX}") if stem in stems else None
            if scale is None:
                scaled = f", or {stem}{SCALE_SUFFIX}" if stem in stems else ""
                raise InputError(
                    f"params: no value for {light.tls_id}.{spec.name}; give it, or "
                    f"{spec.name} for every light{scaled}"
                )
            phase = int(spec.name[len(stem) :]) - 1
            own[spec.name] = _scaled_green_s(scale, spec, light, phase)
    return own


def check_used(
    params: Mapping[str, float], specs: Sequence[ParameterSpec], lights: Sequence[Light]
) -> None:
    """Every name in `params` is read by some light; InputError naming one that is not."""
    stems = _per_phase_stems(specs)
    readable = {f"{stem}{SCALE_SUFFIX}" for stem in stems}
    for light in lights:
        for spec in phase_parameters(specs, light.timing):
            readable |= {spec.name, f"{light.tls_id}.{spec.name}"}
    unknown = sorted(set(params) - readable)
    if unknown:
        names = sorted(readable)
        raise InputError(
            f"params: {unknown[0]} is read by no light; the names are {', '.join(names[:12])}"
            + (" ..." if len(names) > 12 else "")
        )


def _per_phase_stems(specs: Sequence[ParameterSpec]) -> set[str]:
    return {spec.name[:-1] for spec in specs if spec.per_phase}


def _scaled_green_s(scale: float, spec: ParameterSpec, light: Light, phase: int) -> float:
    """`scale` times the light's program green of `phase`, within the phase's min green
    and UB (whole seconds for a whole-second parameter)."""
    if not light.program_green_s:
        raise InputError(
            f"params: light {light.tls_id!r} has no program greens to scale; give "
            f"{light.tls_id}.{spec.name}"
        )
    low_s = light.timing.min_green_s[phase]
    high_s = light.timing.max_green_upper_bound_s
    value = min(max(scale * light.program_green_s[phase], low_s), high_s)
    return (
        float(min(max(round(value), math.ceil(low_s)), math.floor(high_s)))
        if spec.integer
        else value
    )
