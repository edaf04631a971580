"""Max-pressure control on hand-worked queue sequences."""

import pytest

from tests.scripted import TIMING, Scripted, intervals, play
from tuner.controllers import max_pressure, registry
from tuner.controllers.base import GREEN, RED, YELLOW
from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.site.intersection import Timing


def queues(script):
    """A script from `script(t) -> (major queue, minor queue)`."""
    return lambda t: Scripted(queues_veh=script(t))


def test_switches_at_the_min_green_when_another_queue_leads_by_more_than_the_margin():
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 2}, TIMING, step_length_s=1.0)
    shown = play(controller, 30, queues(lambda t: (3, 6)))  # 6 > 3 + 2
    assert intervals(shown, 0)[:2] == [(GREEN, 0, 10), (YELLOW, 10, 12)]
    assert intervals(shown, 1)[:2] == [(RED, 0, 13), (GREEN, 13, 31)]  # then all-red to 13
    assert controller.greens[0].max_out is False


def test_a_lead_of_exactly_the_margin_does_not_switch():
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 2}, TIMING, step_length_s=1.0)
    shown = play(controller, 100, queues(lambda t: (3, 5)))
    assert all(signal == (GREEN, RED) for signal in shown.values())


def test_decides_only_every_interval_after_the_min_green():
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 2}, TIMING, step_length_s=1.0)
    # the minor queue takes the lead at t = 11, just after the decision at 10: the
    # green runs to the next decision, at 15 (10 + 5), and ends there
    shown = play(controller, 30, queues(lambda t: (3, 6 if t >= 11 else 4)))
    assert intervals(shown, 0)[0] == (GREEN, 0, 15)
    # the minor's decisions follow its own min green: green at 18, decisions at 23, 28, ...;
    # the major leads from t = 24 on, so the minor green ends at 28
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 2}, TIMING, step_length_s=1.0)
    shown = play(controller, 40, queues(lambda t: (3 if t < 24 else 9, 6 if t >= 11 else 4)))
    assert intervals(shown, 1)[1] == (GREEN, 18, 28)


def test_decisions_keep_the_interval_after_the_second_one():
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 2}, TIMING, step_length_s=1.0)
    # decisions at 10, 15, 20, ...: a lead from t = 16 on waits for the one at 20
    shown = play(controller, 30, queues(lambda t: (3, 6 if t >= 16 else 4)))
    assert intervals(shown, 0)[0] == (GREEN, 0, 20)


def test_serves_the_phase_with_the_largest_queue_and_breaks_ties_in_turn():
    three = Timing((10.0, 5.0, 5.0), 2.0, 1.0, 3.0, 300.0)
    controller = max_pressure.MaxPressureController(three, interval_s=1.0, margin_veh=0.0)
    # from phase 0, phase 2's queue is the largest: phase 1 is skipped
    shown = play(controller, 20, queues(lambda t: (1, 3, 5)))
    assert shown[13] == (RED, RED, GREEN)
    controller = max_pressure.MaxPressureController(three, interval_s=1.0, margin_veh=0.0)
    shown = play(controller, 20, queues(lambda t: (1, 4, 4)))  # a tie: the next in turn
    assert shown[13] == (RED, GREEN, RED)


def test_rests_in_green_without_queues():
    controller = max_pressure.build({"interval_s": 1, "margin_veh": 0}, TIMING, step_length_s=1.0)
    shown = play(controller, 400, queues(lambda t: (0, 0)))  # past the upper bound too
    assert all(signal == (GREEN, RED) for signal in shown.values())


def test_a_green_ends_at_the_upper_bound_as_a_max_out():
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 0}, TIMING, step_length_s=1.0)
    shown = play(controller, 320, queues(lambda t: (10, 1)))
    assert intervals(shown, 0)[0] == (GREEN, 0, 300)
    assert controller.greens[0].max_out is True
    assert controller.greens[0].max_green_s == 300.0


def test_a_later_green_is_next_decided_at_its_own_min_green_and_intervals():
    # the simulation loop runs unwatched up to next_decision_s: for a green that
    # began late in the run, that is its own next comparison, the upper bound far off
    controller = max_pressure.build({"interval_s": 5, "margin_veh": 1}, TIMING, step_length_s=1.0)
    script = queues(lambda t: (0, 3 if t >= 200 else 0))
    # the major green rests to the comparison at 200 (10 + 38 x 5), when the minor
    # queue leads 3 to 0: yellow to 202, all-red to 203, the minor green from 203
    shown = play(controller, 203, script)
    assert intervals(shown, 1)[-2:] == [(RED, 0, 203), (GREEN, 203, 204)]
    assert controller.next_decision_s(203.0, script(203.0)) == 208.0  # its min green, 5 s
    for t in range(204, 209):
        controller.step(float(t), script(float(t)))
    # at 208 the major's empty queue does not lead: the next comparison is 5 s on
    assert controller.next_decision_s(208.0, script(208.0)) == 213.0


@pytest.mark.parametrize(
    "params, step_length_s, message",
    [
        ({"interval_s": 0.5, "margin_veh": 1}, 0.5, r"params.interval_s: 0.5 s is below 1 s"),
        ({"interval_s": 1, "margin_veh": 1}, 2.0, r"params.interval_s: 1 s is below 2 s"),
        ({"interval_s": 5, "margin_veh": -1}, 1.0, r"params.margin_veh: must be >= 0"),
    ],
)
def test_bad_parameters_name_the_field(params, step_length_s, message):
    with pytest.raises(InputError, match=message):
        max_pressure.build(params, TIMING, step_length_s=step_length_s)


def test_parameters_must_be_exactly_interval_and_margin(intersection):
    context = registry.Context(intersection)
    with pytest.raises(InputError, match="max-pressure takes exactly interval_s, margin_veh"):
        registry.build("max-pressure", {"interval_s": 5}, context)


@pytest.mark.sumo
def test_runs_in_sumo_and_serves_both_streets(intersection, profile1):
    params = {"interval_s": 2, "margin_veh": 2}
    demand = Demand(profile1, horizon_s=900.0)
    run = evaluate(intersection, demand, "max-pressure", params, seed=2)
    assert all(run.streets[street].served > 50 for street in ("major", "minor"))
    complete = [c for c in run.cycles if c.complete]
    assert len(complete) >= 10
    for cycle in complete:
        assert cycle.green("major").green_s >= 10.0 and cycle.green("minor").green_s >= 5.0
        assert not cycle.green("major").max_out and not cycle.green("minor").max_out
