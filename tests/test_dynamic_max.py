"""NTCIP 1202 dynamic max on hand-worked sequences of max-outs and gap-outs."""

import pytest

from tests.scripted import TIMING, Scripted, play
from tuner.controllers import dynamic_max, registry
from tuner.controllers.base import GreenRecord
from tuner.controllers.dynamic_max import DynamicMaxGreen
from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.vocabulary import STREETS

PARAMS = {"gmax1": 20, "gmax2": 8, "limit1": 30, "limit2": 8, "step": 5}


def running_max_after(policy, outcomes, phase=0):
    """Feed `outcomes` ('M' max-out, 'G' gap-out) of one phase; the running max after each."""
    seen = []
    for outcome in outcomes:
        policy.green_ended(GreenRecord(phase, 0.0, 1.0, 0.0, outcome == "M", 0.0))
        seen.append(policy.max_green_s(phase, (0.0, 0.0)))
    return seen


def test_steps_up_on_consecutive_max_outs_and_down_on_consecutive_gap_outs():
    policy = DynamicMaxGreen((20.0, 8.0), (30.0, 8.0), step_s=4.0)
    assert policy.max_green_s(0, (0.0, 0.0)) == 20.0  # starts at the max green
    # M: first max-out, no change; M M M: +4 each up to the limit 30 (28 + 4 stops at 30);
    # G after M and M after G leave it; then G G G G: -4 each down to the max green 20
    outcomes = "MMMMGMGGGGG"
    assert running_max_after(policy, outcomes) == [20, 24, 28, 30, 30, 30, 30, 26, 22, 20, 20]


def test_a_limit_below_the_max_green_bounds_from_below():
    policy = DynamicMaxGreen((20.0, 8.0), (12.0, 8.0), step_s=3.0)
    # max-outs cannot lift it above the max green 20; gap-outs lower it to the limit 12
    # (14 - 3 stops at 12); max-outs then raise it back, up to 20 (18 + 3 stops at 20)
    outcomes = "MMGGGGGMMMMM"
    assert running_max_after(policy, outcomes) == [20, 20, 20, 17, 14, 12, 12, 12, 15, 18, 20, 20]


def test_the_first_gap_out_starts_a_streak_and_the_second_steps_down():
    policy = DynamicMaxGreen((20.0, 8.0), (12.0, 8.0), step_s=3.0)
    assert running_max_after(policy, "GG") == [20, 17]


def test_alternating_outcomes_leave_the_running_max():
    policy = DynamicMaxGreen((20.0, 8.0), (30.0, 8.0), step_s=4.0)
    assert running_max_after(policy, "MGMGMG") == [20] * 6


def test_each_phase_keeps_its_own_running_max_and_streak():
    policy = DynamicMaxGreen((20.0, 8.0), (30.0, 16.0), step_s=4.0)
    running_max_after(policy, "M", phase=0)
    assert running_max_after(policy, "MM", phase=1) == [8, 12]
    assert running_max_after(policy, "M", phase=0) == [24]  # phase 0's second max-out in a row
    assert policy.max_green_s(1, (0.0, 0.0)) == 12


def test_the_phase_machine_tells_the_policy_how_each_green_ended():
    controller = dynamic_max.build(PARAMS, TIMING)
    # both detectors always occupied: every green maxes out, so the major running max
    # climbs 20, 20, 25, 30, 30 (the first green's max timer starts at t = 1, when the
    # call is first seen); the minor's limit equals its max green, so it stays at 8
    play(controller, 200, lambda t: Scripted(time_since_detection_s=(0.0, 0.0)))
    major = [g for g in controller.greens if g.phase == 0][:5]
    assert [g.max_green_s for g in major] == [20, 20, 25, 30, 30]
    assert [g.duration_s for g in major] == [21, 20, 25, 30, 30]
    assert {g.max_green_s for g in controller.greens if g.phase == 1} == {8}
    assert all(g.max_out for g in controller.greens)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"step": 9}, r"params.step: 9 s is above limit2 = 8 s; lower the step"),
        ({"limit1": 16, "limit2": 30, "step": 20}, r"params.step: 20 s is above limit1 = 16 s"),
        ({"step": 0}, r"params.step: must be > 0"),
        ({"step": -2}, r"params.step: must be > 0"),
        ({"gmax1": 5}, r"params.gmax1: 5 s is below the min green of 10 s"),
        ({"limit2": 4}, r"params.limit2: 4 s is below the min green of 5 s"),
        ({"limit1": 400}, r"params.limit1: 400 s is above the upper bound UB = 300 s"),
    ],
)
def test_bad_parameters_name_the_field(change, message):
    with pytest.raises(InputError, match=message):
        dynamic_max.build({**PARAMS, **change}, TIMING)


def test_parameters_must_be_exactly_the_five(intersection):
    context = registry.Context(intersection)
    params = {"gmax1": 20, "gmax2": 8, "limit": 30, "step": 5}
    with pytest.raises(InputError, match="dynamic-max takes exactly gmax1, gmax2, limit1, limit2"):
        registry.build("dynamic-max", params, context)


def test_a_step_past_a_bound_stops_at_it_so_any_step_up_to_the_limit_is_valid():
    dynamic_max.validate({**PARAMS, "limit2": 8, "step": 8}, TIMING)  # limit1 - gmax1 = 10


@pytest.mark.sumo
def test_runs_in_sumo_and_serves_both_streets(intersection, profile1):
    params = {"gmax1": 20, "gmax2": 6, "limit1": 40, "limit2": 16, "step": 5}
    # into the peak at +20 %, where short max greens max out
    demand = Demand(profile1, major_scale=1.2, minor_scale=1.2, horizon_s=1800.0)
    run = evaluate(intersection, demand, "dynamic-max", params, seed=2)
    assert all(run.streets[street].served > 50 for street in ("major", "minor"))
    # every green ran under the running max the rule gives after the greens before it
    greens = [
        GreenRecord(
            phase,
            c.start_s,
            c.start_s + c.green(street).green_s,
            c.green(street).max_green_s,
            c.green(street).max_out,
            0.0,
        )
        for c in run.cycles
        for phase, street in enumerate(STREETS)
        if c.green(street).max_green_s is not None
    ]
    replay = DynamicMaxGreen((20, 6), (40, 16), step_s=5)
    for green in greens:
        assert green.max_green_s == replay.max_green_s(green.phase, (0.0, 0.0))
        replay.green_ended(green)
    assert {g.phase for g in greens if g.max_green_s > (20, 6)[g.phase]} == {0, 1}
