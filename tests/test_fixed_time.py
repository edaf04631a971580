"""Pretimed control: a fixed plan's timing and Webster's cycle and split."""

import re

import pytest

from tests.scripted import TIMING, Scripted, intervals, play
from tuner.controllers import fixed_time, registry
from tuner.controllers.base import GREEN, RED, YELLOW
from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.site.profile import Profile
from tuner.vocabulary import STREETS

# Two 15-minute intervals; with s = 1,800 veh/h both have Y = 0.6 (worked below)
PROFILE = Profile("worked", "", 900.0, (720.0, 900.0), (360.0, 180.0))


def test_fixed_plan_timing_whatever_the_traffic():
    busy = Scripted(time_since_detection_s=(0.0, 0.0), queues_veh=(30.0, 30.0))
    for script in (lambda t: Scripted(), lambda t: busy):  # no traffic; detectors always busy
        controller = fixed_time.build_fixed({"green1_s": 20, "green2_s": 8}, TIMING)
        shown = play(controller, 68, script)
        # green 20, yellow 2, all-red 1, minor green 8, yellow 2, all-red 1: a 34 s cycle
        assert intervals(shown, 0)[:4] == [
            (GREEN, 0, 20),
            (YELLOW, 20, 22),
            (RED, 22, 34),
            (GREEN, 34, 54),
        ]
        assert intervals(shown, 1)[:4] == [
            (RED, 0, 23),
            (GREEN, 23, 31),
            (YELLOW, 31, 33),
            (RED, 33, 57),
        ]
        assert all(green.max_out is False for green in controller.greens)
        assert [g.max_green_s for g in controller.greens] == [20, 8, 20, 8]


def test_webster_cycle_and_split_worked_example():
    # s = 1800 veh/h; L = 2 phases x (yellow 2 + all-red 1) = 6 s.
    # q = (720, 360): y = (0.4, 0.2), Y = 0.6, C0 = (1.5 * 6 + 5) / (1 - 0.6) = 35 s,
    #   C0 - L = 29 s, g = (0.4 / 0.6 * 29, 0.2 / 0.6 * 29) = (19.333, 9.667) s.
    assert fixed_time.lost_time_s(TIMING) == 6.0
    greens = fixed_time.webster_greens_s((720.0, 360.0), 1800.0, TIMING, "interval 0")
    assert greens == pytest.approx((58 / 3, 29 / 3))
    # q = (900, 180): y = (0.5, 0.1), Y = 0.6, C0 = 35 s, g = (24.167, 4.833) s; the
    #   minor's 4.833 s is raised to its 5 s min green (the cycle becomes 35.167 s)
    greens = fixed_time.webster_greens_s((900.0, 180.0), 1800.0, TIMING, "interval 1")
    assert greens == pytest.approx((29 * 5 / 6, 5.0))
    # no demand: both min greens
    assert fixed_time.webster_greens_s((0.0, 0.0), 1800.0, TIMING, "interval 2") == (10.0, 5.0)


def test_a_sites_critical_lane_volume_serves_each_movement_where_it_has_right_of_way():
    # phase 0: north through protected on lanes n0 (through-right) and n1 (left-through),
    #   the lefts of n1 permitted; phase 1: n1's lefts protected; phase 2: east, e0,
    #   its right on e0 served protected in phases 0 and 2 both (an overlap)
    veh_h = {
        ("n0", "through"): 300.0,
        ("n0", "right"): 100.0,
        ("n1", "through"): 300.0,
        ("n1", "left"): 150.0,
        ("e0", "through"): 350.0,
        ("e0", "right"): 80.0,
        ("w0", "through"): 999.0,
    }  # the last is on no phase's lane
    protected = (
        frozenset({("n0", "through"), ("n0", "right"), ("n1", "through"), ("e0", "right")}),
        frozenset({("n1", "left")}),
        frozenset({("e0", "through"), ("e0", "right")}),
    )
    permitted = (frozenset({("n1", "left")}), frozenset(), frozenset())
    # phase 0: n0 300 + 100 = 400, n1 300 (its left is served in phase 1), e0 80 / 2 = 40
    # phase 1: n1's left 150; phase 2: e0 350 + 80 / 2 = 390
    assert fixed_time.critical_volumes_veh_h(veh_h, protected, permitted) == (400.0, 150.0, 390.0)
    # a left no phase protects is served where it is permitted
    alone = fixed_time.critical_volumes_veh_h(
        veh_h, (protected[0], frozenset(), protected[2]), permitted
    )
    assert alone == (450.0, 0.0, 390.0)


