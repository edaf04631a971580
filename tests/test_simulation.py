"""The evaluation on real SUMO output: timing invariants, determinism, common
random numbers, QL control's max greens against queues counted apart, the arrivals
(platoons, demanded counts), the queue's sampling and the event-driven stepping."""

import json
import math

import libsumo
import numpy as np
import pytest

from tuner.simulation.evaluation import evaluate
from tuner.simulation.network import APPROACH, ENTRY_DETECTOR
from tuner.site.demand import ARRIVALS, Demand
from tuner.site.intersection import load_intersection
from tuner.vocabulary import STREETS

pytestmark = pytest.mark.sumo

TYPICAL = {"gmax1": 75, "gmax2": 15}
QL = {"beta": 2.5, "lb1": 55, "lb2": 10}
CLEARANCE_S = 2 * (2.0 + 1.0)  # yellow + all-red after each of the two greens


@pytest.fixture
def after_each_step(monkeypatch):
    """Register `probe(time_s)` to be called after every SUMO step of this test's runs
    (libsumo's simulationStep, which the simulation calls, wrapped; a call that runs
    SUMO up to a later time is run one step at a time, the same steps)."""
    probes = []
    step = libsumo.simulationStep

    def step_and_probe(until_s=0.0):
        while True:
            step()
            for probe in probes:
                probe(libsumo.simulation.getTime())
            if libsumo.simulation.getTime() >= until_s - 1e-9:
                return

    monkeypatch.setattr(libsumo, "simulationStep", step_and_probe)
    return probes.append


@pytest.fixture(scope="module")
def runs(intersection, profile1):
    demand = Demand(profile1, horizon_s=1200.0)
    return {
        "typical": evaluate(intersection, demand, "typical", TYPICAL, seed=3),
        "ql": evaluate(intersection, demand, "ql", QL, seed=3),
        "typical_again": evaluate(intersection, demand, "typical", TYPICAL, seed=3),
        "platoon": evaluate(
            intersection, Demand(profile1, "platoon", 1.2, 1.2, 1200.0), "ql", QL, seed=3
        ),
    }


# The tests of `runs` on one worker (`pytest -n`, --dist loadgroup): it runs once.
on_the_runs_worker = pytest.mark.xdist_group("simulation-runs")


@on_the_runs_worker
def test_same_seed_gives_identical_json(runs):
    a = json.dumps(runs["typical"].to_dict(), sort_keys=True)
    b = json.dumps(runs["typical_again"].to_dict(), sort_keys=True)
    assert a == b


@on_the_runs_worker
def test_controllers_on_one_seed_see_the_same_demanded_arrivals(runs):
    def demanded(run):
        return [(r.street, r.begin_s, r.vehicles) for r in run.time_series]

    assert demanded(runs["typical"]) == demanded(runs["ql"])
    assert runs["typical"].overall.vehicles == runs["ql"].overall.vehicles > 300


@on_the_runs_worker
@pytest.mark.parametrize("name", ["typical", "ql", "platoon"])
def test_cycle_timing_invariants(runs, name):
    run = runs[name]
    complete = [c for c in run.cycles if c.complete]
    assert len(complete) >= 10
    for cycle in complete:
        assert cycle.green("major").green_s >= 10.0
        assert cycle.green("minor").green_s >= 5.0
        assert cycle.length_s == pytest.approx(
            cycle.green("major").green_s + cycle.green("minor").green_s + CLEARANCE_S
        )
        for street in ("major", "minor"):
            if cycle.green(street).max_out:
                # the max timer starts at or after green start, so a max-out green
                # lasts at least its max green
                assert cycle.green(street).green_s >= cycle.green(street).max_green_s


@on_the_runs_worker
def test_max_greens_in_force(runs):
    for cycle in (c for c in runs["typical"].cycles if c.complete):
        assert (cycle.green("major").max_green_s, cycle.green("minor").max_green_s) == (75, 15)
    for cycle in (c for c in runs["ql"].cycles if c.complete):
        assert 55 <= cycle.green("major").max_green_s <= 300
        assert 10 <= cycle.green("minor").max_green_s <= 300
    # under +20 % demand the queues push some max green above its lower bound
    assert any(
        c.green("major").max_green_s > 55 or (c.green("minor").max_green_s or 0) > 10
        for c in runs["platoon"].cycles
    )


@on_the_runs_worker
def test_measures_are_consistent(runs):
    for run in runs.values():
        data = run.to_dict()
        assert data["overall"]["vehicles"] == data["major"]["vehicles"] + data["minor"]["vehicles"]
        assert data["major"]["max_outs"] + data["minor"]["max_outs"] == data["overall"]["max_outs"]
        for street in ("major", "minor"):
            m = data[street]
            assert m["delay_s"] > 0 and m["stops"] > 0
            assert 0 < m["queue_m"] <= m["max_queue_m"]
            assert m["served"] <= m["vehicles"]
            max_outs = sum(c.green(street).max_out for c in run.cycles)
            assert m["max_outs"] == max_outs


