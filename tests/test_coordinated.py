"""Coordinated fixed-time control: the split of a common cycle in a program's
proportions on hand-worked numbers, the greens in whole steps, and the timing
invariants in runs without SUMO: every cycle lasts the common cycle, the coordinated
phase's green starts on the offset in every cycle once in step, no green is shorter
than its min green, the first green's transition; and the parameters per light."""

import pytest

from tests.scripted import Scripted, play
from tuner.controllers import coordinated, fixed_time, lights, registry
from tuner.controllers.base import GREEN
from tuner.errors import InputError
from tuner.site.intersection import Light, Timing

# three green phases, min greens 6/5/8 s, yellow 3 s, all-red 2 s: L = 15 s
TIMING = Timing(
    min_green_s=(6.0, 5.0, 8.0), yellow_s=3.0, all_red_s=2.0, gap_s=3.0,
    max_green_upper_bound_s=300.0,
)  # fmt: skip
LIGHT = Light("J1", TIMING, program_green_s=(30.0, 10.0, 20.0))


def test_greens_fill_the_cycle_in_the_programs_proportions():
    # C - L = 90 - 15 = 75 s over 30 : 10 : 20 -> 37.5, 12.5, 25
    assert coordinated.split_greens_s(90, (30, 10, 20), TIMING) == pytest.approx((37.5, 12.5, 25))
    assert coordinated.shortest_cycle_s(TIMING) == 6 + 5 + 8 + 15
    # at the shortest cycle every green is its min green
    assert coordinated.split_greens_s(34, (30, 10, 20), TIMING) == pytest.approx((6, 5, 8))


def test_a_green_below_its_min_is_raised_and_the_rest_split_again():
    # C - L = 45 - 15 = 30 s over 50 : 2 : 8 -> 25, 1, 4: phases 1 and 2 below their
    # min greens (5, 8), raised; the 30 - 13 = 17 s left go to phase 0
    assert coordinated.split_greens_s(45, (50, 2, 8), TIMING) == pytest.approx((17, 5, 8))
    with pytest.raises(ValueError, match="33 s is below the shortest cycle 34 s"):
        coordinated.split_greens_s(33, (50, 2, 8), TIMING)


def test_a_green_the_second_split_puts_below_its_min_is_raised_in_turn():
    # C - L = 39 - 15 = 24 s over 30 : 2 : 20 -> 13.85, 0.92, 9.23: phase 1 raised to 5;
    # the 19 s left over 30 : 20 -> 11.4, 7.6: phase 2 now below its 8, raised; 11 s left
    assert coordinated.split_greens_s(39, (30, 2, 20), TIMING) == pytest.approx((11, 5, 8))


def test_greens_in_whole_steps_keep_their_sum_the_coordinated_phase_taking_the_rest():
    # 37.5, 12.5, 25 cut to 37, 12, 25 at 1 s steps: the freed second goes to phase 0
    assert coordinated.on_step((37.5, 12.5, 25.0), 1.0, TIMING) == (38.0, 12.0, 25.0)
    assert coordinated.on_step((37.5, 12.5, 25.0), 0.5, TIMING) == (37.5, 12.5, 25.0)
    assert coordinated.on_step((17.3, 5.0, 7.7), 1.0, Timing((5.0, 5.0, 7.5), 3, 2, 3, 300)) == (
        17.0, 5.0, 8.0,
    )  # fmt: skip
    # no green below its min green in half seconds (4.6 -> 5, 7.4 -> 7.5), phase 0 giving
    # back the half second that costs
    half = Timing((5.0, 5.0, 7.5), 3, 2, 3, 300)
    assert coordinated.on_step((18.0, 4.6, 7.4), 0.5, half) == (17.5, 5.0, 7.5)
    # the coordinated phase may end at its min green, not below it
    assert coordinated.on_step((6.0, 5.0, 8.0), 1.0, TIMING) == (6.0, 5.0, 8.0)
    with pytest.raises(ValueError, match="min greens in whole steps of 1 s overfill"):
        coordinated.on_step((6.0, 5.5, 8.5), 1.0, Timing((6.0, 5.5, 8.5), 3, 2, 3, 300))
    with pytest.raises(ValueError, match="of 0.5 s overfill"):  # 5.5, 8.5: phase 0 left 5.5
        coordinated.on_step((6.0, 5.25, 8.25), 0.5, Timing((6.0, 5.25, 8.25), 3, 2, 3, 300))


def green_starts(shown: dict, phase: int) -> list[float]:
    times = sorted(shown)
    return [
        t for prev, t in zip(times, times[1:]) if shown[t][phase] == GREEN != shown[prev][phase]
    ]


