"""A SUMO-network site (RESCO's cologne1): its file, its scenario, and evaluations under
the network's own program and typical actuated control on its four phases."""

import json
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from tests.checks import retimed
from tuner.cli import main
from tuner.controllers import registry
from tuner.errors import InputError
from tuner.simulation import fresh_process, loop
from tuner.simulation.estimators import TRUE_QUEUES, QueueSource
from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import _network_phases, sumo_args
from tuner.simulation.measures import Cycle
from tuner.simulation.network import build_scenario, queue_detector, site_signals
from tuner.simulation.sensing import PhaseLanes
from tuner.simulation.sites import load_site
from tuner.site.intersection import INTERSECTIONS_DIR, load_intersection
from tuner.site.network_site import NetworkSite
from tuner.vocabulary import GREEN, RED, YELLOW

COLOGNE1 = INTERSECTIONS_DIR / "cologne1.toml"
TYPICAL = {"gmax1": 30, "gmax2": 10, "gmax3": 30, "gmax4": 10}


@pytest.fixture(scope="module")
def cologne1() -> NetworkSite:
    return load_site("cologne1")


def write(tmp_path, text: str):
    path = tmp_path / "site.toml"
    path.write_text(
        COLOGNE1.read_text().replace("../networks", str(INTERSECTIONS_DIR.parent / "networks"))
        + text
    )
    return path


def test_the_site_file_names_the_net_the_light_the_routes_and_the_period(cologne1):
    assert cologne1.net_file.name == "cologne1.net.xml" and cologne1.net_file.is_file()
    assert [p.name for p in cologne1.route_files] == ["cologne1.rou.xml"]
    assert (cologne1.tls_ids, cologne1.begin_s, cologne1.end_s) == (
        ("GS_cluster_357187_359543",),
        25200.0,
        28800.0,
    )
    assert cologne1.duration_s == 3600.0 and cologne1.step_length_s == 1.0
    timing = cologne1.lights[0].timing
    assert timing.min_green_s == (5.0,) * 4 and timing.yellow_s == 3.0
    assert load_site() == load_intersection()  # the paper's template, as before


def test_the_papers_loader_refuses_a_network_site_in_one_line():
    with pytest.raises(InputError, match="a SUMO-network site; only `tuner evaluate`"):
        load_intersection("cologne1")


@pytest.mark.parametrize(
    "old, new, message",
    [
        ('net_file = "', 'net_file = "absent-', "network.net_file: no file"),
        ("end_s = 28800", "end_s = 25000", "network.end_s: must be after begin_s = 25200"),
        ("route_files = [", "route_files = [] # [", "give at least one route file"),
        ("tls_id = ", "tls = ", "network.tls: unknown field"),
        ("yellow_s = 3.0", "yellow_s = 0", "timing.yellow_s: must be > 0"),
    ],
)
def test_a_bad_site_file_names_the_field(tmp_path, old, new, message):
    path = write(tmp_path, "")
    path.write_text(path.read_text().replace(old, new, 1))
    with pytest.raises(InputError, match=message):
        load_site(path)


def test_one_min_green_per_green_phase(cologne1):
    three = retimed(cologne1, min_green_s=(5.0, 5.0, 5.0))
    with pytest.raises(
        InputError,
        match=r"3 values for the 4 green phases of "
        r"'GS_cluster_357187_359543' \(phase 0, phase 2",
    ):
        site_signals(three)
    assert [p.min_green_s for p in site_signals(cologne1)[0].phases] == [5.0] * 4


def test_the_networks_program_maps_to_its_green_phases_yellows_and_all_reds(cologne1):
    phases = _network_phases(site_signals(cologne1)[0])
    # 29/5/6/5/29/5/6/5 s: each green phase's green, then its change (y in each)
    assert [(p.phase, p.interval, p.duration_s) for p in phases] == [
        (0, "G", 29),
        (0, "y", 5),
        (1, "G", 6),
        (1, "y", 5),
        (2, "G", 29),
        (2, "y", 5),
        (3, "G", 6),
        (3, "y", 5),
    ]
    assert phases[0].max_s == 29


def test_a_change_in_turn_is_shown_as_the_networks_own_program_shows_it(cologne1):
    # its lefts go from permitted to protected without stopping: g through the yellow
    (signal,) = site_signals(cologne1)
    own = [step.state for step in signal.program if "y" in step.state]
    shown = [signal.state(k, "y", upcoming=(k + 1) % 4) for k in range(4)]
    assert (
        shown
        == own
        == [
            "rrrrryyyggrrrrryyygg",
            "rrrrrrrryyrrrrrrrryy",
            "yyyggrrrrryyyggrrrrr",
            "rrryyrrrrrrrryyrrrrr",
        ]
    )
    assert signal.state(0, "y") == "rrrrryyyyyrrrrryyyyy"  # with no phase to follow


