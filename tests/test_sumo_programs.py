"""SUMO's own programs at the subject signal: their parameters without SUMO, and
short SUMO runs whose greens keep to the program SUMO was given."""

import math
import re
import statistics
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from tests.scripted import TIMING
from tuner.controllers import registry
from tuner.controllers.sumo_programs import ACTUATED as SUMO_ACTUATED
from tuner.controllers.sumo_programs import DELAY_BASED as SUMO_DELAY_BASED
from tuner.controllers.sumo_programs import SumoProgram, actuated_with_max_greens, make_program
from tuner.errors import InputError
from tuner.simulation import loop
from tuner.simulation.evaluation import evaluate
from tuner.simulation.network import SUBJECT_TLS, build_scenario, program_additional, subject_signal
from tuner.site.demand import Demand
from tuner.site.intersection import Timing
from tuner.site.signal import GreenPhase, Signal

ACTUATED = {"gmax1": 20, "gmax2": 8, "max_gap_s": 3.0, "detector_gap_s": 2.0, "passing_time_s": 1.9}
DELAY_BASED = {"gmax1": 20, "gmax2": 8, "detector_range_m": 100.0, "min_time_loss_s": 1.0}
PROGRAMS = {"sumo-actuated": ACTUATED, "sumo-delay-based": DELAY_BASED}
TYPES = {"sumo-actuated": SUMO_ACTUATED, "sumo-delay-based": SUMO_DELAY_BASED}
# The paper's subject signal as its built network has it: link 0 the minor street, link 1
# the major one (test_sumo_net reads it so).
PAPER_SIGNAL = Signal(
    "C",
    2,
    (
        GreenPhase("major", (1,), (), ("major_approach_0",), 10.0),
        GreenPhase("minor", (0,), (), ("minor_approach_0",), 5.0),
    ),
)


@pytest.mark.parametrize(
    "controller, change, message",
    [
        (
            "sumo-actuated",
            {"gmax1": 9},
            "params.gmax1: 9 s is below the min green of 10 s; raise it",
        ),
        (
            "sumo-delay-based",
            {"gmax2": 301},
            "params.gmax2: 301 s is above the upper bound UB = 300 s; lower it",
        ),
        ("sumo-actuated", {"max_gap_s": 0}, "params.max_gap_s: must be > 0, got 0"),
        ("sumo-actuated", {"detector_gap_s": -1}, "params.detector_gap_s: must be >= 0, got -1"),
        (
            "sumo-actuated",
            {"passing_time_s": math.nan},
            "params.passing_time_s: must be a finite number, got nan",
        ),
        (
            "sumo-delay-based",
            {"detector_range_m": 0},
            "params.detector_range_m: must be > 0, got 0",
        ),
        (
            "sumo-delay-based",
            {"min_time_loss_s": -0.5},
            "params.min_time_loss_s: must be >= 0, got -0.5",
        ),
        (
            "sumo-delay-based",
            {"max_gap_s": 3},
            "params: sumo-delay-based takes exactly gmax1, gmax2, detector_range_m, "
            "min_time_loss_s;"
            " got gmax1, gmax2, detector_range_m, min_time_loss_s, max_gap_s",
        ),
    ],
)
def test_bad_parameters_are_one_line_errors_naming_the_field(
    controller, change, message, intersection
):
    params = {**PROGRAMS[controller], **change}
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        registry.build(controller, params, registry.Context(intersection))


def test_no_parameters_are_named_as_none_and_a_max_green_may_equal_the_upper_bound(intersection):
    expected = (
        "params: sumo-actuated takes exactly gmax1, gmax2, max_gap_s, detector_gap_s, "
        "passing_time_s; got none"
    )
    with pytest.raises(InputError, match=f"^{re.escape(expected)}$"):
        registry.build("sumo-actuated", {}, registry.Context(intersection))
    at_upper_bound = {**ACTUATED, "gmax1": 300}  # UB = 300 s
    program = make_program(SUMO_ACTUATED, at_upper_bound, TIMING, "sumo-actuated")
    assert program.max_greens_s == (300.0, 8.0)