def test_a_sites_webster_plan_per_interval_on_three_phases():
    # lost time 3 x (2 + 1) = 9 s; s = 1,800: interval 0 q = (540, 180, 360), y = (0.3,
    #   0.1, 0.2), Y = 0.6, C0 = (1.5 * 9 + 5) / 0.4 = 46.25 s, C0 - L = 37.25 s,
    #   g = (18.625, 6.208, 12.417) s, the second raised to its 10 s min green
    timing = TIMING.__class__(**{**TIMING.__dict__, "min_green_s": (10.0, 10.0, 5.0)})
    lanes = (
        frozenset({("a", "through")}),
        frozenset({("b", "left")}),
        frozenset({("c", "through")}),
    )
    demand = fixed_time.LaneDemand(
        ({("a", "through"): 540.0, ("b", "left"): 180.0, ("c", "through"): 360.0}, {}),
        lanes,
        (frozenset(),) * 3,
        900.0,
    )
    plans = fixed_time.site_webster_plans_s(demand, 1800.0, timing)
    assert plans[0] == pytest.approx((18.625, 10.0, 37.25 * 2 / 6))
    assert plans[1] == (10.0, 10.0, 5.0)  # no demand: the min greens
    controller = fixed_time.build_site_webster(
        {}, timing, demand=demand, saturation_flow_veh_h=1800.0
    )
    assert controller.plans_s == plans and controller.interval_s == 900.0
    busy = fixed_time.LaneDemand(({}, {("a", "through"): 1800.0}), lanes, (frozenset(),) * 3, 900)
    with pytest.raises(InputError, match=r"^webster: demand interval 1 \(900-1800 s\) has Y = "):
        fixed_time.site_webster_plans_s(busy, 1800.0, timing)
    with pytest.raises(InputError, match="^saturation_flow_veh_h: must be > 0, got 0$"):
        fixed_time.site_webster_plans_s(demand, 0.0, timing)
    with pytest.raises(InputError, match="at a saturation flow of 0.5 veh/h"):  # positive: taken
        fixed_time.site_webster_plans_s(demand, 0.5, timing)
    assert fixed_time.site_webster_plans_s(demand, 1.5e6, timing)[0] == (10.0, 10.0, 5.0)
    # a left that only a permitted phase serves counts there
    permitted = fixed_time.LaneDemand(
        ({("b", "left"): 180.0},),
        (frozenset(),) * 3,
        (frozenset({("b", "left")}), frozenset(), frozenset()),
        900,
    )
    assert fixed_time.site_webster_plans_s(permitted, 1800.0, timing)[0][0] > 10.0


def test_webster_plans_follow_the_profile_and_its_scales():
    plans = fixed_time.webster_plans_s(Demand(PROFILE), 1800.0, TIMING)
    assert plans == [pytest.approx((58 / 3, 29 / 3)), pytest.approx((29 * 5 / 6, 5.0))]
    # major x0.5 in interval 0: q = (360, 360), y = (0.2, 0.2), Y = 0.4,
    # C0 = 14 / 0.6 = 23.333 s, g = (8.667, 8.667) -> the major's raised to 10 s
    plans = fixed_time.webster_plans_s(Demand(PROFILE, major_scale=0.5), 1800.0, TIMING)
    assert plans[0] == pytest.approx((10.0, 0.5 * (14 / 0.6 - 6)))


def test_plans_change_at_the_first_cycle_start_in_an_interval():
    controller = fixed_time.FixedTimeController(TIMING, [(20.0, 8.0), (30.0, 10.0)], 50.0)
    play(controller, 120)
    # cycles start at 0 and 34 (plan 0); the interval changes at 50, mid-cycle, and
    # plan 1 starts with the next cycle, at 68: major 68-98, minor 101-111
    assert [(g.start_s, g.end_s) for g in controller.greens] == [
        (0, 20),
        (23, 31),
        (34, 54),
        (57, 65),
        (68, 98),
        (101, 111),
    ]


def test_webster_oversaturated_interval_is_an_error_naming_it():
    # major x2 in interval 0: y = (0.8, 0.2), Y = 1.0
    with pytest.raises(
        InputError, match=r"webster: demand interval 0 \(0-900 s\) has Y = .* 1\.000"
    ):
        fixed_time.build_webster(
            {}, TIMING, demand=Demand(PROFILE, major_scale=2.0), saturation_flow_veh_h=1800.0
        )


def test_webster_error_names_a_later_interval_and_the_fix():
    # major x1.9: interval 0 y = (0.76, 0.2), Y = 0.96; interval 1 y = (0.95, 0.1), Y = 1.05
    expected = (
        "webster: demand interval 1 (900-1800 s) has Y = sum q/s = 1.050 >= 1 at a "
        "saturation flow of 1800 veh/h: oversaturated, Webster's cycle is undefined; "
        "lower the demand"
    )
    with pytest.raises(InputError, match=f"^{re.escape(expected)}$"):
        fixed_time.build_webster(
            {}, TIMING, demand=Demand(PROFILE, major_scale=1.9), saturation_flow_veh_h=1800.0
        )


