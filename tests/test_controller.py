"""The phase machine and the max-green policies, without SUMO."""

import dataclasses

import pytest

from tests.scripted import Scripted, intervals, play
from tuner.controllers.actuated import (
    ActuatedController,
    FixedMaxGreen,
    QueueLengthMaxGreen,
    make_policy,
)
from tuner.controllers.base import GREEN, RED, YELLOW, parse_params
from tuner.errors import InputError
from tuner.site.intersection import Timing

TIMING = Timing(
    min_green_s=(10.0, 5.0), yellow_s=2.0, all_red_s=1.0, gap_s=3.0, max_green_upper_bound_s=300.0
)


def drive(controller, seconds, detections, queues=(0.0, 0.0)):
    """Step once a second. `detections(phase, t)` says whether the phase's detector
    is occupied at t; returns the signal shown from each second on."""
    last_seen = [-1e9, -1e9]
    shown = {0: controller.signal()}
    for t in range(1, seconds + 1):
        for phase in (0, 1):
            if detections(phase, t):
                last_seen[phase] = t
        gaps = [t - seen for seen in last_seen]
        shown[t] = controller.step(float(t), Scripted(gaps, queues))
    return shown


def test_rests_in_green_without_conflicting_call():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    shown = drive(controller, 200, lambda phase, t: False)
    assert all(signal == (GREEN, RED) for signal in shown.values())


def test_gap_out_at_min_green_then_yellow_all_red_and_minor_green():
    controller = ActuatedController(TIMING, FixedMaxGreen((60.0, 15.0)))
    # minor call from t=1, no major traffic: major gaps out as soon as min green (10 s) ends
    shown = drive(controller, 30, lambda phase, t: phase == 1 and t == 1)
    major = intervals(shown, 0)
    assert major[0] == (GREEN, 0, 10)
    assert major[1] == (YELLOW, 10, 12)
    minor = intervals(shown, 1)
    assert minor[0] == (RED, 0, 13)  # yellow 2 s, then all-red 1 s
    assert minor[1][0] == GREEN and minor[1][1] == 13
    assert controller.greens[0].max_out is False


def test_green_extends_within_gap_and_gaps_out_after():
    controller = ActuatedController(TIMING, FixedMaxGreen((60.0, 15.0)))
    # major vehicles every 2 s until t=30 (gap 2 < 3 s keeps extending), minor waiting
    shown = drive(controller, 60, lambda phase, t: (phase == 0 and t <= 30 and t % 2 == 0)
                  or (phase == 1 and t == 1))  # fmt: skip
    major = intervals(shown, 0)
    assert major[0] == (GREEN, 0, 33)  # last detection at 30, gap of 3 s reached at 33
    assert controller.greens[0].max_out is False


def test_max_out_timed_from_the_conflicting_call_not_from_green_start():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    # major detector always occupied; minor call arrives at t=50
    shown = drive(controller, 100, lambda phase, t: phase == 0 or (phase == 1 and t == 50))
    major = intervals(shown, 0)
    assert major[0] == (GREEN, 0, 70)  # 50 + gmax1 20
    assert controller.greens[0].max_out is True
    assert controller.greens[0].max_green_s == 20.0


def test_max_timer_starts_at_green_start_when_a_call_is_waiting():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 8.0)))
    # both detectors always occupied: every green runs to its max from green start
    shown = drive(controller, 100, lambda phase, t: True)
    minor = intervals(shown, 1)
    minor_greens = [i for i in minor if i[0] == GREEN]
    assert minor_greens[0][2] - minor_greens[0][1] == 8
    major_greens = [g for g in controller.greens if g.phase == 0]
    assert [g.duration_s for g in major_greens[1:]] == [20.0] * (len(major_greens) - 1)
    assert all(g.max_out for g in controller.greens)


def test_min_green_is_served_even_when_max_green_is_shorter():
    controller = ActuatedController(TIMING, QueueLengthMaxGreen(1.0, (1.0, 1.0), 300.0))
    drive(controller, 60, lambda phase, t: True)
    for green in controller.greens:
        assert green.duration_s >= TIMING.min_green_s[green.phase]


def test_clearance_intervals_between_every_pair_of_greens():
    controller = ActuatedController(TIMING, FixedMaxGreen((15.0, 10.0)))
    shown = drive(controller, 300, lambda phase, t: t % 3 == 0)
    for phase in (0, 1):
        for state, start, end in intervals(shown, phase)[:-1]:
            if state == YELLOW:
                assert end - start == 2
    # never two greens at once, and 1 s of all red after each yellow
    times = sorted(shown)
    assert all(shown[t] != (GREEN, GREEN) for t in times)
    for t in times[1:]:
        if shown[t - 1] in ((YELLOW, RED), (RED, YELLOW)):
            if shown[t] == (RED, RED):
                assert shown[t + 1] != (RED, RED)


