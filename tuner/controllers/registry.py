"""Every signal controller tuner runs, in one table.

Each entry declares the controller's name (as experiment files and the results
spell it), its labels in tables and figures, its parameters (unit, whole or real,
default search range: `controller.ParameterSpec`), its rule and source in one line,
and how it is built for a run. Experiment files, tuning spaces, the robustness
stage, statistics and the report read this table; adding a controller is one
module, one entry here and its tests. No other module of tuner spells a
controller's name: code that needs one of the roles below reads it from here.

Typical actuated control is the baseline: every other controller is compared
with it, paired by seed (the paper compares QL-B, its challenger, with it the same
way).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

from tuner.config import Table
from tuner.controllers import (
    actuated,
    coordinated,
    dynamic_max,
    fixed_time,
    lights,
    max_pressure,
    sotl,
    sumo_programs,
)
from tuner.controllers.actuated import ActuatedController, MaxGreenPolicy
from tuner.controllers.base import ParameterSpec, SignalController, check_names, phase_parameters
from tuner.controllers.sumo_programs import NetworkProgram, ProgramType, SumoProgram
from tuner.errors import InputError
from tuner.site import profile as site_profile
from tuner.site.demand import Demand
from tuner.site.intersection import Light, Timing
from tuner.site.profile import Profile
from tuner.site.site import Site

BASELINE = "typical"  # every other controller is compared with it
CHALLENGER = "ql"  # the paper's QL-B, which the paper compares with the baseline
PAPER_CONTROLLERS = (BASELINE, CHALLENGER)  # the paper's two, in its tables and figures


@dataclass(frozen=True)
class Context:
    """What building a controller may need besides its parameters: the
    intersection, and for a computed plan (Webster) the demand it is designed on (the
    profile; on a SUMO-network site each lane's, from its route files) and the
    stop-line saturation flow (`tuner.simulation.saturation.controller_context`
    fills them in)."""

    intersection: Site
    demand: Demand | None = None
    saturation_flow_veh_h: float | None = None
    lane_demand: fixed_time.LaneDemand | None = None
    light: Light | None = None  # the light being built for

    @property
    def timing(self) -> Timing:
        """The timing of the light being built for."""
        return (self.light or self.intersection.one_light("this context")).timing

    def lights(self) -> tuple[Context, ...]:
        """A context per light the site controls, in the site's order."""
        return tuple(replace(self, light=light) for light in self.intersection.lights)


Built = SignalController | SumoProgram | NetworkProgram  # the programs SUMO runs itself


@dataclass(frozen=True)
class Controller:
    """One controller: how it is named, tuned and built."""

    name: str
    label: str  # in tables ("QL-B")
    parameters: tuple[ParameterSpec, ...]
    rule: str
    builder: Callable[[Mapping[str, float], Context], Built]  # from parameters named right
    tuned: bool = True  # False: computed from the demand (Webster)
    reads_saturation_flow: bool = False  # built from Context.saturation_flow_veh_h
    reads_queues: bool = False  # its decisions use the queue source (CV estimates apply)
    network_program: bool = False  # on a SUMO-network site: the network's own, untuned
    sumo_program: ProgramType | None = None  # one of SUMO's own programs, of this type
    # Its search box fitted to a site's lights (a cycle that holds every light's greens).
    fit_ranges: (
        Callable[[tuple[ParameterSpec, ...], tuple[Light, ...]], tuple[ParameterSpec, ...]] | None
    ) = None
    # The report's other names for it; each is its label unless given.
    short_label: str = ""  # in narrow columns ("Typ")
    long_label: str = ""  # on the timing sheet, with what it does
    figure_label: str = ""  # in figures' legends and titles

    def __post_init__(self) -> None:
        for name in ("short_label", "long_label", "figure_label"):
            if not getattr(self, name):
                object.__setattr__(self, name, self.label)

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    def parameters_for(
        self, site: Site, share: lights.Share = "light"
    ) -> tuple[ParameterSpec, ...]:
        """Its parameters on `site`: the paper's two streets as declared; on a
        SUMO-network site, one per green phase where they are per phase
        (`controllers.base.phase_parameters`), per light or shared as `share` says
        (`tuner.controllers.lights`), none for the network's own program."""
        if site.paper_template:
            return self.parameters
        if self.network_program:
            return ()
        specs = lights.site_parameters(self.parameters, site.lights, share)
        return specs if self.fit_ranges is None else self.fit_ranges(specs, site.lights)

    def tuned_on(self, site: Site) -> bool:
        """Whether a study tunes it on `site` (not Webster; not a network's own program)."""
        return self.tuned and (site.paper_template or not self.network_program)

    def build(self, params: Mapping[str, float], context: Context) -> Built:
        """A fresh controller for one run on the context's light: `params` must be
        exactly its parameters there, their values checked by its builder."""
        if context.intersection.paper_template:
            expected = self.parameters
        else:
            expected = (
                () if self.network_program else phase_parameters(self.parameters, context.timing)
            )
        check_names(self.name, params, [p.name for p in expected])
        return self.builder(params, context)

    def build_lights(self, params: Mapping[str, float], context: Context) -> tuple[Built, ...]:
        """A fresh controller for each light of the context's site, in the site's
        order: on a site of several lights each reads its own values from `params`
        (`tuner.controllers.lights.light_params`)."""
        per_light = context.lights()
        if len(per_light) == 1:
            return (self.build(params, per_light[0]),)
        if self.network_program:  # on a site of several lights: each light's own program
            check_names(self.name, params, [])
            return tuple(self.build(params, c) for c in per_light)
        site_lights = [c.light for c in per_light if c.light is not None]
        lights.check_used(params, self.parameters, site_lights)
        return tuple(
            self.build(lights.light_params(params, self.parameters, light), c)
            for light, c in zip(site_lights, per_light, strict=True)
        )

    def validate(self, params: Mapping[str, float], context: Context) -> None:
        """Raise InputError (naming the field) unless `params` build a controller
        on every light."""
        self.build_lights(params, context)


def _actuated(
    policy: Callable[[Mapping[str, float], Timing], MaxGreenPolicy],
) -> Callable[[Mapping[str, float], Context], Built]:
    def build(params: Mapping[str, float], context: Context) -> Built:
        return ActuatedController(context.timing, policy(params, context.timing))

    return build


def _webster(params: Mapping[str, float], context: Context) -> Built:
    timing = context.timing
    if context.intersection.own_demand:
        if context.lane_demand is None:
            raise InputError("webster: needs the site's demand per lane")
        return fixed_time.build_site_webster(
            params,
            timing,
            demand=context.lane_demand,
            saturation_flow_veh_h=_saturation_flow_veh_h(context),
        )
    if context.demand is None:
        raise InputError("webster: needs the demand profile its plan is computed from")
    design = Demand(context.demand.profile)  # the profile's own volumes, as designed
    return fixed_time.build_webster(
        params, timing, demand=design, saturation_flow_veh_h=_saturation_flow_veh_h(context)
    )


def _saturation_flow_veh_h(context: Context) -> float:
    if context.saturation_flow_veh_h is None:
        raise InputError("webster: needs the intersection's saturation flow")
    return context.saturation_flow_veh_h


def _fixed(params: Mapping[str, float], context: Context) -> Built:
    """A tuned pair of greens; on a SUMO-network site, the network's own program (its
    durations the network's: no parameters)."""
    if not context.intersection.paper_template:
        return NetworkProgram()
    return fixed_time.build_fixed(params, context.timing)


def _coordinated(
    name: str,
    label: str,
    parameters: tuple[ParameterSpec, ...],
    rule: str,
    long_label: str,
    *,
    actuated: bool,
) -> Controller:
    """Coordinated control, fixed time or actuated inside the pattern, on a light's own
    program greens (the paper's site has none: its min greens split the cycle)."""

    def build(params: Mapping[str, float], context: Context) -> Built:
        return coordinated.build(
            params,
            context.timing,
            None if context.intersection.paper_template else context.light,
            step_length_s=context.intersection.step_length_s,
            actuated=actuated,
        )

    return Controller(
        name,
        label,
        parameters,
        rule,
        build,
        fit_ranges=coordinated.fit_ranges,
        long_label=long_label,
    )


def _sumo_program(name: str, label: str, program: ProgramType, rule: str) -> Controller:
    """One of SUMO's own programs, loaded under the controller's name."""

    def build(params: Mapping[str, float], context: Context) -> Built:
        return sumo_programs.make_program(program, params, context.timing, name)

    return Controller(name, label, program.parameters, rule, build, sumo_program=program)


_CONTROLLERS = (
    Controller(
        BASELINE,
        "Typical",
        actuated.FIXED_MAX_GREEN_PARAMETERS,
        "fully actuated, fixed max greens gmax1 and gmax2 (the paper's baseline)",
        _actuated(actuated.fixed_max_green),
        short_label="Typ",
        long_label="Typical actuated (fixed max greens)",
        figure_label="Typical actuated",
    ),
    Controller(
        CHALLENGER,
        "QL-B",
        actuated.QUEUE_LENGTH_PARAMETERS,
        "max green beta * N_i^2 / sum_j N_j from the end-of-red queues, within [LB_i, UB] "
        "(the paper's Eqs. 1-2)",
        _actuated(actuated.queue_length_max_green),
        reads_queues=True,
        long_label="QL-B (max greens from the queues at the end of red)",
        figure_label="QL-based",
    ),
    Controller(
        "dynamic-max",
        "Dynamic max",
        dynamic_max.PARAMETERS,
        "NTCIP 1202 dynamic max: consecutive max-outs raise the max green a step, "
        "consecutive gap-outs lower it, between gmax and the limit",
        lambda params, context: dynamic_max.build(params, context.timing),
    ),
    Controller(
        "max-pressure",
        "Max pressure",
        max_pressure.PARAMETERS,
        "serve the longest queue at each decision interval after the min green (Varaiya 2013)",
        lambda params, context: max_pressure.build(
            params,
            context.timing,
            step_length_s=context.intersection.step_length_s,
        ),
        reads_queues=True,
    ),
    Controller(
        "sotl",
        "SOTL",
        sotl.PARAMETERS,
        "self-organizing lights: switch when the vehicle-seconds waiting on red pass "
        "theta, unless a small platoon is about to cross (Gershenson 2005)",
        lambda params, context: sotl.build(params, context.timing),
    ),
    Controller(
        "webster",
        "Webster",
        (),
        "fixed time, Webster's cycle and greens for each 15-minute interval of the profile, "
        "or of a SUMO-network site's route files (Webster 1958)",
        _webster,
        tuned=False,
        reads_saturation_flow=True,
    ),
    Controller(
        "fixed",
        "Fixed time",
        fixed_time.FIXED_PARAMETERS,
        "fixed time, one tuned pair of greens (a SUMO-network site: its own program)",
        _fixed,
        network_program=True,
    ),
    _coordinated(
        "coordinated",
        "Coordinated",
        coordinated.PARAMETERS,
        "fixed time on one common cycle, each light's greens in its program's proportions "
        "and its first green phase starting at its offset (NTCIP 1202's reference)",
        "Coordinated fixed time (common cycle, offsets)",
        actuated=False,
    ),
    _coordinated(
        "coordinated-actuated",
        "Coordinated actuated",
        coordinated.ACTUATED_PARAMETERS,
        "actuated inside a common cycle and offset: the coordinated phase held to its yield "
        "point, the others served on a call, gapping out or forced off at their splits' ends "
        "(NTCIP 1202, fixed or floating force-offs)",
        "Coordinated actuated (yield point, force-offs)",
        actuated=True,
    ),
    _sumo_program(
        "sumo-actuated",
        "SUMO actuated",
        sumo_programs.ACTUATED,
        "SUMO's own actuated program (max green counted from the green's start)",
    ),
    _sumo_program(
        "sumo-delay-based",
        "SUMO delay-based",
        sumo_programs.DELAY_BASED,
        "SUMO's own delay-based program (extends a green while approaching vehicles lose time)",
    ),
)
CONTROLLERS: dict[str, Controller] = {c.name: c for c in _CONTROLLERS}
# On a SUMO-network site, the network's own program: the reference of its report.
NETWORK_PROGRAM = next(c.name for c in _CONTROLLERS if c.network_program)


def get(name: str) -> Controller:
    """The controller called `name`; an InputError listing the known ones."""
    if name not in CONTROLLERS:
        raise InputError(f"controller: unknown {name!r}; choose {', '.join(CONTROLLERS)}")
    return CONTROLLERS[name]


def label(name: str) -> str:
    """The controller's name in tables ("QL-B" for "ql"), or the name itself."""
    return CONTROLLERS[name].label if name in CONTROLLERS else name


def build(name: str, params: Mapping[str, float], context: Context) -> Built:
    """A fresh controller for one run, its parameters checked."""
    return get(name).build(params, context)


def load_profile(name_or_path: str) -> Profile:
    """A demand profile (`tuner.site.profile.load_profile`) whose [paper_optimum]
    tables are each named for one of the paper's controllers (what reads a profile
    reads it through here)."""
    path = site_profile.profile_path(name_or_path)
    profile = site_profile.load_profile(str(path))
    optimum = Table(profile.paper_optimum, path.name, "paper_optimum")
    for controller, params in profile.paper_optimum.items():
        optimum.check(
            controller in PAPER_CONTROLLERS and isinstance(params, dict),
            controller,
            "not a controller's table",
            f"use tables named {' or '.join(PAPER_CONTROLLERS)}",
        )
    return profile
