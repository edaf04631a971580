"""Every signal controller tuner runs, in one table.

Each entry declares the controller's name (as experiment files and the results
spell it), its label in tables, its parameters (unit, whole or real, default
search range: `controller.ParameterSpec`), its rule and source in one line, and
how it is built for a run. Experiment files, tuning spaces, the robustness
stage, statistics and the report read this table; adding a controller is one
module, one entry here and its tests.

Typical actuated control is the baseline: every other controller is compared
with it, paired by seed (the paper compares QL-B with it the same way).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from tuner.controllers import dynamic_max, fixed_time, max_pressure, sotl, sumo_programs
from tuner.controllers.actuated import PARAMETERS, ActuatedController, make_policy
from tuner.controllers.base import ParameterSpec, SignalController, check_names, phase_parameters
from tuner.controllers.sumo_programs import NetworkProgram, SumoProgram
from tuner.errors import InputError
from tuner.site.demand import Demand
from tuner.site.intersection import Intersection
from tuner.site.network_site import NetworkSite

BASELINE = "typical"


@dataclass(frozen=True)
class Context:
    """What building a controller may need besides its parameters: the
    intersection, and for a computed plan (Webster) the demand it is designed on (the
    profile; on a SUMO-network site each lane's, from its route files) and the
    stop-line saturation flow (`tuner.simulation.saturation.controller_context`
    fills them in)."""

    intersection: Intersection | NetworkSite
    demand: Demand | None = None
    saturation_flow_veh_h: float | None = None
    lane_demand: fixed_time.LaneDemand | None = None


Built = SignalController | SumoProgram | NetworkProgram  # the programs SUMO runs itself


@dataclass(frozen=True)
class Controller:
    """One controller: how it is named, tuned and built."""

    name: str
    label: str
    parameters: tuple[ParameterSpec, ...]
    rule: str
    build: Callable[[Mapping[str, float], Context], Built]
    tuned: bool = True  # False: computed from the demand (Webster)
    reads_saturation_flow: bool = False  # built from Context.saturation_flow_veh_h
    reads_queues: bool = False  # its decisions use the queue source (CV estimates apply)
    network_program: bool = False  # on a SUMO-network site: the network's own, untuned

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    def parameters_for(self, site: Intersection | NetworkSite) -> tuple[ParameterSpec, ...]:
        """Its parameters on `site`: the paper's two streets as declared; on a
        SUMO-network site, one per green phase where they are per phase
        (`controllers.base.phase_parameters`), none for the network's own program."""
        if isinstance(site, Intersection):
            return self.parameters
        return () if self.network_program else phase_parameters(self.parameters, site.timing)

    def tuned_on(self, site: Intersection | NetworkSite) -> bool:
        """Whether a study tunes it on `site` (not Webster; not a network's own program)."""
        return self.tuned and (isinstance(site, Intersection) or not self.network_program)

    def validate(self, params: Mapping[str, float], context: Context) -> None:
        """Raise InputError (naming the field) unless `params` build a controller."""
        self.build(params, context)


def _actuated(name: str) -> Callable[[Mapping[str, float], Context], Built]:
    def build(params: Mapping[str, float], context: Context) -> Built:
        timing = context.intersection.timing
        return ActuatedController(timing, make_policy(name, params, timing))

    return build


def _webster(params: Mapping[str, float], context: Context) -> Built:
    timing = context.intersection.timing
    if isinstance(context.intersection, NetworkSite):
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
    """A tuned pair of greens; on a SUMO-network site, the network's own program."""
    if isinstance(context.intersection, NetworkSite):
        check_names("fixed", params, ())  # the program's durations are the network's
        return NetworkProgram()
    return fixed_time.build_fixed(params, context.intersection.timing)


def _step_length_s(context: Context) -> float:
    site = context.intersection
    return site.step_length_s if isinstance(site, NetworkSite) else site.simulation.step_length_s


def _sumo_program(name: str) -> Callable[[Mapping[str, float], Context], Built]:
    def build(params: Mapping[str, float], context: Context) -> Built:
        return sumo_programs.make_program(name, params, context.intersection.timing)

    return build


_CONTROLLERS = (
    Controller(
        "typical",
        "Typical",
        PARAMETERS["typical"],
        "fully actuated, fixed max greens gmax1 and gmax2 (the paper's baseline)",
        _actuated("typical"),
    ),
    Controller(
        "ql",
        "QL-B",
        PARAMETERS["ql"],
        "max green beta * N_i^2 / sum_j N_j from the end-of-red queues, within [LB_i, UB] "
        "(the paper's Eqs. 1-2)",
        _actuated("ql"),
        reads_queues=True,
    ),
    Controller(
        "dynamic-max",
        "Dynamic max",
        dynamic_max.PARAMETERS["dynamic-max"],
        "NTCIP 1202 dynamic max: consecutive max-outs raise the max green a step, "
        "consecutive gap-outs lower it, between gmax and the limit",
        lambda params, context: dynamic_max.build(params, context.intersection.timing),
    ),
    Controller(
        "max-pressure",
        "Max pressure",
        max_pressure.PARAMETERS["max-pressure"],
        "serve the longest queue at each decision interval after the min green (Varaiya 2013)",
        lambda params, context: max_pressure.build(
            params,
            context.intersection.timing,
            step_length_s=_step_length_s(context),
        ),
        reads_queues=True,
    ),
    Controller(
        "sotl",
        "SOTL",
        sotl.PARAMETERS["sotl"],
        "self-organizing lights: switch when the vehicle-seconds waiting on red pass "
        "theta, unless a small platoon is about to cross (Gershenson 2005)",
        lambda params, context: sotl.build(params, context.intersection.timing),
    ),
    Controller(
        "webster",
        "Webster",
        fixed_time.PARAMETERS["webster"],
        "fixed time, Webster's cycle and greens for each 15-minute interval of the profile, "
        "or of a SUMO-network site's route files (Webster 1958)",
        _webster,
        tuned=False,
        reads_saturation_flow=True,
    ),
    Controller(
        "fixed",
        "Fixed time",
        fixed_time.PARAMETERS["fixed"],
        "fixed time, one tuned pair of greens (a SUMO-network site: its own program)",
        _fixed,
        network_program=True,
    ),
    Controller(
        "sumo-actuated",
        "SUMO actuated",
        sumo_programs.PARAMETERS["sumo-actuated"],
        "SUMO's own actuated program (max green counted from the green's start)",
        _sumo_program("sumo-actuated"),
    ),
    Controller(
        "sumo-delay-based",
        "SUMO delay-based",
        sumo_programs.PARAMETERS["sumo-delay-based"],
        "SUMO's own delay-based program (extends a green while approaching vehicles lose time)",
        _sumo_program("sumo-delay-based"),
    ),
)
CONTROLLERS: dict[str, Controller] = {c.name: c for c in _CONTROLLERS}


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