@pytest.mark.parametrize("step_s", [1.0, 0.5])
@pytest.mark.parametrize(
    "cycle_s, offset_pct",
    # 63.34 % of 90 s is 57 s: the cycle before yields 5 s into the run, below the
    # coordinated phase's 6 s min green; 75 % (68 s): it yields 16 s in, the first end;
    # 34 s is the shortest cycle, every green at its min
    [(90, 0), (90, 37), (90, 63.34), (90, 75), (64, 99.5), (120, 50), (34, 50)],
)
def test_every_cycle_lasts_the_cycle_and_starts_the_coordinated_green_on_the_offset(
    step_s, cycle_s, offset_pct
):
    params = {"cycle_s": cycle_s, "offset_pct": offset_pct}
    controller = coordinated.build(params, TIMING, LIGHT, step_length_s=step_s)
    busy = Scripted(time_since_detection_s=(0.0,) * 3, queues_veh=(20.0,) * 3)
    shown = play(controller, 12 * cycle_s, lambda t: busy, step_s=step_s)
    offset_s = controller.offset_s
    wanted_s = offset_pct / 100 * cycle_s
    off_by_s = min(abs(offset_s - wanted_s), cycle_s - abs(offset_s - wanted_s))
    assert off_by_s <= step_s / 2  # rounded to a step (99.5 % of 64 s: 63.68, so 0)
    starts = green_starts(shown, 0)
    assert len(starts) >= 10
    assert all((s - offset_s) % cycle_s == pytest.approx(0, abs=1e-9) for s in starts)
    assert [b - a for a, b in zip(starts, starts[1:])] == pytest.approx(
        [cycle_s] * (len(starts) - 1)
    )
    greens = controller.greens
    planned = controller.greens_s
    assert sum(planned) + fixed_time.lost_time_s(TIMING) == pytest.approx(cycle_s)
    for green in greens:
        assert green.duration_s >= TIMING.min_green_s[green.phase] - 1e-9
        assert green.max_out is False
    # the first green runs to its first scheduled end at least its min green in
    first = greens[0]
    assert TIMING.min_green_s[0] <= first.duration_s < TIMING.min_green_s[0] + cycle_s
    assert first.end_s == pytest.approx(starts[0] - cycle_s + planned[0])
    assert first.end_s - cycle_s < TIMING.min_green_s[0]  # the one before came too early
    assert [g.max_green_s for g in greens] == pytest.approx([g.duration_s for g in greens])
    # in step, every green lasts its planned time, phases in order
    assert [g.phase for g in greens[1:7]] == [1, 2, 0, 1, 2, 0]
    assert [g.duration_s for g in greens[1:-1]] == pytest.approx(
        [planned[g.phase] for g in greens[1:-1]]
    )


def test_it_decides_only_at_the_greens_ends():
    # offset 20 % of 90 s = 18 s; greens 38, 12, 25: the first green, from time 0, ends
    # at 18 + 38 = 56 s (the end at 18 - 90 + 38 < 0 is too early)
    controller = coordinated.build(
        {"cycle_s": 90, "offset_pct": 20}, TIMING, LIGHT, step_length_s=1.0
    )
    assert controller.greens_s == (38.0, 12.0, 25.0)
    assert controller.next_decision_s(0.0, Scripted()) == 56.0
    assert controller.next_decision_s(30.0, Scripted()) == 56.0


def test_bad_parameters_are_one_line_naming_the_field(intersection):
    with pytest.raises(InputError) as error:
        coordinated.build({"cycle_s": 90, "offset_pct": 101}, TIMING, LIGHT, step_length_s=1.0)
    assert str(error.value) == (
        "params.offset_pct: 101 is outside the cycle; give 0 to 100 (100 is 0: the next "
        "cycle's start)"
    )
    with pytest.raises(InputError) as error:
        coordinated.build({"cycle_s": 30, "offset_pct": 0}, TIMING, LIGHT, step_length_s=1.0)
    assert str(error.value) == (
        "params.cycle_s: 30 s is below the shortest cycle 34 s of light 'J1' (its min greens "
        "and clearances); raise it"
    )
    with pytest.raises(InputError) as error:  # the paper's site: 10 + 5 + 2 x (2 + 1) s
        coordinated.build(
            {"cycle_s": 20, "offset_pct": 0}, intersection.timing, None, step_length_s=0.5
        )
    assert str(error.value) == (
        "params.cycle_s: 20 s is below the shortest cycle 21 s (its min greens and "
        "clearances); raise it"
    )


