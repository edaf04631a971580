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