def test_webster_takes_any_positive_saturation_flow():
    # 0.5 veh/h is a saturation flow (> 0), far too low: Y = (720 + 360) / 0.5 = 2160
    with pytest.raises(InputError, match=r"interval 0 \(0-900 s\) has Y = sum q/s = 2160\.000"):
        fixed_time.build_webster({}, TIMING, demand=Demand(PROFILE), saturation_flow_veh_h=0.5)


def test_webster_switches_to_the_next_interval_s_plan():
    controller = fixed_time.build_webster(
        {}, TIMING, demand=Demand(PROFILE), saturation_flow_veh_h=1800.0
    )
    play(controller, 930)
    # in 1-s steps plan 0's greens (19.33, 9.67 s) last 20 and 10 s: 36-s cycles, the
    # 26th starting at 900 s, in interval 1, whose major green is 24.17 s (25 s shown)
    majors = {g.start_s: g for g in controller.greens if g.phase == 0}
    assert majors[864.0].max_green_s == pytest.approx(58 / 3) and majors[864.0].duration_s == 20
    assert majors[900.0].max_green_s == pytest.approx(29 * 5 / 6) and majors[900.0].end_s == 925


@pytest.mark.parametrize(
    "params, saturation_flow_veh_h, message",
    [
        ({}, 0.0, "saturation_flow_veh_h: must be > 0, got 0"),
    ],
)
def test_webster_bad_inputs(params, saturation_flow_veh_h, message):
    with pytest.raises(InputError, match=message):
        fixed_time.build_webster(
            params, TIMING, demand=Demand(PROFILE), saturation_flow_veh_h=saturation_flow_veh_h
        )


@pytest.mark.parametrize(
    "params, message",
    [
        ({"green1_s": 8, "green2_s": 10}, r"params.green1_s: 8 s is below the min green of 10 s"),
        ({"green1_s": 20, "green2_s": 301}, r"params.green2_s: 301 s is above the upper bound"),
    ],
)
def test_fixed_bad_parameters_name_the_field(params, message):
    with pytest.raises(InputError, match=message):
        fixed_time.build_fixed(params, TIMING)


def test_webster_takes_no_parameters_and_fixed_its_two_greens(intersection, profile1):
    context = registry.Context(intersection, Demand(profile1), 1800.0)
    expected = "^params: webster takes exactly no parameters; got cycle_s$"
    with pytest.raises(InputError, match=expected):
        registry.build("webster", {"cycle_s": 60}, context)
    with pytest.raises(InputError, match="^params: fixed takes exactly green1_s, green2_s; got "):
        registry.build("fixed", {"cycle_s": 60, "green1_s": 20}, context)


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["fixed", "webster"])
def test_runs_in_sumo_and_serves_both_streets(intersection, profile1, name):
    demand = Demand(profile1, horizon_s=900.0)
    timing = intersection.timing
    if name == "fixed":
        params = {"green1_s": 25, "green2_s": 10}
        planned = (25.0, 10.0)
    else:
        params = {}
        flow_veh_h = intersection.calibration["saturation_flow_veh_h"]
        controller = fixed_time.build_webster(
            params, timing, demand=demand, saturation_flow_veh_h=flow_veh_h
        )
        planned = controller.plans_s[0]
    run = evaluate(intersection, demand, name, params, seed=2)
    assert all(run.streets[street].served > 50 for street in ("major", "minor"))
    step_s = intersection.simulation.step_length_s
    complete = [c for c in run.cycles if c.complete]
    assert len(complete) >= 10
    for cycle in complete:  # each green ends at the first step at or after its plan
        assert planned[0] <= cycle.green("major").green_s < planned[0] + step_s
        assert planned[1] <= cycle.green("minor").green_s < planned[1] + step_s


def webster_delay_s(cycle_s: float, green_ratio: float, x: float, q_veh_s: float) -> float:
    """Webster's (1958) average delay per vehicle of one approach."""
    c, lam = cycle_s, green_ratio
    return (
        c * (1 - lam) ** 2 / (2 * (1 - lam * x))
        + x**2 / (2 * q_veh_s * (1 - x))
        - 0.65 * (c / q_veh_s**2) ** (1 / 3) * x ** (2 + 5 * lam)
    )


