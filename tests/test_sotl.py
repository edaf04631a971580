"""SOTL (sotl-platoon) on hand-worked sequences of approaching vehicles."""

import pytest

from tests.scripted import TIMING, Scripted, intervals, play
from tuner.controllers import registry, sotl
from tuner.controllers.base import GREEN, RED
from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand

PARAMS = {"theta": 30, "omega": 50, "mu": 2}
MINOR_WAITING = (10.0, 20.0, 30.0)  # three vehicles on the minor approach, metres from the line


def approaching(major=(), minor=MINOR_WAITING):
    return Scripted(distances_m=(major, minor))


def test_switches_once_kappa_exceeds_theta():
    controller = sotl.build(PARAMS, TIMING)
    # three vehicles on red add 3 veh*s a second: kappa = 30 at t = 10 (not > 30), 33 at t = 11
    shown = play(controller, 20, lambda t: approaching())
    assert intervals(shown, 0)[0] == (GREEN, 0, 11)
    assert controller.greens[0].max_out is False


def test_kappa_counts_only_within_its_range_of_the_stop_line():
    controller = sotl.build(PARAMS, TIMING)
    far_m = sotl.KAPPA_RANGE_M + 1.0
    play(controller, 20, lambda t: approaching(minor=(*MINOR_WAITING, far_m, far_m)))
    assert controller.greens[0].end_s == 11.0  # as with the three alone


def test_no_switch_before_the_min_green_however_large_kappa():
    controller = sotl.build({**PARAMS, "theta": 5}, TIMING)  # kappa > 5 from t = 2
    shown = play(controller, 20, lambda t: approaching())
    assert intervals(shown, 0)[0] == (GREEN, 0, 10)


@pytest.mark.parametrize("platoon", [(40.0,), (30.0, 45.0)])
def test_a_platoon_of_at_most_mu_within_omega_holds_the_green(platoon):
    controller = sotl.build(PARAMS, TIMING)
    # 1 or 2 major vehicles within 50 m until t = 15 (0 < n <= mu = 2): no switch until 16
    shown = play(controller, 30, lambda t: approaching(major=platoon if t <= 15 else ()))
    assert intervals(shown, 0)[0] == (GREEN, 0, 16)


def test_more_than_mu_or_only_beyond_omega_is_no_platoon():
    for major in ((10.0, 20.0, 40.0), (60.0, 70.0)):  # 3 > mu within 50 m; none within 50 m
        controller = sotl.build(PARAMS, TIMING)
        play(controller, 20, lambda t, major=major: approaching(major=major))
        assert controller.greens[0].end_s == 11.0


def test_kappa_restarts_at_each_switch():
    controller = sotl.build(PARAMS, TIMING)
    # major green to 11, yellow, all-red, minor green at 14; from then on one major
    # vehicle waits: kappa = t - 14 > 30 first at t = 45. A kappa carried over from the
    # major green (33) would end the minor green at its min green, t = 19.
    shown = play(controller, 60, lambda t: approaching() if t <= 14 else approaching((5.0,), ()))
    assert intervals(shown, 1)[1] == (GREEN, 14, 45)


def test_the_min_green_counts_from_each_green_s_own_start():
    controller = sotl.build(PARAMS, TIMING)
    # major green to 11, minor green from 14; then 40 major vehicles approach: kappa = 40
    # > 30 at once, but the minor's min green of 5 s runs from 14, to 19
    many = tuple(float(d) for d in range(5, 205, 5))
    shown = play(controller, 30, lambda t: approaching() if t <= 14 else approaching(many, ()))
    assert intervals(shown, 1)[1] == (GREEN, 14, 19)


def test_kappa_is_in_vehicle_seconds_whatever_the_step():
    controller = sotl.build(PARAMS, TIMING)
    for k in range(1, 41):  # half-second steps: 3 vehicles add 1.5 veh*s a step
        controller.step(k * 0.5, approaching())
    assert controller.greens[0].end_s == 10.5  # kappa 31.5 > 30


def test_rests_without_vehicles_on_red_and_caps_a_held_green_at_the_upper_bound():
    controller = sotl.build(PARAMS, TIMING)
    shown = play(controller, 400, lambda t: approaching(minor=()))
    assert all(signal == (GREEN, RED) for signal in shown.values())
    controller = sotl.build(PARAMS, TIMING)
    play(controller, 320, lambda t: approaching(major=(40.0,)))  # a platoon that never ends
    assert controller.greens[0].end_s == 300.0 and controller.greens[0].max_out is True
    # a single vehicle-second on red (one vehicle for one step) is enough for the cap
    controller = sotl.build(PARAMS, TIMING)
    play(controller, 310, lambda t: approaching(minor=(50.0,) if t == 5 else ()))
    assert controller.greens[0].end_s == 300.0 and controller.greens[0].max_out is True


@pytest.mark.parametrize(
    "change, message",
    [
        ({"theta": -1}, r"params.theta: must be >= 0 veh\*s, got -1"),
        ({"omega": -5}, r"params.omega: must be >= 0 m, got -5"),
        ({"mu": -1}, r"params.mu: must be >= 0 veh, got -1"),
        ({"mu": 2.5}, r"params.mu: a number of vehicles, must be whole, got 2.5"),
    ],
)
def test_bad_parameters_name_the_field(change, message):
    with pytest.raises(InputError, match=message):
        sotl.build({**PARAMS, **change}, TIMING)


def test_parameters_must_be_exactly_theta_omega_mu(intersection):
    context = registry.Context(intersection)
    with pytest.raises(InputError, match="sotl takes exactly theta, omega, mu; got theta, mu"):
        registry.build("sotl", {"theta": 30, "mu": 2}, context)


@pytest.mark.sumo
def test_runs_in_sumo_and_serves_both_streets(intersection, profile1):
    params = {"theta": 60, "omega": 40, "mu": 3}
    demand = Demand(profile1, horizon_s=900.0)
    run = evaluate(intersection, demand, "sotl", params, seed=2)
    assert all(run.streets[street].served > 50 for street in ("major", "minor"))
    complete = [c for c in run.cycles if c.complete]
    assert len(complete) >= 10
    for cycle in complete:
        assert cycle.green("major").green_s >= 10.0 and cycle.green("minor").green_s >= 5.0


@pytest.mark.sumo
def test_sumo_counts_the_vehicles_within_a_distance_of_the_stop_line(intersection, profile1):
    import libsumo

    from tuner.simulation import loop, sensing
    from tuner.simulation.network import VEHICLE_TYPE, build_scenario

    files = build_scenario(intersection, Demand(profile1, horizon_s=300.0))
    with loop.running(files, seed=1):
        length_m = libsumo.vehicletype.getLength(VEHICLE_TYPE)
        approach = sensing.Lane("minor_approach_0", "minor_queue", lambda _: length_m)
        while libsumo.simulation.getTime() < 240.0:
            libsumo.simulationStep()
        distances_m = [
            approach.length_m - libsumo.vehicle.getLanePosition(vid)
            for vid in libsumo.lane.getLastStepVehicleIDs(approach.lane)
        ]
        counts = [approach.approaching_veh(within_m) for within_m in (25.0, 200.0, 2000.0)]
    assert counts == [sum(d <= w for d in distances_m) for w in (25.0, 200.0, 2000.0)]
    assert counts[-1] == len(distances_m) > counts[0]