def test_typical_and_ql_take_one_max_green_or_lower_bound_per_phase(cologne1):
    context = registry.Context(cologne1)
    with pytest.raises(InputError, match="typical takes exactly gmax1, gmax2, gmax3, gmax4"):
        registry.build("typical", {"gmax1": 30, "gmax2": 10}, context)
    assert registry.build("typical", TYPICAL, context).policy.max_greens_s == (30, 10, 30, 10)
    with pytest.raises(InputError, match="ql takes exactly beta, lb1, lb2, lb3, lb4"):
        registry.build("ql", {"beta": 2.5, "lb1": 20, "lb2": 6}, context)
    assert registry.build("ql", N_PHASE["ql"], context).policy.lower_bounds_s == (20, 6, 20, 6)


@pytest.mark.sumo
def test_the_networks_own_program_scores_as_bare_sumo_runs_it(cologne1, tmp_path):
    # by the command line
    run = tmp_path / "run.json"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "tuner.cli",
            "evaluate",
            "--intersection",
            "cologne1",
            "--controller",
            "fixed",
            "--seed",
            "1",
            "--json",
            str(run),
        ],
        check=True,
        capture_output=True,
        timeout=120,
    )
    result = json.loads(run.read_text())
    tripinfo = tmp_path / "tripinfo.xml"
    subprocess.run(sumo_args(build_scenario(cologne1, None), 1, tripinfo), check=True, timeout=120)
    trips = ET.parse(tripinfo).getroot().findall("tripinfo")
    delays_s = [float(t.get("timeLoss")) + float(t.get("departDelay")) for t in trips]
    overall = result["overall"]
    assert overall["vehicles"] == len(trips) == 2015  # every trip of the route file
    assert overall["delay_s"] == pytest.approx(float(np.mean(delays_s)), abs=1e-9)
    assert overall["max_outs"] == 0  # a pretimed program never maxes out
    arrived = [t for t in trips if float(t.get("arrival")) >= 0]  # unfinished: -1
    assert overall["served"] == len(arrived) == 1999 and "major" not in result
    queues = result["phases"]  # a phase's queue: its longest lane's
    assert overall["queue_m"] == pytest.approx(np.mean([q["queue_m"] for q in queues.values()]))
    assert overall["max_queue_m"] == max(q["max_queue_m"] for q in queues.values())
    complete = [c for c in map(Cycle.from_dict, result["cycles"]) if c.complete]
    assert {c.length_s for c in complete} == {90.0}
    for name, green_s in {"phase 0": 29.0, "phase 2": 6.0, "phase 4": 29.0, "phase 6": 6.0}.items():
        assert {c.green(name).green_s for c in complete} == {green_s}  # the program's


@pytest.mark.sumo
def test_typical_control_runs_the_four_phases_with_their_max_greens(cologne1):
    result = evaluate(cologne1, None, "typical", TYPICAL, seed=1)
    assert result.overall.vehicles == 2015
    cycles = [c for c in result.cycles if c.complete]
    for name, gmax_s in zip(("phase 0", "phase 2", "phase 4", "phase 6"), TYPICAL.values()):
        served = [c for c in cycles if c.green(name).green_s > 0]
        assert served, name  # every phase gets greens
        assert {c.green(name).max_green_s for c in served} == {gmax_s}
        assert min(c.green(name).green_s for c in served) >= 5.0  # its min green
    assert result.overall.max_outs > 0 and result.overall.delay_s > 0


@pytest.mark.sumo
def test_every_seed_scores_the_same_whatever_ran_before():
    # run in one process, seeds 4, 6 and 7 scored 43.62, 42.61 and 43.73 s after the
    # seeds before them and 43.47, 41.28 and 42.68 s fresh (tuner.simulation.fresh_process)
    site = load_site("cologne1")  # not the fixture: nothing shared with other tests
    order = [6, 4, 1, 2, 3, 5, 7, 6, 4, 7]
    delays_s = [evaluate(site, None, "fixed", {}, seed=seed).overall.delay_s for seed in order]
    by_seed = {}
    for seed, delay_s in zip(order, delays_s):
        by_seed.setdefault(seed, set()).add(delay_s)
    assert all(len(values) == 1 for values in by_seed.values()), by_seed
    assert len(set(delays_s)) == 7  # the seeds differ