def test_ql_max_greens_follow_eqs_1_2_from_queues_counted_at_each_red_end(
    intersection, profile1, raw_runs, after_each_step
):
    """Each green's max green, replayed from Eqs. 1-2 with queues this test counts
    itself after every step: the vehicles on the approach lane at or below 10 km/h,
    from their speeds (not the controller's lane-area detector), plus any waiting to
    enter the lane."""
    queued_veh = {}

    def count(time_s):
        queued_veh[time_s] = [
            sum(
                libsumo.vehicle.getSpeed(vid) <= 10 / 3.6
                for vid in libsumo.lane.getLastStepVehicleIDs(f"{APPROACH[street]}_0")
            )
            + len(libsumo.edge.getPendingVehicles(APPROACH[street]))
            for street in STREETS
        ]

    after_each_step(count)
    beta, lower_s = 8.0, (15.0, 5.0)  # beta high enough that the queues set most max greens
    params = {"beta": beta, "lb1": lower_s[0], "lb2": lower_s[1]}
    evaluate(intersection, Demand(profile1, horizon_s=900.0), "ql", params, seed=3)
    greens = raw_runs[0].all_greens
    upper_s = intersection.timing.max_green_upper_bound_s
    latest_veh = [0, 0]  # N_i at the end of each phase's latest red; none before the first
    for green in greens:
        own_veh = queued_veh[green.start_s][green.phase] if green.start_s > 0 else 0
        assert green.queue_at_red_end_veh == own_veh, green
        latest_veh[green.phase] = own_veh
        demand_s = beta * own_veh**2 / sum(latest_veh) if sum(latest_veh) else 0.0
        assert green.max_green_s == pytest.approx(
            max(lower_s[green.phase], min(upper_s, demand_s))
        ), green
    assert len(greens) > 40
    assert sum(g.max_green_s > lower_s[g.phase] for g in greens) > len(greens) / 3
    # the queue moves during the red: read when the red began it would differ in most
    # greens (each phase's red begins a yellow after its previous green)
    yellow_s = intersection.timing.yellow_s
    reds = [(g.phase, before.end_s + yellow_s, g.start_s) for before, g in zip(greens, greens[2:])]
    moved = sum(
        queued_veh[begin_s][phase] != queued_veh[end_s][phase] for phase, begin_s, end_s in reds
    )
    assert moved > 0.8 * len(reds)


def test_platoon_arrivals_come_bunched_by_the_upstream_signal(
    intersection, profile1, after_each_step
):
    """Arrivals at the subject approach (its entry loop): with platoon arrivals they come
    in the upstream signal's green and yellow, moved on by the ride from it; random
    arrivals on the same seed come at any time."""
    entered_s = {}

    def note_entries(time_s):
        for vid in libsumo.inductionloop.getLastStepVehicleIDs(ENTRY_DETECTOR):
            entered_s.setdefault(vid, time_s)

    after_each_step(note_entries)
    upstream, geometry = intersection.upstream_signal, intersection.geometry
    window_s = upstream.major_green_s + upstream.yellow_s  # 62 of its 92 s cycle
    ride_s = geometry.upstream_two_lane_m / geometry.speed_limit_m_s  # about 11 s
    share, headway_cv = {}, {}
    for arrivals in ARRIVALS:
        entered_s.clear()
        demand = Demand(profile1, arrivals, horizon_s=900.0)
        evaluate(intersection, demand, "typical", TYPICAL, seed=3)
        times_s = np.array(sorted(entered_s.values()))
        in_cycle_s = (times_s - ride_s) % upstream.cycle_s  # from the green's projected start
        share[arrivals] = float(np.mean(in_cycle_s < window_s))
        headways_s = np.diff(times_s)
        headway_cv[arrivals] = float(headways_s.std() / headways_s.mean())
        assert len(times_s) > 150
    assert share["platoon"] > 0.95
    assert share["random"] < 0.8  # uniform in the cycle: 62 / 92 = 0.67
    assert headway_cv["platoon"] > 1.4
    assert headway_cv["random"] < 1.1  # Poisson: 1


