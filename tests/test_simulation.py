"""The evaluation on real SUMO output: timing invariants, determinism, common
random numbers, and the stop line's saturation flow."""

import json

import pytest

from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import measure_saturation_flow
from tuner.site.demand import Demand
from tuner.site.intersection import load_intersection

pytestmark = pytest.mark.sumo

TYPICAL = {"gmax1": 75, "gmax2": 15}
QL = {"beta": 2.5, "lb1": 55, "lb2": 10}
CLEARANCE_S = 2 * (2.0 + 1.0)  # yellow + all-red after each of the two greens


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


def test_same_seed_gives_identical_json(runs):
    a = json.dumps(runs["typical"].to_dict(), sort_keys=True)
    b = json.dumps(runs["typical_again"].to_dict(), sort_keys=True)
    assert a == b


def test_controllers_on_one_seed_see_the_same_demanded_arrivals(runs):
    def demanded(run):
        return [(r["street"], r["begin_s"], r["vehicles"]) for r in run.to_dict()["time_series"]]

    assert demanded(runs["typical"]) == demanded(runs["ql"])
    assert runs["typical"].overall.vehicles == runs["ql"].overall.vehicles > 300


@pytest.mark.parametrize("name", ["typical", "ql", "platoon"])
def test_cycle_timing_invariants(runs, name):
    run = runs[name]
    complete = [c for c in run.cycles if c["complete"]]
    assert len(complete) >= 10
    for cycle in complete:
        assert cycle["major_green_s"] >= 10.0
        assert cycle["minor_green_s"] >= 5.0
        assert cycle["length_s"] == pytest.approx(
            cycle["major_green_s"] + cycle["minor_green_s"] + CLEARANCE_S
        )
        for street in ("major", "minor"):
            if cycle[f"{street}_max_out"]:
                # the max timer starts at or after green start, so a max-out green
                # lasts at least its max green
                assert cycle[f"{street}_green_s"] >= cycle[f"{street}_max_green_s"]


def test_max_greens_in_force(runs):
    for cycle in (c for c in runs["typical"].cycles if c["complete"]):
        assert (cycle["major_max_green_s"], cycle["minor_max_green_s"]) == (75, 15)
    for cycle in (c for c in runs["ql"].cycles if c["complete"]):
        assert 55 <= cycle["major_max_green_s"] <= 300
        assert 10 <= cycle["minor_max_green_s"] <= 300
    # under +20 % demand the queues push some max green above its lower bound
    assert any(
        c["major_max_green_s"] > 55 or (c["minor_max_green_s"] or 0) > 10
        for c in runs["platoon"].cycles
    )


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
            max_outs = sum(c[f"{street}_max_out"] for c in data["cycles"])
            assert m["max_outs"] == max_outs


def test_hcm_saturation_flow_between_1800_and_2000():
    flow = measure_saturation_flow(load_intersection("hcm"))
    assert 1800 <= flow <= 2000


def test_too_few_crossings_for_the_saturation_flow_is_a_clear_error():
    # 350 s at 1,500 veh/h cannot bring 1,000 vehicles to the stop line
    with pytest.raises(InputError, match="only [0-9]+ vehicles crossed .* needs 1000"):
        measure_saturation_flow(load_intersection("hcm"), seeds=range(1), last=1000)


def test_calibrated_intersection_gives_the_saturation_flow_it_records():
    calibrated = load_intersection("calibrated")
    provenance = calibrated.calibration
    first, last = provenance["heldout_seeds"]
    flow = measure_saturation_flow(calibrated, seeds=range(first, last + 1))
    assert flow == pytest.approx(provenance["saturation_flow_veh_h"], abs=0.05)
    assert flow > 2300  # the paper's VISSIM intersection discharges at about 2,400 veh/h or more


def test_every_demanded_vehicle_is_counted_even_if_never_inserted(profile1):
    # minor demand x3 against a 5 s max green at the HCM-like capacity: the minor
    # queue backs up to the entry
    demand = Demand(profile1, minor_scale=3.0, horizon_s=900.0)
    run = evaluate(load_intersection("hcm"), demand, "typical", {"gmax1": 75, "gmax2": 5}, seed=1)
    minor = run.streets["minor"]
    binned = sum(r["vehicles"] for r in run.time_series if r["street"] == "minor")
    assert binned == minor.vehicles > minor.served
    assert minor.delay_s > 100  # the wait before insertion counts as delay


@pytest.mark.parametrize("name", ["calibrated", "hcm"])  # steps of 0.5 s and 1 s
def test_the_queue_is_sampled_once_a_second(name, profile1):
    from tuner.controllers.actuated import ActuatedController, make_policy
    from tuner.simulation import loop
    from tuner.simulation.network import build_scenario

    intersection = load_intersection(name)
    demand = Demand(profile1, horizon_s=300.0)
    policy = make_policy("typical", {"gmax1": 75, "gmax2": 15}, intersection.timing)
    controller = ActuatedController(intersection.timing, policy)
    raw = loop.run(build_scenario(intersection, demand), intersection, controller, 1, 300.0,
                         from_entry=False)  # fmt: skip
    assert raw.queue_sample_s == 1.0
    assert all(len(samples) == 300 for samples in raw.queue_m.values())
    assert raw.queue_m["minor"].max() > 0  # the minor street queues at its red
