"""The phase machine and the max-green policies, without SUMO."""

import dataclasses
import re

import pytest

from tests.scripted import (
    TIMING,
    Scripted,
    detected,
    intervals,
    play,
    play_skipping,
    random_world,
)
from tuner.controllers.actuated import (
    ActuatedController,
    FixedMaxGreen,
    MaxGreenPolicy,
    QueueLengthMaxGreen,
    fixed_max_green,
    queue_length_max_green,
)
from tuner.controllers.base import GREEN, RED, YELLOW, parse_params
from tuner.controllers.dynamic_max import DynamicMaxGreen
from tuner.controllers.fixed_time import FixedTimeController
from tuner.controllers.max_pressure import MaxPressureController
from tuner.controllers.sotl import SotlController
from tuner.errors import InputError
from tuner.site.intersection import Timing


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


def greens(controller) -> list[tuple]:
    """(phase, start, end, max-out) of each green the controller showed."""
    return [(g.phase, g.start_s, g.end_s, g.max_out) for g in controller.greens]


def test_a_controller_started_late_times_its_first_green_from_its_start():
    controller = ActuatedController(TIMING, FixedMaxGreen((60.0, 15.0)), start_s=100.0)
    for t in range(101, 115):  # the minor detector busy throughout, the major one idle
        controller.step(float(t), Scripted((1e9, 0.0)))
    # the major's min green of 10 s runs from 100, so it gaps out at 110
    assert greens(controller) == [(0, 100.0, 110.0, False)]


def test_a_detection_at_the_instant_the_red_began_is_a_call():
    controller = ActuatedController(TIMING, FixedMaxGreen((60.0, 15.0)))
    # the minor's red began at 0 and its loop saw a vehicle at 0, never again: a call,
    # so the major gaps out at its min green
    play(controller, 20, detected([], [0.0]))
    assert greens(controller)[0] == (0, 0.0, 10.0, False)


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
    shown = drive(
        controller,
        60,
        lambda phase, t: (phase == 0 and t <= 30 and t % 2 == 0) or (phase == 1 and t == 1),
    )
    major = intervals(shown, 0)
    assert major[0] == (GREEN, 0, 33)  # last detection at 30, gap of 3 s reached at 33
    assert controller.greens[0].max_out is False


def test_max_out_timed_from_the_conflicting_call_not_from_green_start():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    # major detector always occupied; minor call arrives at t=50
    shown = drive(controller, 200, lambda phase, t: phase == 0 or (phase == 1 and t == 50))
    major = intervals(shown, 0)
    assert major[0] == (GREEN, 0, 70)  # 50 + gmax1 20
    assert controller.greens[0].max_out is True
    assert controller.greens[0].max_green_s == 20.0
    # the minor green (73) gaps out at its min green (78); the minor vehicle seen at 50
    # was served by it, so the major green from 81 rests to the end with its detector busy
    controller.finish(200.0)
    assert greens(controller) == [(0, 0, 70, True), (1, 73, 78, False), (0, 81, 200, False)]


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


def test_locking_call_memory_counts_only_detections_during_the_red():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    # minor vehicles at 1 (minor red: a call) and 15 (minor's own green: no call);
    # major vehicle at 40 (major red: a call); minor vehicle at 70 (minor red: a call)
    play(controller, 120, detected([40], [1, 15, 70]))
    controller.finish(120.0)
    assert greens(controller) == [
        (0, 0, 10, False),  # the call from 1: gap-out at the min green, clearance 10-13
        (1, 13, 40, False),  # rests past its min (18) and max (28) until the major call at 40
        (0, 43, 70, False),  # the minor vehicle at 15 left no call: rests until 70
        (1, 73, 120, False),  # the major vehicle at 40 left no call either: rests to the end
    ]


def test_rest_in_green_until_a_call_then_gap_out_or_max_out_from_that_call():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    # major vehicles at 2 and 4 only; minor vehicles at 60, then every 2 s from 64
    # (each within the 3 s gap of the one before); a major call at 90
    shown = play(controller, 110, detected([2, 4, 90], [60, *range(64, 111, 2)]))
    # no conflicting call: the major green outlasts its gap (7), min (10) and max (20)
    assert all(shown[t] == (GREEN, RED) for t in range(60))
    assert greens(controller) == [
        (0, 0, 60, False),  # gaps out the moment the minor call arrives
        # the minor green keeps extending and rests past its max (63 + 15 = 78) with no
        # call; the major call at 90 starts the max timer: a max-out at 90 + 15
        (1, 63, 105, True),
    ]


