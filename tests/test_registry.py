"""The controller registry: one entry per controller, each buildable from its
default search ranges, and one error for a name it does not know."""

import pytest

from tuner.controllers import registry
from tuner.controllers.base import SignalController
from tuner.controllers.sumo_programs import SumoProgram
from tuner.errors import InputError
from tuner.simulation.saturation import controller_context
from tuner.site.demand import Demand


def test_names_labels_and_the_baseline():
    names = list(registry.CONTROLLERS)
    assert names[:2] == ["typical", "ql"] and registry.BASELINE == "typical"
    assert {"dynamic-max", "max-pressure", "sotl", "webster", "fixed", "sumo-actuated",
            "sumo-delay-based"} <= set(names)  # fmt: skip
    labels = [registry.label(name) for name in names]
    assert len(set(labels)) == len(labels) and registry.label("ql") == "QL-B"
    assert registry.label("unregistered") == "unregistered"


@pytest.mark.parametrize("name", [n for n, c in registry.CONTROLLERS.items() if c.tuned])
@pytest.mark.parametrize("corner", [0, 1])
def test_every_corner_of_the_default_ranges_builds(name, corner, intersection, profile1):
    spec = registry.get(name)
    params = {p.name: p.search_range[corner] for p in spec.parameters}
    built = registry.build(name, params, registry.Context(intersection, Demand(profile1)))
    assert isinstance(built, SignalController | SumoProgram)
    for p in spec.parameters:
        assert p.search_range[0] < p.search_range[1] and p.unit


def test_webster_is_computed_from_the_design_demand(intersection, profile1):
    spec = registry.get("webster")
    assert not spec.tuned and spec.parameters == ()
    def build(demand):
        return registry.build("webster", {}, controller_context(intersection, demand, "webster"))

    base, scaled = build(Demand(profile1)), build(Demand(profile1, major_scale=1.2))
    assert base.plans_s == scaled.plans_s  # frozen under perturbed demand, like any plan
    with pytest.raises(InputError, match="webster: needs the demand profile"):
        registry.build("webster", {}, registry.Context(intersection))
    with pytest.raises(InputError, match="webster: needs the intersection's saturation flow"):
        registry.build("webster", {}, registry.Context(intersection, Demand(profile1)))


def test_an_unknown_controller_names_the_known_ones():
    with pytest.raises(InputError, match="^controller: unknown 'greedy'; choose typical, ql, "):
        registry.get("greedy")


def test_only_queue_reading_controllers_take_cv_estimates():
    assert {n for n, c in registry.CONTROLLERS.items() if c.reads_queues} == {
        "ql", "max-pressure"}  # fmt: skip