@pytest.mark.sumo
def test_tuners_controller_runs_in_a_fresh_process_too(cologne1, monkeypatch):
    called = []

    def call(function, *args):
        called.append(function.__name__)
        return function(*args)

    monkeypatch.setattr(fresh_process, "call", call)
    evaluate(cologne1, None, "typical", TYPICAL, seed=1)
    evaluate(cologne1, None, "fixed", {}, seed=1)
    assert called == ["_run", "_run_program"]


def test_every_incoming_lane_has_a_queue_detector_as_the_papers_approaches_do(cologne1):
    files = build_scenario(cologne1, None)
    areas = ET.parse(files.additional).getroot().findall("laneAreaDetector")
    lanes = {lane for phase in files.signal.phases for lane in phase.lanes}
    assert {a.get("lane") for a in areas} == lanes and len(areas) == len(lanes) == 8
    for area in areas:
        assert area.get("id") == queue_detector(area.get("lane"))
        assert (area.get("speedThreshold"), area.get("jamThreshold")) == ("2.777778", "20")
        assert (area.get("pos"), area.get("endPos")) == ("0", "-0.1")  # the whole lane


class _FakeLane:
    def __init__(self, queue_veh, queue_m, approaching_veh, edge):
        self.values, self.edge = (queue_veh, queue_m, approaching_veh), edge

    def queue_veh(self):
        return self.values[0]

    def queue_m(self):
        return self.values[1]

    def approaching_veh(self, within_m):
        return self.values[2] if within_m >= 100 else 0


def test_a_phases_queue_is_its_longest_lanes_and_its_approaching_vehicles_its_whole_lanes():
    # phase 0 lets the left-through lane and the through-right lane go; phase 1, a
    # protected left, the left-through lane's lefts only; phase 2 a third lane, on
    # another approach
    left_through, through_right = _FakeLane(7, 42.0, 3, "north"), _FakeLane(4, 55.0, 5, "north")
    other = _FakeLane(2, 10.0, 6, "east")
    phases = PhaseLanes(
        [[left_through, through_right], [left_through], [other]],
        [[left_through, through_right], [], [other]],
    )
    assert [phases.queue_veh(k) for k in range(3)] == [7, 7, 2]  # each its longest lane's
    samples_m = np.array([phases.lanes_queue_m(), [0.0, 0.0, 3.0]])  # now, and a quiet sample
    phases_m, approaches_m = phases.longest(samples_m)
    assert [list(m) for m in phases_m] == [[55.0, 0.0], [42.0, 0.0], [10.0, 3.0]]
    assert {edge: list(m) for edge, m in approaches_m.items()} == {
        "north": [55.0, 0.0],
        "east": [10.0, 3.0],
    }
    assert phases.approaching_veh(0, 150) == 8 and phases.approaching_veh(0, 50) == 0
    assert phases.approaching_veh(1, 150) == 0  # a through vehicle at its head is not going
    # held at red: the lanes a green does not serve at all, each once
    assert phases.approaching_red_veh(0, 150) == 6
    assert phases.approaching_red_veh(1, 150) == 5 + 6
    assert phases.approaching_red_veh(2, 150) == 3 + 5


@pytest.mark.sumo
def test_a_network_site_measures_each_phases_queue(cologne1):
    result = evaluate(cologne1, None, "fixed", {}, seed=1)
    queues = result.phases
    assert list(queues) == ["phase 0", "phase 2", "phase 4", "phase 6"]
    # phase 2's lanes (the lefts) are among phase 0's, so phase 0's longest is as long
    assert queues["phase 0"].queue_m >= queues["phase 2"].queue_m > 0
    assert queues["phase 0"].max_queue_m >= queues["phase 2"].max_queue_m
    assert 0 < result.overall.queue_m < result.overall.max_queue_m < 500
    overall = result.summary().splitlines()[2].split()  # overall, delay, stops, queue, ...
    assert overall[0] == "overall" and float(overall[3]) == round(result.overall.queue_m, 1)


def test_the_command_line_refuses_a_profile_on_a_network_site(capsys):
    assert (
        main(
            [
                "evaluate",
                "--intersection",
                "cologne1",
                "--controller",
                "fixed",
                "--seed",
                "1",
                "--profile",
                "profile1",
            ]
        )
        == 2
    )
    assert "--profile: a SUMO-network site's demand is its route files" in capsys.readouterr().err


