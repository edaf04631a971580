"""The one interface every stage reads of a site (tuner.site.site.Site): the paper's
template and a SUMO network's lights each answer every question, their records are the
identities stored before it, and a third kind of site is one class the registry builds
controllers on."""

import dataclasses
from dataclasses import dataclass, field

import pytest

from tuner.controllers import registry
from tuner.controllers.actuated import ActuatedController
from tuner.controllers.sumo_programs import NetworkProgram
from tuner.errors import InputError
from tuner.simulation.evaluation import measured_from_entry
from tuner.simulation.sites import load_site
from tuner.site.demand import Demand
from tuner.site.intersection import (
    EvaluationSettings,
    FixedLight,
    Light,
    Timing,
    load_intersection,
)
from tuner.site.site import Site

QUESTIONS = [
    "duration_s",
    "fixed_lights",
    "groups",
    "lights",
    "one_light",
    "own_demand",
    "paper_template",
    "platoons_from_entry",
    "record",
    "step_length_s",
]
TIMING = Timing((5.0, 8.0), 3.0, 1.0, 3.0, 90.0)


@dataclass(frozen=True)
class Corridor:
    """A third kind of site, written as a test would: lights on their own demand."""

    lights: tuple[Light, ...]
    fixed_lights: tuple[FixedLight, ...] = ()
    step_length_s: float = 1.0
    own_demand: bool = True
    duration_s: float | None = 600.0
    groups: dict[str, tuple[str, ...]] = field(default_factory=dict)
    paper_template: bool = False
    platoons_from_entry: bool = False

    def one_light(self, feature: str) -> Light:
        if len(self.lights) != 1:
            raise InputError(f"{feature} serves one light")
        return self.lights[0]

    def record(self) -> dict:
        return {"lights": [light.tls_id for light in self.lights]}


A = Light("A", TIMING, (30.0, 20.0))
B = Light("B", dataclasses.replace(TIMING, min_green_s=(6.0, 6.0, 6.0)), (25.0, 15.0, 10.0))


@pytest.fixture(scope="module")
def template():
    return load_intersection()


@pytest.fixture(scope="module")
def cologne1():
    return load_site("cologne1")


@pytest.fixture(scope="module")
def cologne8():
    return load_site("cologne8")


def test_the_interface_asks_these_questions_and_every_kind_answers_them(
    template, cologne1, cologne8
):
    assert sorted(name for name in vars(Site) if not name.startswith("_")) == QUESTIONS
    for site in (template, cologne1, cologne8, Corridor((A,))):
        assert [name for name in QUESTIONS if not hasattr(site, name)] == []


def test_the_template_is_its_subject_light_on_a_profiles_demand(template):
    (light,) = template.lights
    assert (light.tls_id, light.timing, light.program_green_s) == ("C", template.timing, ())
    assert template.one_light("anything") == light
    assert template.step_length_s == template.simulation.step_length_s
    assert not template.own_demand and template.duration_s is None and template.groups == {}
    assert template.paper_template and template.platoons_from_entry
    route = dataclasses.replace(template, evaluation=EvaluationSettings("route"))
    assert not route.platoons_from_entry


def test_a_network_site_is_its_lights_on_its_own_route_files(cologne1, cologne8):
    (light,) = cologne1.lights
    assert cologne1.one_light("webster") == light and light.tls_id == cologne1.tls_ids[0]
    assert cologne1.own_demand and cologne1.duration_s == cologne1.end_s - cologne1.begin_s
    assert not cologne1.paper_template and not cologne1.platoons_from_entry
    assert cologne1.step_length_s == 1.0
    assert len(cologne8.lights) == 8
    with pytest.raises(InputError, match="webster serves a site of one traffic light"):
        cologne8.one_light("webster")


def test_the_records_are_the_identities_stored_before_the_interface(template, cologne1, cologne8):
    assert list(template.record()) == [
        "geometry",
        "timing",
        "upstream_signal",
        "simulation",
        "calibration",
    ]
    single = ["net_file", "tls_id", "route_files", "begin_s", "end_s", "timing", "step_length_s"]
    assert list(cologne1.record()) == single
    assert list(cologne8.record()) == [
        "net_file",
        "lights",
        "route_files",
        "begin_s",
        "end_s",
        "step_length_s",
    ]


def test_platoons_are_measured_from_their_entry_on_the_templates_subject_area_only(
    template, cologne1, profile1
):
    platoons, random = Demand(profile1, "platoon"), Demand(profile1, "random")
    assert measured_from_entry(template, platoons)
    assert not measured_from_entry(template, random)
    route = dataclasses.replace(template, evaluation=EvaluationSettings("route"))
    assert not measured_from_entry(route, platoons)
    assert not measured_from_entry(cologne1, None)


def test_the_template_keeps_the_registrys_parameters_and_a_tuned_fixed_plan(template):
    typical, fixed = registry.get("typical"), registry.get("fixed")
    assert typical.parameters_for(template) == typical.parameters
    assert fixed.tuned_on(template)
    built = fixed.build_lights({"green1_s": 40, "green2_s": 20}, registry.Context(template))
    assert not isinstance(built[0], NetworkProgram)


def test_a_third_kind_of_site_is_one_class_the_registry_builds_controllers_on():
    corridor = Corridor((A, B))
    typical = registry.get("typical")
    specs = typical.parameters_for(corridor)
    assert [s.name for s in specs] == ["A.gmax1", "A.gmax2", "B.gmax1", "B.gmax2", "B.gmax3"]
    assert {s.name: s.search_range for s in specs}["A.gmax2"] == (8, 90)  # min green to UB
    params = {s.name: 40 for s in specs}
    built = typical.build_lights(params, registry.Context(corridor))
    assert [type(b) for b in built] == [ActuatedController] * 2
    assert [b.timing for b in built] == [A.timing, B.timing]
    fixed = registry.get("fixed")
    assert not fixed.tuned_on(corridor) and fixed.parameters_for(corridor) == ()
    assert fixed.build_lights({}, registry.Context(corridor)) == (NetworkProgram(),) * 2
    with pytest.raises(InputError, match="this context serves one light"):
        registry.build("sotl", {"theta": 28, "omega": 26, "mu": 7}, registry.Context(corridor))


def test_a_sites_step_length_bounds_max_pressures_interval():
    max_pressure = registry.get("max-pressure")
    params = {"interval_s": 1.5, "margin_veh": 1}
    max_pressure.validate(params, registry.Context(Corridor((A,), step_length_s=1.0)))
    with pytest.raises(InputError, match="simulation step of 2 s"):
        max_pressure.validate(params, registry.Context(Corridor((A,), step_length_s=2.0)))