@pytest.mark.parametrize(
    "queues, expected_s",
    [
        ((10.0, 5.0), 55.0),  # 2.5 * 100 / 15 = 16.7 < LB1 = 55 -> lower bound
        ((60.0, 5.0), 2.5 * 3600 / 65),  # 138.46 s, between the bounds
        ((200.0, 0.0), 300.0),  # 2.5 * 40000 / 200 = 500 > UB = 300 -> upper bound
        ((0.0, 0.0), 55.0),  # no queue anywhere: LB
    ],
)
def test_ql_formula_hand_worked(queues, expected_s):
    policy = QueueLengthMaxGreen(beta=2.5, lower_bounds_s=(55.0, 10.0), upper_bound_s=300.0)
    assert policy.max_green_s(0, queues) == pytest.approx(expected_s)


def test_ql_third_phase_only_adds_to_the_denominator():
    policy = QueueLengthMaxGreen(beta=2.0, lower_bounds_s=(0.0, 0.0, 0.0), upper_bound_s=300.0)
    assert policy.max_green_s(1, (10.0, 20.0, 10.0)) == pytest.approx(2.0 * 400 / 40)


def test_ql_max_green_uses_queue_at_end_of_red():
    policy = QueueLengthMaxGreen(beta=2.5, lower_bounds_s=(10.0, 5.0), upper_bound_s=300.0)
    controller = ActuatedController(TIMING, policy)
    drive(controller, 150, lambda phase, t: True, queues=(4.0, 12.0))
    first, second = [g for g in controller.greens if g.phase == 1][:2]
    # first minor green: the major street has had no red yet, so N1 = 0:
    # 2.5 * 12^2 / (12 + 0) = 30 s
    assert first.queue_at_red_end_veh == 12.0
    assert first.max_green_s == pytest.approx(30.0)
    # second: N2 = 12 at the end of the minor red, N1 = 4 from the last major red:
    # 2.5 * 144 / 16 = 22.5 s; both detectors busy, so it runs to its max
    assert second.max_green_s == pytest.approx(22.5)
    assert second.duration_s == pytest.approx(22.5, abs=1.0)
    major = [g for g in controller.greens if g.phase == 0][1]
    assert major.max_green_s == pytest.approx(max(10.0, 2.5 * 16 / 16))


@pytest.mark.parametrize("queue_index, minor_max_greens_s", [
    ("latest", [30.0, 22.5, 11.25]),
    ("paper", [30.0, 30.0, 22.5]),
])  # fmt: skip
def test_eq2_queue_index_picks_the_major_queue_of_this_cycle_or_the_last(queue_index,
                                                                        minor_max_greens_s):
    """Both detectors always busy (every green maxes out), minor queue 12, major queue 4
    until t = 60 and 20 after. beta 2.5, LB (10, 5). Major greens start at 0 (no reading:
    N1 = 0), 47 (N1 = 4) and 86 or 93 (N1 = 20); each minor green follows its cycle's
    major green. Minor max green = 2.5 * 144 / (12 + N1): "latest" reads this cycle's
    N1 (0, 4, 20: 30, 22.5, 11.25 s), "paper" the previous cycle's (0, 0, 4: 30, 30,
    22.5 s). The major max greens read the minor queue of cycle k either way: LB1 10 s
    twice (N1 0 and 4 give 0 and 2.5 * 16 / 16 = 2.5 s), then 2.5 * 400 / 32 = 31.25 s."""
    timing = dataclasses.replace(TIMING, queue_index=queue_index)
    controller = ActuatedController(timing, QueueLengthMaxGreen(2.5, (10.0, 5.0), 300.0))
    play(controller, 200, lambda t: Scripted((0.0, 0.0), (4.0 if t < 60 else 20.0, 12.0)))
    greens = {phase: [g.max_green_s for g in controller.greens if g.phase == phase][:3]
              for phase in (0, 1)}  # fmt: skip
    assert greens[0] == pytest.approx([10.0, 10.0, 31.25])
    assert greens[1] == pytest.approx(minor_max_greens_s)


def test_make_policy_validates_parameters():
    with pytest.raises(InputError, match="lb1.*upper bound"):
        make_policy("ql", {"beta": 2.5, "lb1": 400, "lb2": 10}, TIMING)
    with pytest.raises(InputError, match="gmax1.*below the min green"):
        make_policy("typical", {"gmax1": 5, "gmax2": 15}, TIMING)
    with pytest.raises(InputError, match="unknown controller"):
        make_policy("fixed", {}, TIMING)
    with pytest.raises(InputError, match="takes exactly gmax1, gmax2"):
        make_policy("typical", {"gmax1": 50}, TIMING)
    with pytest.raises(InputError, match="beta"):
        make_policy("ql", {"beta": 0, "lb1": 50, "lb2": 10}, TIMING)
    assert make_policy("typical", {"gmax1": 75, "gmax2": 15}, TIMING) == FixedMaxGreen((75, 15))


def test_parse_params():
    assert parse_params("gmax1=75, gmax2=15") == {"gmax1": 75.0, "gmax2": 15.0}
    for bad in ("gmax1", "gmax1=x", "gmax1=75;gmax2=15"):
        with pytest.raises(InputError, match="--params"):
            parse_params(bad)