def test_half_second_steps_keep_every_interval_exact():
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    major = [14.0, *[26.0 + k / 2 for k in range(73)]]  # at 14, then every step from 26
    minor = [0.5, *range(14, 21), 30.5]  # a call at 0.5, vehicles 14-20 s, a call at 30.5
    shown = play(controller, 62, detected(major, minor), step_s=0.5)
    assert greens(controller) == [
        (0, 0.0, 10.0, False),  # min green 10 s: the minor call waits from 0.5
        (1, 13.0, 23.0, False),  # gap 3 s after the last minor vehicle at 20
        (0, 26.0, 50.5, True),  # max green 20 s from the minor call at 30.5
        (1, 53.5, 58.5, False),  # min green 5 s, the call from 30.5 served
    ]
    # yellow 2 s and all-red 1 s after each green; the last interval runs past the end
    assert intervals(shown, 0)[:-1] == [
        (GREEN, 0, 10),
        (YELLOW, 10, 12),
        (RED, 12, 26),
        (GREEN, 26, 50.5),
        (YELLOW, 50.5, 52.5),
        (RED, 52.5, 61.5),
    ]
    assert intervals(shown, 1)[:-1] == [
        (RED, 0, 13),
        (GREEN, 13, 23),
        (YELLOW, 23, 25),
        (RED, 25, 53.5),
        (GREEN, 53.5, 58.5),
        (YELLOW, 58.5, 60.5),
    ]


def test_an_uncalled_phase_is_skipped_for_the_next_called_one():
    timing = Timing((10.0, 5.0, 5.0), 2.0, 1.0, 3.0, 300.0)
    controller = ActuatedController(timing, FixedMaxGreen((20.0, 15.0, 15.0)))
    # phase 2 is called at 1, phase 1 at 20; phase 0 never
    play(controller, 40, detected([], [20], [1]))
    controller.finish(40.0)
    assert greens(controller) == [
        (0, 0, 10, False),  # then phase 1, uncalled, is skipped
        (2, 13, 20, False),  # rests past its min until the call at 20; phase 0 is skipped
        (1, 23, 40, False),
    ]


def test_the_next_phase_is_chosen_when_the_green_ends_and_shown_through_the_change():
    timing = Timing((10.0, 5.0, 5.0), 2.0, 1.0, 3.0, 300.0)
    controller = ActuatedController(timing, FixedMaxGreen((20.0, 15.0, 15.0)))
    assert (controller.phase, controller.upcoming_phase) == (0, None)  # a green
    # phase 2 is called at 1; phase 1 only at 11, in phase 0's yellow (10-12): too
    # late, the green chose phase 2 when it ended (NTCIP 1202's phase next)
    shown = play(controller, 14, detected([], [11], [1]))
    assert (controller.phase, controller.upcoming_phase) == (2, None)
    assert shown[13.0] == (RED, RED, GREEN)
    controller = ActuatedController(timing, FixedMaxGreen((20.0, 15.0, 15.0)))
    play(controller, 11, detected([], [11], [1]))
    assert (controller.phase, controller.upcoming_phase) == (0, 2)  # in its yellow


@pytest.mark.parametrize(
    "last_major_s, end_s, max_out",
    [
        (26, 29, False),  # gap-out (26 + 3) before the max-out at 30
        # gap-out and max-out on the same step: recorded as a max-out, the rule as it
        # stands (the max timer is tested first). Both of NEMA's reasons to end a
        # green hold here, the passage (gap) timer's and the max timer's.
        (27, 30, True),
        (28, 30, True),  # max-out (minor call at 10 + 20) before the gap-out at 31
    ],
)
def test_gap_out_and_max_out_on_one_step_is_a_max_out(last_major_s, end_s, max_out):
    controller = ActuatedController(TIMING, FixedMaxGreen((20.0, 15.0)))
    play(controller, 32, detected(range(last_major_s + 1), [10]))
    assert greens(controller)[0] == (0, 0, end_s, max_out)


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