def test_the_registry_loads_each_program_under_its_name_and_sumo_type(intersection):
    for controller, params in PROGRAMS.items():
        program = registry.build(controller, params, registry.Context(intersection))
        assert (program.program_id, program.sumo_type) == (controller, TYPES[controller].sumo_type)
    assert {c.sumo_program for c in registry.CONTROLLERS.values()} == {None, *TYPES.values()}


@pytest.mark.parametrize("controller", PROGRAMS)
def test_the_default_search_ranges_hold_valid_programs(controller, intersection):
    parameters = TYPES[controller].parameters
    for corner in (0, 1):
        params = {p.name: p.search_range[corner] for p in parameters}
        make_program(TYPES[controller], params, intersection.timing, controller)
    for p in parameters:
        assert p.search_range[0] < p.search_range[1]
        assert p.default is None or p.search_range[0] <= p.default <= p.search_range[1]


def test_the_program_cycles_green_yellow_all_red_for_each_street():
    phases = make_program(SUMO_ACTUATED, ACTUATED, TIMING, "sumo-actuated").phases()
    assert [(p.phase, p.interval, p.duration_s, p.min_s, p.max_s) for p in phases] == [
        (0, "G", 10.0, 10.0, 20.0),
        (0, "y", 2.0, None, None),
        (0, "r", 1.0, None, None),
        (1, "G", 5.0, 5.0, 8.0),
        (1, "y", 2.0, None, None),
        (1, "r", 1.0, None, None),
    ]
    no_all_red = Timing((10.0, 5.0), 2.0, 0.0, 3.0, 300.0)
    phases = make_program(SUMO_ACTUATED, ACTUATED, no_all_red, "sumo-actuated").phases()
    assert [p.interval for p in phases] == ["G", "y", "G", "y"]


def test_each_change_leads_to_the_next_phase_in_turn():
    three = Timing((10.0, 5.0, 5.0), 2.0, 1.0, 3.0, 300.0)
    params = ACTUATED | {"gmax3": 8.0}
    phases = make_program(SUMO_ACTUATED, params, three, "sumo-actuated").phases()
    assert [(p.phase, p.interval, p.upcoming) for p in phases] == [
        (0, "G", None),
        (0, "y", 1),
        (0, "r", 1),
        (1, "G", None),
        (1, "y", 2),
        (1, "r", 2),
        (2, "G", None),
        (2, "y", 0),
        (2, "r", 0),
    ]


def test_typical_control_for_sumo_gui_is_sumo_actuated_with_its_max_greens_and_gap():
    # what sumo-gui runs for typical control (the paper site's additional file and the
    # network-site report's program files): the gap is the timing's, 2.5 s here, not
    # SUMO's default max-gap of 3 s; detector-gap and passing-time are SUMO's defaults
    timing = Timing((10.0, 5.0), 2.0, 1.0, 2.5, 300.0)
    program = actuated_with_max_greens({"gmax1": 45.0, "gmax2": 20.0}, timing, "tuner")
    params = {"gmax1": 45.0, "gmax2": 20.0, "max_gap_s": 2.5, "detector_gap_s": 2.0}
    assert program == SumoProgram("tuner", "actuated", params | {"passing_time_s": 1.9}, timing)
    assert program.max_greens_s == (45.0, 20.0)
    # a light of four phases takes gmax1 ... gmax4; each is checked as in any program
    four = Timing((10.0, 5.0, 8.0, 5.0), 3.0, 2.0, 3.0, 300.0)
    gmaxes = {"gmax1": 33.0, "gmax2": 6.0, "gmax3": 33.0, "gmax4": 6.0}
    assert actuated_with_max_greens(gmaxes, four, "t").max_greens_s == (33.0, 6.0, 33.0, 6.0)
    message = "params.gmax3: 7 s is below the min green of 8 s; raise it"
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        actuated_with_max_greens(gmaxes | {"gmax3": 7.0}, four, "t")