def test_the_papers_site_splits_in_proportion_to_its_min_greens(intersection):
    # min greens 10 and 5 s, yellow 2 s, all-red 1 s: C - L = 92 - 6 = 86 s as 2 : 1,
    # 57.33 and 28.67, in half seconds 57.5 and 28.5; an offset of 100 % is 0
    controller = coordinated.build(
        {"cycle_s": 92, "offset_pct": 100}, intersection.timing, None, step_length_s=0.5
    )
    assert controller.greens_s == (57.5, 28.5) and controller.offset_s == 0.0


def test_each_light_has_its_own_offset_where_a_study_shares_the_cycle():
    other = Light("J2", TIMING, program_green_s=(20.0, 20.0, 20.0))
    specs = registry.get("coordinated").parameters
    names = [p.name for p in lights.site_parameters(specs, (LIGHT, other), "network")]
    assert names == ["cycle_s", "J1.offset_pct", "J2.offset_pct"]
    params = {"cycle_s": 80.0, "J1.offset_pct": 10.0, "J2.offset_pct": 60.0}
    assert lights.light_params(params, specs, other) == {"cycle_s": 80.0, "offset_pct": 60.0}


def test_the_search_box_starts_at_the_longest_shortest_cycle_of_the_lights():
    slow = Light("J3", Timing((40.0, 30.0), 4.0, 2.0, 3.0, 300.0), (40.0, 30.0))
    specs = coordinated.fit_ranges(coordinated.PARAMETERS, (LIGHT, slow))
    assert dict((p.name, p.search_range) for p in specs)["cycle_s"] == (82, 180)
    slower = Light("J4", Timing((80.0, 60.0), 4.0, 1.0, 3.0, 300.0), (80.0, 60.0))
    specs = coordinated.fit_ranges(coordinated.PARAMETERS, (LIGHT, slower))
    assert dict((p.name, p.search_range) for p in specs)["cycle_s"] == (150, 210)


# --- actuated inside the pattern ------------------------------------------------------

ALWAYS = Scripted(time_since_detection_s=(0.0,) * 3, queues_veh=(0.0,) * 3)  # always occupied
NEVER = Scripted(time_since_detection_s=(1e9,) * 3, queues_veh=(0.0,) * 3)


def actuated(offset_pct: float = 25.0, cycle_s: float = 90.0, floating: int = 0):
    params = {"cycle_s": cycle_s, "offset_pct": offset_pct, "floating": floating}
    return coordinated.build(params, TIMING, LIGHT, step_length_s=1.0, actuated=True)


def yields(controller) -> list[float]:
    """When each green of the coordinated phase ended (its yield to another phase)."""
    return [g.end_s for g in controller.greens if g.phase == 0]


