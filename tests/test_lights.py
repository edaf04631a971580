"""A controller's parameters on a site of several lights (tuner.controllers.lights):
the names a study searches and the values each light reads, on hand-worked numbers."""

import pytest

from tuner.controllers import registry
from tuner.controllers.lights import check_used, light_params, site_parameters
from tuner.errors import InputError
from tuner.site.intersection import Light, Timing

TIMING = Timing((5.0, 6.0), 3.0, 0.0, 3.0, 120.0)
A = Light("A", TIMING, program_green_s=(30.0, 10.0))
B = Light("B", Timing((5.0, 5.0, 5.0), 3.0, 0.0, 3.0, 120.0), program_green_s=(40.0, 8.0, 90.0))
TYPICAL = registry.get("typical").parameters
QL = registry.get("ql").parameters


def names(specs):
    return [spec.name for spec in specs]


def test_one_light_keeps_the_controllers_own_names():
    assert names(site_parameters(TYPICAL, [A], "light")) == ["gmax1", "gmax2"]
    assert names(site_parameters(TYPICAL, [A], "network")) == ["gmax1", "gmax2"]


def test_per_light_names_carry_the_light_and_each_lights_own_phases():
    specs = site_parameters(QL, [A, B], "light")
    assert names(specs) == ["A.beta", "A.lb1", "A.lb2", "B.beta", "B.lb1", "B.lb2", "B.lb3"]
    by_name = {spec.name: spec for spec in specs}
    assert by_name["A.lb2"].search_range == (6, 120)  # from its min green to UB
    assert by_name["B.lb3"].meaning.startswith("B: ")


def test_a_network_set_shares_scalars_by_name_and_scales_per_phase_greens():
    assert names(site_parameters(QL, [A, B], "network")) == ["beta", "lb_scale"]
    (scale,) = site_parameters(TYPICAL, [A, B], "network")
    assert (scale.name, scale.search_range, scale.integer) == ("gmax_scale", (0.5, 2.0), False)


def test_a_scale_multiplies_each_phases_program_green_within_min_green_and_ub():
    # A: 1.5 x (30, 10) = (45, 15); B: 1.5 x (40, 8, 90) = (60, 12, 135 -> UB 120)
    assert light_params({"gmax_scale": 1.5}, TYPICAL, A) == {"gmax1": 45.0, "gmax2": 15.0}
    assert light_params({"gmax_scale": 1.5}, TYPICAL, B) == {
        "gmax1": 60.0,
        "gmax2": 12.0,
        "gmax3": 120.0,
    }
    # 0.5 x (30, 10) = (15, 5 -> 6, the min green of A's phase 2)
    assert light_params({"gmax_scale": 0.5}, TYPICAL, A) == {"gmax1": 15.0, "gmax2": 6.0}
    # 0.61 x (30, 10) = (18.3, 6.1), whole seconds
    assert light_params({"gmax_scale": 0.61}, TYPICAL, A) == {"gmax1": 18.0, "gmax2": 6.0}


def test_a_lights_own_value_wins_over_the_shared_one_and_the_scale():
    params = {"beta": 2.0, "lb_scale": 1.0, "A.beta": 4.0, "B.lb3": 50.0}
    assert light_params(params, QL, A) == {"beta": 4.0, "lb1": 30.0, "lb2": 10.0}
    assert light_params(params, QL, B) == {"beta": 2.0, "lb1": 40.0, "lb2": 8.0, "lb3": 50.0}


def test_a_value_no_light_gets_is_named_with_its_fixes():
    with pytest.raises(InputError, match=r"no value for A\.beta; give it, or beta for every light"):
        light_params({"lb_scale": 1.0}, QL, A)
    with pytest.raises(InputError, match=r"A\.gmax1; .* or gmax_scale"):
        light_params({}, TYPICAL, A)


def test_a_name_no_light_reads_is_refused():
    check_used({"A.gmax1": 30, "gmax2": 10, "gmax_scale": 1.0}, TYPICAL, [A, B])
    with pytest.raises(InputError, match=r"params: C\.gmax1 is read by no light"):
        check_used({"C.gmax1": 30}, TYPICAL, [A, B])
    with pytest.raises(InputError, match=r"params: A\.gmax3 is read by no light"):
        check_used({"A.gmax3": 30}, TYPICAL, [A, B])  # A has two phases


def test_a_light_without_program_greens_cannot_be_scaled():
    bare = Light("C", TIMING)
    with pytest.raises(InputError, match=r"light 'C' has no program greens to scale"):
        light_params({"gmax_scale": 1.0}, TYPICAL, bare)