@pytest.mark.sumo
@pytest.mark.parametrize("major_veh_h, minor_veh_h", [(500, 250), (700, 300)])
def test_webster_delay_formula_anchors_the_simulated_delay(intersection, major_veh_h, minor_veh_h):
    """Webster's plan at degrees of saturation x = 0.42 and 0.54 on both streets,
    8 one-hour seeds: the simulated delay, less each stop's acceleration and
    deceleration time, is Webster's delay within 25 %.

    Why that correction and that tolerance: Webster's d is queueing delay with
    departures at the saturation flow s (the one measured, 2,491 veh/h); SUMO's
    time loss also counts the speed changes of a stop, v/(2 accel) + v/(2 decel)
    = 3.4 s here, so a stop costs that much more (measured: raw delays 1.8-2.5 s
    above Webster's). What remains is the formula's own approximation (Webster
    fitted its last two terms to his simulations of random arrivals, within
    about 10 %), greens that end on whole steps, and the seeds' sampling error
    (about 3 %); measured residuals were -4 % to +20 %, the larger on the major
    street, whose vehicles a stop slows from the full speed. Both streets are
    also checked to lose at least Webster's delay, since time loss includes it.
    """
    from tuner.simulation.saturation import controller_context, saturation_flow_veh_h

    profile = Profile("steady", "", 900.0, (major_veh_h,) * 4, (minor_veh_h,) * 4)
    demand = Demand(profile)
    controller = registry.build("webster", {}, controller_context(intersection, demand, "webster"))
    greens_s = controller.plans_s[0]
    cycle_s = sum(greens_s) + fixed_time.lost_time_s(intersection.timing)
    saturation_veh_h = saturation_flow_veh_h(intersection)
    vehicle = intersection.simulation.vehicle
    speed_m_s = intersection.geometry.speed_limit_m_s * vehicle.get("speedFactor", 1.0)
    stop_loss_s = speed_m_s / (2 * vehicle.get("accel", 2.6)) + speed_m_s / (
        2 * vehicle.get("decel", 4.5)
    )
    runs = [evaluate(intersection, demand, "webster", {}, seed) for seed in range(8)]
    for phase, (street, q_veh_h) in enumerate(zip(STREETS, (major_veh_h, minor_veh_h))):
        x = q_veh_h * cycle_s / (greens_s[phase] * saturation_veh_h)
        assert 0.35 < x < 0.6
        expected_s = webster_delay_s(cycle_s, greens_s[phase] / cycle_s, x, q_veh_h / 3600)
        delay_s = sum(r.streets[street].delay_s for r in runs) / len(runs)
        stops = sum(r.streets[street].stops for r in runs) / len(runs)
        assert delay_s > expected_s
        assert delay_s - stops * stop_loss_s == pytest.approx(expected_s, rel=0.25)


def test_a_cycle_takes_the_plan_of_the_interval_demand_says_it_starts_in():
    """Plans and demand agree on an instant's interval even at a floating-point edge:
    with intervals of 34/3 s (the float 11.333333333333334, above 34/3), the second
    cycle starts at 34 s, below 3 x 11.333333333333334, so in interval 2 for Demand,
    though 34 / 11.333333333333334 rounds to 3.0."""
    interval_s = 34 / 3
    demand = Demand(Profile("thirds", "", interval_s, (100.0, 200.0, 300.0, 400.0), (50.0,) * 4))
    assert demand.rate_veh_s("major", 34.0) == 300.0 / 3600.0  # interval 2's volume
    plans = [(20.0, 8.0), (21.0, 8.0), (22.0, 8.0), (23.0, 8.0)]
    controller = fixed_time.FixedTimeController(TIMING, plans, interval_s)
    play(controller, 60)
    # green 20, lost 3, green 8, lost 3: the second cycle starts at 34 s with plan 2
    assert [(g.start_s, g.max_green_s) for g in controller.greens[:3]] == [
        (0.0, 20.0),
        (23.0, 8.0),
        (34.0, 22.0),
    ]


@pytest.mark.sumo
def test_webster_on_a_network_site_plans_on_its_own_demand_and_runs_its_plans():
    from tuner.simulation.saturation import controller_context
    from tuner.simulation.site_demand import scaled_site
    from tuner.simulation.sites import load_site

    site = load_site("cologne1")
    context = controller_context(site, None, "webster")
    assert context.saturation_flow_veh_h == 1800.0 and len(context.lane_demand.veh_h) == 4
    scaled = scaled_site(site, {"north-south": 1.2}, seed=3)  # the robustness stage's
    assert controller_context(scaled, None, "webster").lane_demand == context.lane_demand
    plans = fixed_time.site_webster_plans_s(context.lane_demand, 1800.0, site.lights[0].timing)
    result = evaluate(site, None, "webster", {}, seed=1)
    first_cycle = [c for c in result.cycles if c.complete][0]
    greens_s = [first_cycle.green(phase).green_s for phase in result.phases]
    assert greens_s == pytest.approx(plans[0], abs=1.0)  # in whole 1 s steps