def test_ql_formula_for_an_estimated_queue_below_one_vehicle():
    # an estimator's queue may be fractional: 30 * 0.5^2 / 0.5 = 15 s, above LB = 5
    policy = QueueLengthMaxGreen(beta=30.0, lower_bounds_s=(5.0, 5.0), upper_bound_s=300.0)
    assert policy.max_green_s(0, (0.5, 0.0)) == pytest.approx(15.0)
    # no queue at all: the fraction is 0, so the max green is LB (here 0)
    unbounded = QueueLengthMaxGreen(beta=30.0, lower_bounds_s=(0.0, 0.0), upper_bound_s=300.0)
    assert unbounded.max_green_s(0, (0.0, 0.0)) == 0.0


def test_ql_third_phase_only_adds_to_the_denominator():
    policy = QueueLengthMaxGreen(beta=2.0, lower_bounds_s=(0.0, 0.0, 0.0), upper_bound_s=300.0)
    assert policy.max_green_s(1, (10.0, 20.0, 10.0)) == pytest.approx(2.0 * 400 / 40)


@pytest.mark.parametrize(
    "phase, expected_s",
    [
        (0, 14.4),  # 2.5 * 12^2 / (12 + 3 + 8 + 2) = 360 / 25, above LB1 = 10
        (1, 6.0),  # 2.5 * 9 / 25 = 0.9, below LB2 = 6 -> LB2
        (2, 10.0),  # 2.5 * 64 / 25 = 6.4, below LB3 = 10 -> LB3
        (3, 4.0),  # 2.5 * 4 / 25 = 0.4 -> LB4 = 4
    ],
)
def test_ql_on_four_phases_puts_every_other_phases_queue_in_the_denominator(phase, expected_s):
    policy = QueueLengthMaxGreen(2.5, (10.0, 6.0, 10.0, 4.0), upper_bound_s=120.0)
    assert policy.max_green_s(phase, (12.0, 3.0, 8.0, 2.0)) == pytest.approx(expected_s)
    # one long queue and three empty ones: all of beta * N, capped at UB = 120 s
    assert policy.max_green_s(0, (60.0, 0.0, 0.0, 0.0)) == 120.0
    assert policy.max_green_s(0, (40.0, 0.0, 0.0, 0.0)) == pytest.approx(100.0)


def test_each_phase_has_its_own_max_green_or_lower_bound():
    timing = Timing((5.0,) * 4, 3.0, 0.0, 3.0, 120.0)
    params = {"beta": 2.5, "lb1": 20, "lb2": 6, "lb3": 20, "lb4": 7}
    assert queue_length_max_green(params, timing) == QueueLengthMaxGreen(2.5, (20, 6, 20, 7), 120.0)
    params = {"gmax1": 30, "gmax2": 10, "gmax3": 40, "gmax4": 8}
    assert fixed_max_green(params, timing) == FixedMaxGreen((30, 10, 40, 8))
    with pytest.raises(InputError, match="^params.lb4: 4 s is below the min green of 5 s"):
        queue_length_max_green({"beta": 2.5, "lb1": 20, "lb2": 6, "lb3": 20, "lb4": 4}, timing)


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


class Heard(MaxGreenPolicy):
    """A policy that notes the queues it is given."""

    def __init__(self, policy: MaxGreenPolicy):
        self.policy, self.queues_veh = policy, []

    def max_green_s(self, phase, queues_veh):
        self.queues_veh.append((phase, tuple(queues_veh)))
        return self.policy.max_green_s(phase, queues_veh)


def test_ql_queue_is_the_one_at_the_end_of_the_red_as_it_grows():
    policy = Heard(QueueLengthMaxGreen(beta=2.5, lower_bounds_s=(10.0, 5.0), upper_bound_s=300.0))
    controller = ActuatedController(TIMING, policy)
    queues_veh = [0, 0]

    def growing_queues(t):
        """One vehicle joins a phase's queue in every second its signal is not
        green (the signal shown over the second before t); its green empties it."""
        for phase, state in enumerate(controller.signal()):
            queues_veh[phase] = 0 if state == GREEN else queues_veh[phase] + 1
        return tuple(queues_veh)

    # minor call at 1: major gaps out at 10, minor green 13; major call at 14: minor
    # gaps out at 18, major green 21; minor call at 22: major gaps out at 31, minor
    # green 34, resting to the end
    play(controller, 40, detected([14], [1, 22], queues=growing_queues))
    controller.finish(40.0)
    assert [(g.phase, g.start_s, g.end_s) for g in controller.greens] == [
        (0, 0, 10),
        (1, 13, 18),
        (0, 21, 31),
        (1, 34, 40),
    ]
    # each green's own queue is counted when its red ends: minor not green 0-13
    # (13 veh), major 10-21 (11 veh), minor 18-34 (16 veh; 2 when its red began at 20)
    assert [g.queue_at_red_end_veh for g in controller.greens] == [0, 13, 11, 16]
    assert policy.queues_veh == [(0, (0, 0)), (1, (0, 13)), (0, (11, 13)), (1, (11, 16))]
    # Eqs. 1-2: max(LB_i, min(UB, 2.5 N_i^2 / (N_i + N_j)))
    assert [g.max_green_s for g in controller.greens] == pytest.approx(
        [
            10.0,  # no queue yet: LB1
            2.5 * 13**2 / (13 + 0),  # 32.5 s
            max(10.0, 2.5 * 11**2 / (11 + 13)),  # 12.6 s
            2.5 * 16**2 / (16 + 11),  # 23.7 s
        ]
    )


