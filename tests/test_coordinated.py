"""Coordinated fixed-time control: the split of a common cycle in a program's
proportions on hand-worked numbers, the greens in whole steps, and the timing
invariants in runs without SUMO: every cycle lasts the common cycle, the coordinated
phase's green starts on the offset in every cycle once in step, no green is shorter
than its min green, the first green's transition; and the parameters per light."""

import pytest

from tests.scripted import Scripted, play
from tuner.controllers import coordinated, lights, registry
from tuner.controllers.base import GREEN
from tuner.errors import InputError
from tuner.site.intersection import Light, Timing

# three green phases, min greens 5/5/8 s, yellow 3 s, all-red 2 s: L = 15 s
TIMING = Timing(
    min_green_s=(5.0, 5.0, 8.0), yellow_s=3.0, all_red_s=2.0, gap_s=3.0,
    max_green_upper_bound_s=300.0,
)  # fmt: skip
LIGHT = Light("J1", TIMING, program_green_s=(30.0, 10.0, 20.0))


def test_greens_fill_the_cycle_in_the_programs_proportions():
    # C - L = 90 - 15 = 75 s over 30 : 10 : 20 -> 37.5, 12.5, 25
    assert coordinated.split_greens_s(90, (30, 10, 20), TIMING) == pytest.approx((37.5, 12.5, 25))
    assert coordinated.shortest_cycle_s(TIMING) == 5 + 5 + 8 + 15


def test_a_green_below_its_min_is_raised_and_the_rest_split_again():
    # C - L = 45 - 15 = 30 s over 50 : 2 : 8 -> 25, 1, 4: phases 1 and 2 below their
    # min greens (5, 8), raised; the 30 - 13 = 17 s left go to phase 0
    assert coordinated.split_greens_s(45, (50, 2, 8), TIMING) == pytest.approx((17, 5, 8))
    with pytest.raises(ValueError, match="32 s is below the shortest cycle 33 s"):
        coordinated.split_greens_s(32, (50, 2, 8), TIMING)


def test_greens_in_whole_steps_keep_their_sum_the_coordinated_phase_taking_the_rest():
    # 37.5, 12.5, 25 cut to 37, 12, 25 at 1 s steps: the freed second goes to phase 0
    assert coordinated.on_step((37.5, 12.5, 25.0), 1.0, TIMING) == (38.0, 12.0, 25.0)
    assert coordinated.on_step((37.5, 12.5, 25.0), 0.5, TIMING) == (37.5, 12.5, 25.0)
    assert coordinated.on_step((17.3, 5.0, 7.7), 1.0, Timing((5.0, 5.0, 7.5), 3, 2, 3, 300)) == (
        17.0, 5.0, 8.0,
    )  # fmt: skip


def green_starts(shown: dict, phase: int) -> list[float]:
    times = sorted(shown)
    return [
        t for prev, t in zip(times, times[1:]) if shown[t][phase] == GREEN != shown[prev][phase]
    ]


@pytest.mark.parametrize("step_s", [1.0, 0.5])
@pytest.mark.parametrize("cycle_s, offset_pct", [(90, 0), (90, 37), (64, 99.5), (120, 50)])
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
    assert sum(planned) + coordinated.clearance_s(TIMING) == pytest.approx(cycle_s)
    for green in greens:
        assert green.duration_s >= TIMING.min_green_s[green.phase] - 1e-9
        assert green.max_out is False
    # the first green runs to its first scheduled end at least its min green in
    first = greens[0]
    assert TIMING.min_green_s[0] <= first.duration_s < TIMING.min_green_s[0] + cycle_s
    assert first.end_s == pytest.approx(starts[0] - cycle_s + planned[0])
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


def test_bad_parameters_are_one_line_naming_the_field():
    with pytest.raises(InputError, match=r"^params.offset_pct: 101 is outside the cycle"):
        coordinated.build({"cycle_s": 90, "offset_pct": 101}, TIMING, LIGHT, step_length_s=1.0)
    with pytest.raises(
        InputError, match=r"^params.cycle_s: 30 s is below the shortest cycle 33 s of light 'J1'"
    ):
        coordinated.build({"cycle_s": 30, "offset_pct": 0}, TIMING, LIGHT, step_length_s=1.0)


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


# --- actuated inside the pattern ------------------------------------------------------

ALWAYS = Scripted(time_since_detection_s=(0.0,) * 3, queues_veh=(0.0,) * 3)  # always occupied
NEVER = Scripted(time_since_detection_s=(1e9,) * 3, queues_veh=(0.0,) * 3)


def actuated(offset_pct: float = 25.0, cycle_s: float = 90.0):
    params = {"cycle_s": cycle_s, "offset_pct": offset_pct}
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


def test_a_call_too_late_for_a_min_green_before_its_force_off_waits_a_cycle():
    controller = actuated(offset_pct=0.0)  # greens 38, 12, 25: phase 1 forced off at 55 s

    def late_call(t: float) -> Scripted:
        # phase 1 sees a vehicle 50 s into every cycle: too late for its 5 s min green
        # after 5 s of change (50 + 5 + 5 > 55), so it is served in the next cycle
        since_s = (t - 50) % 90 if t >= 50 else 1e9
        return Scripted(time_since_detection_s=(0.0, since_s, 1e9), queues_veh=(0.0,) * 3)

    play(controller, 900, late_call)
    served = [g for g in controller.greens if g.phase == 1]
    assert served and all(g.start_s % 90 == 38 + 5 for g in served)  # at the yield point
    assert_never_past_force_off(controller)
    assert all(y % 90 == 38 for y in yields(controller))  # on its yield point, every cycle
