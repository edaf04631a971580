"""The controller registry: one entry per controller, each buildable from its
default search ranges, and one error for a name it does not know."""

import ast
import re
from pathlib import Path

import pytest

import tuner
from tuner.controllers import registry
from tuner.controllers.base import SignalController
from tuner.controllers.sumo_programs import SumoProgram
from tuner.errors import InputError
from tuner.simulation.saturation import controller_context
from tuner.site.demand import Demand


def test_names_labels_and_the_roles():
    names = list(registry.CONTROLLERS)
    assert names[:2] == ["typical", "ql"] and registry.BASELINE == "typical"
    assert registry.CHALLENGER == "ql" and registry.PAPER_CONTROLLERS == ("typical", "ql")
    assert registry.NETWORK_PROGRAM == "fixed"
    assert {
        "dynamic-max",
        "max-pressure",
        "sotl",
        "webster",
        "fixed",
        "sumo-actuated",
        "sumo-delay-based",
    } <= set(names)
    labels = [registry.label(name) for name in names]
    assert len(set(labels)) == len(labels) and registry.label("ql") == "QL-B"
    assert registry.label("unregistered") == "unregistered"
    typical, ql, sotl = (registry.get(name) for name in ("typical", "ql", "sotl"))
    assert (typical.short_label, ql.short_label) == ("Typ", "QL-B")
    assert (typical.figure_label, ql.figure_label) == ("Typical actuated", "QL-based")
    assert ql.long_label == "QL-B (max greens from the queues at the end of red)"
    assert sotl.short_label == sotl.long_label == sotl.figure_label == "SOTL"  # its label


@pytest.mark.parametrize("site", ["paper", "cologne1"])
@pytest.mark.parametrize("name", list(registry.CONTROLLERS))
def test_a_controller_takes_exactly_its_parameters_on_the_site(name, site, intersection):
    from tuner.simulation.sites import load_site

    where = intersection if site == "paper" else load_site("cologne1")
    spec = registry.get(name)
    expected = [p.name for p in spec.parameters_for(where)]
    given = {p: 1.0 for p in expected[1:]} | {"extra": 1.0}
    message = (
        f"params: {name} takes exactly {', '.join(expected) or 'no parameters'}; "
        f"got {', '.join(given)}"
    )
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        registry.build(name, given, registry.Context(where))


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
    assert {n for n, c in registry.CONTROLLERS.items() if c.reads_queues} == {"ql", "max-pressure"}


def test_per_phase_parameters_become_one_per_green_phase():
    from tuner.controllers.base import phase_parameters
    from tuner.site.intersection import Timing

    timing = Timing((5.0, 7.5, 4.0), 3.0, 0.0, 3.0, 90.5)
    specs = phase_parameters(registry.get("dynamic-max").parameters, timing)
    assert [s.name for s in specs] == [
        "gmax1",
        "gmax2",
        "gmax3",
        "limit1",
        "limit2",
        "limit3",
        "step",
    ]
    ranges = {s.name: s.search_range for s in specs}
    assert ranges["gmax2"] == ranges["limit2"] == (8, 90)  # its min green up to UB, whole s
    assert ranges["gmax3"] == (4, 90) and ranges["step"] == (1, 5)  # step is shared
    meanings = {s.name: s.meaning for s in specs}
    assert meanings["gmax3"].startswith("max green of phase 3:") and "limit3" in meanings["gmax3"]
    assert all(s.per_phase is None for s in specs)
    ql = phase_parameters(registry.get("ql").parameters, timing)
    assert [s.name for s in ql] == ["beta", "lb1", "lb2", "lb3"]
    assert "LB_2 of phase 2" in ql[2].meaning


def test_a_network_site_has_a_parameter_per_phase_the_paper_site_its_two(intersection):
    from tuner.simulation.sites import load_site

    cologne1 = load_site("cologne1")  # four green phases, min green 5 s, UB 120 s
    typical = registry.get("typical")
    assert typical.parameters_for(intersection) == typical.parameters  # as declared
    assert [(s.name, s.search_range) for s in typical.parameters_for(cologne1)] == [
        (f"gmax{k}", (5, 120)) for k in (1, 2, 3, 4)
    ]
    assert registry.get("fixed").parameters_for(cologne1) == ()  # the network's program
    assert registry.get("sotl").parameters_for(cologne1) == registry.get("sotl").parameters
    for corner in (0, 1):
        params = {s.name: s.search_range[corner] for s in typical.parameters_for(cologne1)}
        registry.build("typical", params, registry.Context(cologne1))


PACKAGE = Path(tuner.__file__).parent
DOCUMENTED = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)


def _docstrings(tree: ast.Module) -> set[int]:
    """The ids of the docstring nodes of a module and of its classes and functions."""
    owners = [tree, *(n for n in ast.walk(tree) if isinstance(n, DOCUMENTED))]
    return {
        id(owner.body[0].value)
        for owner in owners
        if owner.body
        and isinstance(owner.body[0], ast.Expr)
        and isinstance(owner.body[0].value, ast.Constant)
        and isinstance(owner.body[0].value.value, str)
    }


def name_literals(source: str) -> list[tuple[int, str]]:
    """(line, name) of every string constant in `source` that is a registered
    controller's name, docstrings aside."""
    tree = ast.parse(source)
    docstrings = _docstrings(tree)
    return [
        (node.lineno, node.value)
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant)
        and node.value in registry.CONTROLLERS
        and id(node) not in docstrings
    ]


def test_name_literals_finds_names_in_code_not_in_docstrings():
    source = '''"""The module's "typical" docstring."""
def f(x="ql"):
    """f's: sotl."""
    return {"webster": f"{x!r} or {'fixed'}", 2: "typical actuated"}
'''
    assert name_literals(source) == [(2, "ql"), (4, "webster"), (4, "fixed")]


def test_no_module_but_the_registry_spells_a_controller_name():
    """Adding a controller is one module and one entry in the registry: everything
    else reads names and roles (BASELINE, CHALLENGER, ...) from the registry."""
    found = {
        f"{path.relative_to(PACKAGE.parent)}:{line}: {name!r}"
        for path in sorted(PACKAGE.rglob("*.py"))
        if path != PACKAGE / "controllers" / "registry.py"
        for line, name in name_literals(path.read_text())
    }
    assert not found, "\n".join(sorted(found))