def test_the_program_file_uses_the_keys_sumo_reads():
    program = make_program(SUMO_DELAY_BASED, DELAY_BASED, TIMING, "sumo-delay-based")
    logic = ET.fromstring(program_additional({PAPER_SIGNAL.tls_id: program}, (PAPER_SIGNAL,))).find(
        "tlLogic"
    )
    assert (logic.get("type"), logic.get("programID")) == ("delay_based", "sumo-delay-based")
    # SUMO 1.28 reads "minTimeloss"; the documented "minTimeLoss" is ignored
    keys = {p.get("key"): float(p.get("value")) for p in logic.iter("param")}
    assert keys == {"detectorRange": 100.0, "minTimeloss": 1.0}
    # link 0 is the minor street, link 1 the major one
    assert [p.get("state") for p in logic.iter("phase")] == ["rG", "ry", "rr", "Gr", "yr", "rr"]


def _run(intersection, profile, controller, params, seed=3, switches: Path | None = None, **scales):
    """A 15-minute run of a SUMO program; SUMO writes its own record of every switch of
    the subject signal to `switches` if given."""
    demand = Demand(profile, horizon_s=900.0, **scales)
    files = build_scenario(intersection, demand)
    program = registry.build(controller, params, registry.Context(intersection))
    with pytest.MonkeyPatch.context() as mp:
        if switches is not None:
            event = (
                f'<timedEvent type="SaveTLSSwitchStates" source="{SUBJECT_TLS}" '
                f'dest="{switches}"/>\n</additional>'
            )
            mp.setattr(
                loop,
                "program_additional",
                lambda p, s: program_additional(p, s).replace("</additional>", event),
            )
        return loop.run_sumo_program(files, [program], seed, demand.end_s, from_entry=False)


def _sumo_greens(switches: Path, signal: Signal) -> list[tuple[int, float, float]]:
    """(phase, start, end) of each green, from SUMO's own record of its switches."""
    states = [
        (float(e.get("time")), e.get("state"))
        for e in ET.parse(switches).getroot().iter("tlsState")
    ]
    phase = {signal.state(k, "G"): k for k in range(len(signal.phases))}
    return [
        (phase[state], start_s, end_s)
        for (start_s, state), (end_s, _) in zip(states, states[1:])
        if "G" in state
    ]


@pytest.fixture(scope="module")
def recorded(intersection, profile1, tmp_path_factory):
    """Each program's run at +20 % on both streets, with SUMO's own greens."""
    out = {}
    for controller, params in PROGRAMS.items():
        switches = tmp_path_factory.mktemp("switches") / f"{controller}.xml"
        raw = _run(
            intersection,
            profile1,
            controller,
            params,
            switches=switches,
            major_scale=1.2,
            minor_scale=1.2,
        )
        out[controller] = (raw, _sumo_greens(switches, subject_signal(intersection)))
    return out


@pytest.fixture(scope="module")
def runs(recorded):
    return {controller: raw for controller, (raw, _) in recorded.items()}


@pytest.mark.sumo
@pytest.mark.parametrize("controller", PROGRAMS)
def test_each_program_serves_both_streets_in_turn(runs, controller, intersection):
    raw = runs[controller]
    clearance_s = intersection.timing.yellow_s + intersection.timing.all_red_s
    assert raw.served["major"] > 100 and raw.served["minor"] > 30
    assert {g.phase for g in raw.all_greens} == {0, 1}
    for before, after in zip(raw.all_greens, raw.all_greens[1:]):
        assert after.phase != before.phase
        assert after.start_s - before.end_s == pytest.approx(clearance_s)
    assert any(g.queue_at_red_end_veh > 0 for g in raw.all_greens if g.phase == 1)