def test_demanded_counts_match_the_profile_in_every_interval(intersection, profile1):
    """Random arrivals are Poisson: over n seeds an interval's demanded vehicles
    number about n x veh/h x 0.25 h, within 3.5 Poisson standard deviations."""
    demand = Demand(profile1, major_scale=1.2, minor_scale=0.8)
    seeds = range(6)
    counted = {}  # (street, interval) -> demanded vehicles over the seeds
    for seed in seeds:
        run = evaluate(intersection, demand, "typical", TYPICAL, seed=seed)
        for row in run.time_series:  # 5-minute bins by desired arrival
            key = (row.street, int(row.begin_s // profile1.interval_s))
            counted[key] = counted.get(key, 0) + row.vehicles
    assert len(counted) == 2 * len(profile1.major_veh_h)
    for (street, k), vehicles in counted.items():
        veh_h = profile1.volumes_veh_h(street)[k] * demand.scale(street)
        expected = len(seeds) * veh_h * profile1.interval_s / 3600.0
        assert abs(vehicles - expected) < 3.5 * math.sqrt(expected), (street, k, vehicles)


def test_every_demanded_vehicle_is_counted_even_if_never_inserted(profile1):
    # minor demand x3 against a 5 s max green at the HCM-like capacity: the minor
    # queue backs up to the entry
    demand = Demand(profile1, minor_scale=3.0, horizon_s=900.0)
    run = evaluate(load_intersection("hcm"), demand, "typical", {"gmax1": 75, "gmax2": 5}, seed=1)
    minor = run.streets["minor"]
    binned = sum(r.vehicles for r in run.time_series if r.street == "minor")
    assert binned == minor.vehicles > minor.served
    assert minor.delay_s > 100  # the wait before insertion counts as delay


def test_the_upstream_light_runs_its_fixed_plan_from_time_0(
    intersection, profile1, after_each_step
):
    """The template's upstream signal is one of its fixed lights: green for 60 s of
    every 92 s cycle, from the cycle's start at time 0, whatever C does."""
    (upstream,) = intersection.fixed_lights
    shown = {}
    after_each_step(lambda t: shown.setdefault(t, libsumo.trafficlight.getRedYellowGreenState("U")))
    evaluate(intersection, Demand(profile1, horizon_s=300.0), "typical", TYPICAL, seed=1)
    step_s = intersection.step_length_s
    for time_s, state in shown.items():
        into_cycle_s = (time_s - step_s) % upstream.cycle_s  # read after the step to t
        expected = "GG" if into_cycle_s < 60 - 1e-9 else "yy" if into_cycle_s < 62 - 1e-9 else "rr"
        assert state == expected, time_s
    assert len(shown) * step_s >= 300


@pytest.mark.parametrize("name", ["calibrated", "hcm"])  # steps of 0.5 s and 1 s
def test_the_queue_is_sampled_once_a_second(name, profile1):
    from tuner.controllers.actuated import ActuatedController, fixed_max_green
    from tuner.simulation import loop
    from tuner.simulation.network import build_scenario

    intersection = load_intersection(name)
    demand = Demand(profile1, horizon_s=300.0)
    policy = fixed_max_green({"gmax1": 75, "gmax2": 15}, intersection.timing)
    controller = ActuatedController(intersection.timing, policy)
    raw = loop.run(build_scenario(intersection, demand), [controller], 1, 300.0, from_entry=False)
    assert raw.queue_sample_s == 1.0
    assert all(len(samples) == 300 for samples in raw.queue_m.values())
    assert raw.queue_m["minor"].max() > 0  # the minor street queues at its red


@pytest.mark.parametrize(
    ("controller", "params", "arrivals", "queue_source"),
    [
        ("typical", TYPICAL, "random", None),
        ("ql", QL, "platoon", None),
        ("ql", QL, "random", ("est2", 0.4)),
        ("max-pressure", {"interval_s": 4, "margin_veh": 1}, "random", None),
        ("fixed", {"green1_s": 35, "green2_s": 15}, "platoon", None),
    ],
)
def test_seeing_the_controller_only_at_its_next_decision_changes_no_green_and_no_measure(
    intersection, profile1, monkeypatch, controller, params, arrivals, queue_source
):
    from tuner.controllers.base import SignalController
    from tuner.simulation.estimators import TRUE_QUEUES, QueueSource

    source = TRUE_QUEUES if queue_source is None else QueueSource(*queue_source)
    demand = Demand(profile1, arrivals, horizon_s=900.0)
    steps = []
    step = SignalController.step

    def counted(self, time_s, observation):
        steps.append(time_s)
        return step(self, time_s, observation)

    monkeypatch.setattr(SignalController, "step", counted)
    skipping = evaluate(intersection, demand, controller, params, seed=5, queue_source=source)
    asked = len(steps)
    monkeypatch.setattr(SignalController, "next_decision_s", lambda self, time_s, _: time_s)
    every = evaluate(intersection, demand, controller, params, seed=5, queue_source=source)
    assert len(steps) - asked == 1800  # every half-second step of 900 s
    assert asked < 0.9 * 1800  # the loop did skip
    assert json.dumps(skipping.to_dict()) == json.dumps(every.to_dict())


@pytest.mark.parametrize(
    ("controller", "params"),
    [
        ("typical", TYPICAL),
        (
            "sumo-actuated",
            {**TYPICAL, "max_gap_s": 3.0, "detector_gap_s": 2.0, "passing_time_s": 2.0},
        ),
    ],
)
def test_a_run_pauses_the_cycle_collector_and_restores_it(
    intersection, profile1, after_each_step, controller, params
):
    import gc

    enabled_at_steps = []
    after_each_step(lambda _: enabled_at_steps.append(gc.isenabled()))
    evaluate(intersection, Demand(profile1, horizon_s=60.0), controller, params, seed=1)
    assert enabled_at_steps and not any(enabled_at_steps)
    assert gc.isenabled()
    gc.disable()
    try:
        evaluate(intersection, Demand(profile1, horizon_s=60.0), controller, params, seed=1)
        assert not gc.isenabled()  # left as it was found
    finally:
        gc.enable()