def assert_never_past_force_off(controller):
    """Every non-coordinated green ends by its force-off, its split's end in its cycle."""
    change_s = TIMING.yellow_s + TIMING.all_red_s
    ends_s = [sum(controller.greens_s[: k + 1]) + k * change_s for k in range(3)]
    for green in controller.greens:
        if green.phase == 0:
            continue
        cycle_start_s = (
            controller.offset_s
            + ((green.start_s - controller.offset_s) // controller.cycle_s) * controller.cycle_s
        )
        assert green.end_s <= cycle_start_s + ends_s[green.phase] + 1e-9
        assert green.duration_s >= TIMING.min_green_s[green.phase] - 1e-9


def test_with_calls_everywhere_it_runs_the_fixed_plan():
    fixed = coordinated.build({"cycle_s": 90, "offset_pct": 25}, TIMING, LIGHT, step_length_s=1.0)
    busy = actuated()
    play(fixed, 900, lambda t: ALWAYS)
    play(busy, 900, lambda t: ALWAYS)
    assert [(g.phase, g.start_s, g.end_s) for g in busy.greens] == [
        (g.phase, g.start_s, g.end_s) for g in fixed.greens
    ]
    assert_never_past_force_off(busy)
    # not gapping at the force-off: a max-out
    assert all(g.max_out for g in busy.greens if g.phase != 0)


def test_without_calls_the_coordinated_phase_rests_in_green():
    controller = actuated()
    play(controller, 900, lambda t: NEVER)
    assert controller.greens == []  # the first green still running
    controller.finish(900.0)
    assert [(g.phase, g.start_s, g.end_s) for g in controller.greens] == [(0, 0.0, 900.0)]


def test_an_uncalled_phase_is_skipped_and_the_next_one_takes_its_time():
    controller = actuated()
    only_phase_2 = Scripted(time_since_detection_s=(0.0, 1e9, 0.0), queues_veh=(0.0,) * 3)
    play(controller, 900, lambda t: only_phase_2)
    phases = [g.phase for g in controller.greens]
    assert 1 not in phases and phases[:6] == [0, 2, 0, 2, 0, 2]
    # phase 2 runs from the coordinated phase's yield point to its own force-off
    planned = controller.greens_s
    for green in controller.greens[1:]:
        if green.phase == 2:
            assert green.duration_s == planned[1] + planned[2] + 5  # phase 1's time and change
    assert_never_past_force_off(controller)
    starts = [g.start_s for g in controller.greens if g.phase == 0][1:]
    assert all((s - controller.offset_s) % 90 == 0 for s in starts)


def test_gap_outs_return_early_to_the_coordinated_phase_which_yields_on_time():
    controller = actuated(offset_pct=25.0)

    def one_car_a_cycle(t: float) -> Scripted:
        # phases 1 and 2 each see one vehicle 10 s into every cycle, then none
        since_s = (t - controller.offset_s - 10) % 90
        return Scripted(time_since_detection_s=(0.0, since_s, since_s), queues_veh=(0.0,) * 3)

    play(controller, 1800, one_car_a_cycle)
    in_step = [g for g in controller.greens if g.start_s > 90]
    for green in in_step:
        if green.phase != 0:  # its min green, then a gap-out
            assert green.duration_s == TIMING.min_green_s[green.phase]
            assert green.max_out is False
    # the coordinated phase still yields at its yield point, every cycle
    yield_s = controller.offset_s + controller.greens_s[0]
    assert all((y - yield_s) % 90 == 0 for y in yields(controller))
    early = [g for g in in_step if g.phase == 0]
    assert early and all(g.duration_s > controller.greens_s[0] for g in early)
    assert_never_past_force_off(controller)


@pytest.mark.parametrize("call_s, served_s", [(45, 50), (46, 90 + 38 + 5)])
def test_a_call_is_served_only_if_its_min_green_ends_by_its_force_off(call_s, served_s):
    controller = actuated(offset_pct=0.0)  # greens 38, 12, 25: phase 1 forced off at 55 s

    def late_call(t: float) -> Scripted:
        # phase 1 sees one vehicle at `call_s`, the coordinated phase resting since its
        # yield point at 38 s: at 45 s its min green (after 5 s of change) ends on its
        # force-off, 55 s, and it is served; at 46 s it would end past it, and waits for
        # the next cycle's yield point
        since_s = t - call_s if t >= call_s else 1e9
        return Scripted(time_since_detection_s=(0.0, since_s, 1e9), queues_veh=(0.0,) * 3)

    play(controller, 400, late_call)
    served = [g for g in controller.greens if g.phase == 1]
    assert [g.start_s for g in served] == [served_s]
    assert_never_past_force_off(controller)
    assert all(y % 90 in (38, call_s) for y in yields(controller))


def test_after_a_long_rest_the_coordinated_phase_yields_on_a_later_cycles_point():
    controller = actuated(offset_pct=25.0)  # offset 22 s: yield points at 60, 150, 240 ...

    def quiet_then_busy(t: float) -> Scripted:
        return ALWAYS if t >= 200 else NEVER

    play(controller, 900, quiet_then_busy)
    first = controller.greens[0]
    assert (first.phase, first.start_s, first.end_s) == (0, 0.0, 240.0)
    assert all((y - 60) % 90 == 0 for y in yields(controller))
    assert all(g.max_out is False for g in controller.greens if g.phase == 0)


def test_a_green_records_its_force_off_as_its_bound():
    controller = actuated(offset_pct=0.0)
    only_phase_2 = Scripted(time_since_detection_s=(0.0, 1e9, 0.0), queues_veh=(0.0,) * 3)
    play(controller, 400, lambda t: only_phase_2)
    phase_2 = [g for g in controller.greens if g.phase == 2]
    # from the yield point (38 s) and a change to the force-off at 85 s, every cycle
    assert [(g.start_s % 90, g.end_s % 90, g.max_green_s) for g in phase_2] == [(43, 85, 42)] * 4


@pytest.mark.parametrize("second_s, phases", [(44.0, [0, 1]), (51.0, [0, 1, 0, 1])])
def test_a_call_is_a_detection_since_the_red_began(second_s, phases):
    controller = actuated(offset_pct=0.0)

    def script(t: float) -> Scripted:
        # phase 1: one vehicle at 20 s (a call), a second in its green (43-48 s, at 44 s:
        # no call) or as its red begins after the yellow (51 s: a call), then none
        seen = [d for d in (20.0, second_s) if d <= t]
        since_s = t - seen[-1] if seen else 1e9
        return Scripted(time_since_detection_s=(0.0, since_s, 1e9), queues_veh=(0.0,) * 3)

    play(controller, 400, script)
    assert [g.phase for g in controller.greens] == phases  # then the coordinated phase rests


def test_a_call_after_the_yield_point_is_served_at_once_if_it_fits():
    controller = actuated(offset_pct=0.0)  # yield point 38 s, phase 2 forced off at 85 s

    def script(t: float) -> Scripted:
        since_s = t - 60 if t >= 60 else 1e9  # phase 2: one vehicle at 60 s
        return Scripted(time_since_detection_s=(0.0, 1e9, since_s), queues_veh=(0.0,) * 3)

    play(controller, 200, script)
    assert [(g.phase, g.start_s, g.end_s) for g in controller.greens] == [(0, 0, 60), (2, 65, 73)]
    assert [g.max_out for g in controller.greens] == [False, False]


def test_a_green_gaps_out_when_its_gap_reaches_the_gap():
    controller = actuated(offset_pct=0.0)

    def script(t: float) -> Scripted:
        # phase 2 called from the start, its vehicles every second until 60 s: the gap
        # reaches 3 s at 63 s
        since_s = 0.0 if t <= 60 else t - 60
        return Scripted(time_since_detection_s=(0.0, 1e9, since_s), queues_veh=(0.0,) * 3)

    play(controller, 120, script)
    phase_2 = [g for g in controller.greens if g.phase == 2]
    assert [(g.start_s, g.end_s, g.max_out) for g in phase_2] == [(43, 63, False)]


def test_gapping_out_on_the_force_off_is_no_max_out():
    controller = actuated(offset_pct=0.0)  # phase 2 from 43 s (phase 1 uncalled) to 85 s

    def script(t: float) -> Scripted:
        # phase 2 always called; in its green a vehicle every second until 82 s: its gap
        # reaches 3 s at 85 s, its force-off
        in_cycle = t % 90
        since_s = 0.0 if in_cycle <= 82 or in_cycle < 43 else in_cycle - 82
        return Scripted(time_since_detection_s=(0.0, 1e9, since_s), queues_veh=(0.0,) * 3)

    play(controller, 400, script)
    phase_2 = [g for g in controller.greens if g.phase == 2]
    assert [(g.end_s % 90, g.max_out) for g in phase_2] == [(85, False)] * 4


def test_a_program_of_short_or_no_greens_still_gives_the_split():
    # greens of 0.5, 0.25 and 0.25 s split 90 s as 2 : 1 : 1 (C - L = 75: 37.5, 18.75,
    # 18.75, in whole seconds 39, 18, 18); a program of zeros, as the min greens 6 : 5 : 8
    short = Light("J5", TIMING, program_green_s=(0.5, 0.25, 0.25))
    none = Light("J6", TIMING, program_green_s=(0.0, 0.0, 0.0))
    params = {"cycle_s": 90, "offset_pct": 0}
    assert coordinated.build(params, TIMING, short, step_length_s=1.0).greens_s == (39, 18, 18)
    assert coordinated.build(params, TIMING, none, step_length_s=1.0).greens_s == (25, 19, 31)


def test_a_floating_force_off_gives_what_a_phase_leaves_to_the_coordinated_phase():
    # phase 1 never called, phase 2 always: with fixed force-offs phase 2 takes phase 1's
    # time (43 to 85 s); floating, its own 25 s (43 to 68 s), and the coordinated phase
    # returns early, at 73 s, still yielding at 38 s of every cycle
    only_phase_2 = Scripted(time_since_detection_s=(0.0, 1e9, 0.0), queues_veh=(0.0,) * 3)
    fixed, floating = actuated(0.0, floating=0), actuated(0.0, floating=1)
    for controller in (fixed, floating):
        play(controller, 400, lambda t: only_phase_2)
    spans = [
        [(g.start_s % 90, g.end_s % 90) for g in c.greens if g.phase == 2]
        for c in (fixed, floating)
    ]
    assert spans == [[(43, 85)] * 4, [(43, 68)] * 4]
    assert [g.start_s % 90 for g in floating.greens if g.phase == 0][1:] == [73] * 4
    assert all(y % 90 == 38 for y in yields(floating))
    assert all(g.max_out for g in floating.greens if g.phase == 2)
    with pytest.raises(InputError, match=r"^params.floating: 0.5; give 0 \(fixed\) or 1"):
        actuated(0.0, floating=0.5)