@pytest.mark.sumo
@pytest.mark.parametrize("controller", PROGRAMS)
def test_every_green_lasts_from_min_dur_to_max_dur_and_maxes_out_only_there(
    recorded, controller, intersection
):
    raw, sumo_greens = recorded[controller]
    greens = raw.all_greens[:-1]  # the last may be cut short by the end of the run
    # the greens recorded are the ones SUMO switched, at SUMO's own switch times
    assert [(g.phase, g.start_s, g.end_s) for g in greens] == sumo_greens[: len(greens)]
    for green, (phase, start_s, end_s) in zip(greens, sumo_greens):
        min_s = intersection.timing.min_green_s[phase]
        max_s = PROGRAMS[controller][f"gmax{phase + 1}"]
        assert green.max_green_s == max_s
        assert min_s <= end_s - start_s <= max_s
        # a max-out is a green SUMO ran for exactly its maxDur (sumo-delay-based may end
        # one step before it: no max-out)
        assert green.max_out == (end_s - start_s == max_s)
    assert {g.max_out for g in greens} == {True, False}  # both kinds of ending occur
    if controller == "sumo-actuated":
        assert all(g.duration_s.is_integer() for g in greens)  # SUMO's whole-second greens


@pytest.mark.sumo
def test_sumo_actuated_gives_an_empty_street_its_min_green_every_cycle(intersection, profile1):
    raw = _run(intersection, profile1, "sumo-actuated", ACTUATED, minor_scale=0.0)
    minor = [g for g in raw.all_greens[:-1] if g.phase == 1]
    assert raw.served["minor"] == 0 and len(minor) > 20
    assert all(g.duration_s == intersection.timing.min_green_s[1] for g in minor)  # no rest


@pytest.mark.sumo
def test_sumo_delay_based_holds_the_green_to_max_dur_while_the_other_street_is_empty(
    intersection, profile1
):
    raw = _run(intersection, profile1, "sumo-delay-based", DELAY_BASED, minor_scale=0.0)
    major = [g for g in raw.all_greens[:-1] if g.phase == 0]
    assert len(major) > 20
    assert all(g.duration_s == DELAY_BASED["gmax1"] and g.max_out for g in major)


def _mean_green_s(raw):
    return statistics.mean(g.duration_s for g in raw.all_greens[:-1])


@pytest.mark.sumo
@pytest.mark.parametrize(
    "controller, name, first, second, shorter_greens_at_first",
    [
        ("sumo-actuated", "max_gap_s", 1.0, 5.0, True),
        ("sumo-actuated", "detector_gap_s", 0.5, 4.0, False),
        ("sumo-actuated", "passing_time_s", 1.0, 4.0, False),
        ("sumo-delay-based", "detector_range_m", 30.0, 300.0, True),
        ("sumo-delay-based", "min_time_loss_s", 10.0, 0.0, True),
    ],
)
def test_each_parameter_reaches_sumo(
    intersection, profile1, controller, name, first, second, shorter_greens_at_first
):
    base = {**PROGRAMS[controller], "gmax1": 75, "gmax2": 15}
    a, b = (_run(intersection, profile1, controller, {**base, name: v}) for v in (first, second))
    assert a.all_greens != b.all_greens
    if shorter_greens_at_first:
        assert _mean_green_s(a) < _mean_green_s(b)


@pytest.mark.sumo
def test_evaluate_measures_a_sumo_program_like_tuner_s_controllers(intersection, profile1):
    demand, timing = Demand(profile1, horizon_s=900.0), intersection.timing
    sumo = evaluate(intersection, demand, "sumo-actuated", ACTUATED, seed=3)
    typical = evaluate(intersection, demand, "typical", {"gmax1": 20, "gmax2": 8}, seed=3)
    assert sumo.overall.vehicles == typical.overall.vehicles > 200  # the same demanded vehicles
    assert sumo.overall.delay_s > 0 and sumo.streets["minor"].served > 0
    for cycle in (c for c in sumo.cycles if c.complete):
        greens_s = cycle.green("major").green_s + cycle.green("minor").green_s
        assert cycle.length_s == greens_s + 2 * (timing.yellow_s + timing.all_red_s)
        assert (cycle.green("major").max_green_s, cycle.green("minor").max_green_s) == (20, 8)
    platoon = evaluate(
        intersection,
        Demand(profile1, "platoon", horizon_s=900.0),
        "sumo-delay-based",
        DELAY_BASED,
        seed=3,
    )
    assert platoon.streets["major"].vehicles > 100 and platoon.streets["major"].delay_s > 0