@pytest.mark.parametrize(
    "queue_index, minor_max_greens_s",
    [
        ("latest", [30.0, 22.5, 11.25]),
        ("paper", [30.0, 30.0, 22.5]),
    ],
)
def test_eq2_queue_index_picks_the_major_queue_of_this_cycle_or_the_last(
    queue_index, minor_max_greens_s
):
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
    greens = {
        phase: [g.max_green_s for g in controller.greens if g.phase == phase][:3]
        for phase in (0, 1)
    }
    assert greens[0] == pytest.approx([10.0, 10.0, 31.25])
    assert greens[1] == pytest.approx(minor_max_greens_s)


def test_the_policies_validate_their_parameters():
    with pytest.raises(InputError, match="lb1.*upper bound"):
        queue_length_max_green({"beta": 2.5, "lb1": 400, "lb2": 10}, TIMING)
    with pytest.raises(InputError, match="gmax1.*below the min green"):
        fixed_max_green({"gmax1": 5, "gmax2": 15}, TIMING)
    with pytest.raises(InputError, match="gmax2.*upper bound"):
        fixed_max_green({"gmax1": 75, "gmax2": 301}, TIMING)
    with pytest.raises(InputError, match="^params.beta: must be > 0, got 0$"):
        queue_length_max_green({"beta": 0, "lb1": 50, "lb2": 10}, TIMING)
    assert fixed_max_green({"gmax1": 75, "gmax2": 15}, TIMING) == FixedMaxGreen((75, 15))
    # a max green equal to UB (300 s) is allowed; beta reaches the QL policy
    assert fixed_max_green({"gmax1": 300, "gmax2": 15}, TIMING) == FixedMaxGreen((300, 15))
    assert queue_length_max_green({"beta": 2.5, "lb1": 50, "lb2": 10}, TIMING) == (
        QueueLengthMaxGreen(2.5, (50, 10), 300.0)
    )


def test_parse_params():
    assert parse_params("gmax1=75, gmax2=15") == {"gmax1": 75.0, "gmax2": 15.0}
    for bad in ("gmax1", "gmax1=x", "gmax1=75;gmax2=15"):
        with pytest.raises(InputError, match="--params"):
            parse_params(bad)
    expected = (
        "--params: cannot read 'gmax1'; write name=value pairs separated by commas, "
        "e.g. gmax1=75,gmax2=15"
    )
    with pytest.raises(InputError, match=f"^{re.escape(expected)}$"):
        parse_params("gmax1, gmax2=15")


def test_eq2_as_printed_counts_a_phase_not_served_yet_as_no_queue():
    """Three phases, queue_index "paper": phase 1 is never called, so phase 2 follows
    phase 0 in the first cycle. Its Eq. 2 reads phase 1's count before the latest,
    which does not exist yet: 0 veh, so 2.5 x 12^2 / (12 + 0 + 0) = 30 s."""
    timing = Timing((10.0, 5.0, 5.0), 2.0, 1.0, 3.0, 300.0, queue_index="paper")
    controller = ActuatedController(timing, QueueLengthMaxGreen(2.5, (10.0, 5.0, 5.0), 300.0))
    play(controller, 40, detected([], [], [1], queues=lambda t: (0.0, 0.0, 12.0)))
    controller.finish(40.0)
    assert [(g.phase, g.start_s, g.max_green_s) for g in controller.greens] == [
        (0, 0.0, 10.0),
        (2, 13.0, 30.0),
    ]