def test_a_network_site_refuses_two_max_greens_for_four_phases_and_cv_queues(cologne1):
    two = {"gmax1": 30, "gmax2": 8, "max_gap_s": 3.0, "detector_gap_s": 2.0, "passing_time_s": 2.0}
    with pytest.raises(
        InputError,
        match="params: sumo-actuated takes exactly gmax1, gmax2, gmax3, gmax4, max_gap_s",
    ):
        evaluate(cologne1, None, "sumo-actuated", two, seed=1)
    with pytest.raises(InputError, match="queue_source: the CV estimators read the paper's"):
        evaluate(cologne1, None, "ql", N_PHASE["ql"], seed=1, queue_source=QueueSource("est2", 0.4))


N_PHASE = {
    "ql": {"beta": 2.5, "lb1": 20, "lb2": 6, "lb3": 20, "lb4": 6},
    "max-pressure": {"interval_s": 5, "margin_veh": 1},
    "sotl": {"theta": 100, "omega": 26, "mu": 7},
    "dynamic-max": {
        "gmax1": 30,
        "gmax2": 10,
        "gmax3": 30,
        "gmax4": 10,
        "limit1": 60,
        "limit2": 20,
        "limit3": 60,
        "limit4": 20,
        "step": 2,
    },
}


@pytest.mark.sumo
@pytest.mark.parametrize("name", N_PHASE)
def test_a_controller_runs_ten_minutes_on_four_phases_showing_only_their_states(
    cologne1, monkeypatch, name
):
    files = build_scenario(cologne1, None)
    signal = files.signal
    n = len(signal.phases)
    states = {
        signal.state(k, interval, upcoming)  # a change keeps the links both show
        for k in range(n)
        for interval in (GREEN, YELLOW, RED)
        for upcoming in (None, *(j for j in range(n) if j != k))
    }
    shown = []
    set_state = loop.traci.trafficlight.setRedYellowGreenState

    def record(tls_id, state):
        shown.append((tls_id, state))
        set_state(tls_id, state)

    monkeypatch.setattr(loop.traci.trafficlight, "setRedYellowGreenState", record)
    controller = registry.build(name, N_PHASE[name], registry.Context(cologne1))
    raw = loop._run(files, (controller,), 1, 600.0, False, TRUE_QUEUES, None)  # in this process
    assert {tls_id for tls_id, _ in shown} == {signal.tls_id}
    assert {state for _, state in shown} <= states  # one phase's G, its change, all red
    served = {g.phase for g in raw.all_greens}
    # max pressure never finds a protected left's lane longer than the through phase's,
    # which holds it too: it lets those lefts go permitted there
    assert served == ({0, 2} if name == "max-pressure" else {0, 1, 2, 3})
    for green in raw.all_greens[:-1]:
        assert green.duration_s >= signal.phases[green.phase].min_green_s
    assert max(g.queue_at_red_end_veh for g in raw.all_greens) > 0  # queues read per phase
    if name == "ql":  # each max green from its phase's lower bound and the queues
        bounds = [N_PHASE["ql"][f"lb{g.phase + 1}"] for g in raw.all_greens]
        assert all(g.max_green_s >= lb for g, lb in zip(raw.all_greens, bounds, strict=True))
        assert any(g.max_green_s > lb for g, lb in zip(raw.all_greens, bounds, strict=True))


@pytest.mark.sumo
@pytest.mark.parametrize(
    "controller, extra",
    [
        ("sumo-actuated", {"max_gap_s": 3.0, "detector_gap_s": 2.0, "passing_time_s": 2.0}),
        ("sumo-delay-based", {"detector_range_m": 100.0, "min_time_loss_s": 1.0}),
    ],
)
def test_sumos_own_programs_run_the_networks_four_phases(cologne1, controller, extra):
    max_greens_s = {"gmax1": 30, "gmax2": 8, "gmax3": 25, "gmax4": 9}
    result = evaluate(cologne1, None, controller, max_greens_s | extra, seed=1)
    assert result.overall.vehicles == 2015
    cycles = [c for c in result.cycles if c.complete]
    assert len(cycles) > 20
    for name, gmax_s in zip(("phase 0", "phase 2", "phase 4", "phase 6"), max_greens_s.values()):
        greens = [(c.green(name).green_s, c.green(name).max_out) for c in cycles]
        assert {c.green(name).max_green_s for c in cycles} == {gmax_s}  # its maxDur
        assert all(5.0 <= green_s <= gmax_s for green_s, _ in greens)  # minDur to maxDur
        assert all(max_out == (green_s == gmax_s) for green_s, max_out in greens)
    assert result.overall.max_outs >= sum(
        c.green(n).max_out for c in cycles for n in ("phase 0", "phase 2", "phase 4", "phase 6")
    )