def _every_controller(timing):
    """One of each controller family on `timing`, fresh each call."""
    n = len(timing.min_green_s)
    return {
        "typical": lambda: ActuatedController(timing, FixedMaxGreen((40.0, 15.0, 30.0, 12.0)[:n])),
        "ql": lambda: ActuatedController(
            timing, QueueLengthMaxGreen(3.0, (20.0, 8.0, 15.0, 6.0)[:n], 300.0)
        ),
        "dynamic-max": lambda: ActuatedController(
            timing, DynamicMaxGreen((20.0, 6.0, 15.0, 6.0)[:n], (60.0, 30.0, 45.0, 20.0)[:n], 2.0)
        ),
        "max-pressure": lambda: MaxPressureController(timing, 5.0, 1.0),
        "fixed": lambda: FixedTimeController(
            timing, [(30.0, 12.0, 20.0, 9.0)[:n], (25.0, 20.0, 15.0, 10.0)[:n]], 600.0
        ),
        "sotl": lambda: SotlController(timing, 40.0, 30.0, 3.0),
    }


FOUR_PHASES = Timing(
    min_green_s=(10.0, 5.0, 8.0, 5.0),
    yellow_s=3.0,
    all_red_s=2.0,
    gap_s=3.0,
    max_green_upper_bound_s=300.0,
)


@pytest.mark.parametrize("timing", [TIMING, FOUR_PHASES], ids=["two phases", "four phases"])
@pytest.mark.parametrize("step_s", [1.0, 0.5])
@pytest.mark.parametrize("name", list(_every_controller(TIMING)))
def test_stepping_only_at_next_decision_changes_nothing(name, step_s, timing):
    # the simulation loop skips the steps before a controller's next_decision_s: in busy
    # random traffic that must give the very signals and greens of stepping every step
    make = _every_controller(timing)[name]
    script = random_world(7, len(timing.min_green_s), 1800.0)
    every, skipping = make(), make()
    shown = play(every, 1800.0, script, step_s)
    shown_skipping, asked = play_skipping(skipping, 1800.0, script, step_s)
    assert shown_skipping == shown
    assert skipping.greens == every.greens and len(every.greens) > 40
    if name != "sotl":  # SOTL's kappa counts every step
        assert len(asked) < 0.9 * len(shown)


def test_yellow_and_all_red_are_left_alone_until_they_end():
    # the simulation loop need not step a controller in its yellow or all-red: from
    # any step in one, the next decision is its end
    controller = ActuatedController(TIMING, FixedMaxGreen((60.0, 15.0)))
    script = detected([], [1.0])  # a minor call at 1 s: the major gaps out at 10 s
    play(controller, 10, script)
    assert controller.signal() == (YELLOW, RED)
    assert controller.next_decision_s(10.0, script(10.0)) == 12.0  # 10 + 2 s of yellow
    assert controller.step(11.0, script(11.0)) == (YELLOW, RED)
    assert controller.next_decision_s(11.0, script(11.0)) == 12.0
    assert controller.step(12.0, script(12.0)) == (RED, RED)
    assert controller.next_decision_s(12.0, script(12.0)) == 13.0  # 12 + 1 s of all-red
    assert controller.step(13.0, script(13.0)) == (RED, GREEN)


def test_an_actuated_green_with_a_call_is_left_alone_until_min_green_gap_or_max():
    controller = ActuatedController(TIMING, FixedMaxGreen((40.0, 15.0)))
    # a minor call at 2 s, the major loop busy until 20 s, then quiet
    controller.step(2.0, Scripted((0.0, 0.0)))
    assert controller.next_decision_s(2.0, Scripted((0.0, 0.0))) == 10.0  # min green
    assert controller.next_decision_s(12.0, Scripted((0.0, 5.0))) == 15.0  # gap clock at 0
    assert controller.next_decision_s(12.0, Scripted((2.5, 5.0))) == 12.5  # 0.5 s left
    assert controller.next_decision_s(41.0, Scripted((0.0, 5.0))) == 42.0  # max-out, 2 + 40
    # no call yet: the green rests until a vehicle can reach the minor loop (7.5 s away
    # at the earliest), or, with no such bound, any step may bring one
    fresh = ActuatedController(TIMING, FixedMaxGreen((40.0, 15.0)))
    fresh.step(1.0, Scripted())
    assert fresh.next_decision_s(1.0, Scripted(detection_in_s=(0.0, 7.5))) == 8.5
    assert fresh.next_decision_s(1.0, Scripted()) == 1.0
