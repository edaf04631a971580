"""tuner.simulation.evaluation: one run's measures, from the raw simulation, paired across
controllers by the seed. SUMO tests run 10 minutes of profile 1."""

import dataclasses
import json

import numpy as np
import pytest

from tuner.errors import InputError
from tuner.simulation import evaluation, loop, measures
from tuner.simulation.estimators import QueueSource
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.site.intersection import EvaluationSettings
from tuner.vocabulary import STREETS

TYPICAL = {"gmax1": 75, "gmax2": 15}
QL = {"beta": 2.5, "lb1": 55, "lb2": 10}


def arrivals(raw) -> dict[str, list[float]]:
    return {s: sorted(t.desired_arrival_s for t in raw.trips if t.street == s) for s in STREETS}


@pytest.mark.sumo
def test_two_controllers_on_one_seed_see_the_same_arrivals(intersection, profile1, raw_runs):
    demand = Demand(profile1, horizon_s=600.0)
    typical = evaluate(intersection, demand, "typical", TYPICAL, 3)
    ql = evaluate(intersection, demand, "ql", QL, 3)
    other_seed = evaluate(intersection, demand, "typical", TYPICAL, 4)
    same, other = arrivals(raw_runs[0]), arrivals(raw_runs[2])
    assert same == arrivals(raw_runs[1]) and all(same.values())
    assert other != same
    for street in STREETS:
        assert typical.streets[street].vehicles == ql.streets[street].vehicles
    assert typical.cycles != ql.cycles  # the control differs
    assert other_seed.overall.vehicles != typical.overall.vehicles


@pytest.mark.sumo
def test_the_measures_are_those_of_the_run(intersection, profile1, raw_runs):
    demand = Demand(profile1, "random", 1.2, 0.8, horizon_s=600.0)
    source = QueueSource("est2", 0.5)
    result = evaluate(intersection, demand, "ql", QL, 7, source)
    (raw,) = raw_runs
    for phase, street in enumerate(STREETS):
        trips = [t for t in raw.trips if t.street == street]
        got = result.streets[street]
        assert got.vehicles == len(trips) > 0
        assert got.delay_s == pytest.approx(np.mean([t.delay_s for t in trips]))
        assert got.stops == pytest.approx(np.mean([t.stops for t in trips]))
        assert got.queue_m == pytest.approx(raw.queue_m[street].mean())
        assert got.max_queue_m == raw.queue_m[street].max()
        assert got.served == raw.served[street]
        assert got.max_outs == sum(g.max_out for g in raw.all_greens if g.phase == phase)
        assert got == measures.street_measures(
            trips, raw.queue_m[street], raw.served[street], raw.all_greens, phase
        )
    assert result.overall == measures.overall_measures(result.streets, raw.trips, raw.all_greens)
    assert result.overall.delay_s == pytest.approx(np.mean([t.delay_s for t in raw.trips]))
    assert result.cycles == measures.cycles(raw.all_greens, raw.end_s)
    assert result.time_series == measures.time_series(
        raw.trips, raw.queue_m, raw.queue_sample_s, raw.end_s
    )
    # What was run is recorded, and the record is plain JSON.
    assert (result.controller, result.params, result.seed) == ("ql", QL, 7)
    assert (result.arrivals, result.major_scale, result.minor_scale) == ("random", 1.2, 0.8)
    assert result.queue_source == source and "queues from est2 at p = 0.5" in result.summary()
    record = json.loads(json.dumps(result.to_dict()))
    assert record["queue_source"] == {"estimator": "est2", "penetration": 0.5}
    assert record["minor"] == dataclasses.asdict(result.streets["minor"])
    assert record["overall"] == dataclasses.asdict(result.overall)


@pytest.mark.sumo
def test_the_same_inputs_give_the_same_run(intersection, profile1):
    demand = Demand(profile1, "platoon", horizon_s=300.0)
    first = evaluate(intersection, demand, "typical", TYPICAL, 11).to_dict()
    assert evaluate(intersection, demand, "typical", TYPICAL, 11).to_dict() == first


@pytest.mark.parametrize(
    "controller, params, message",
    [
        ("greedy", TYPICAL, "controller: unknown 'greedy'; choose typical, ql, dynamic-max"),
        ("fixed", TYPICAL, "params: fixed takes exactly green1_s, green2_s; got gmax1, gmax2"),
        ("typical", QL, "params: typical takes exactly gmax1, gmax2; got beta, lb1, lb2"),
        ("ql", {**QL, "beta": 0.0}, "params.beta: must be > 0, got 0.0"),
        ("typical", {**TYPICAL, "gmax2": 1}, "params.gmax2: 1 s is below the min green"),
    ],
)
def test_bad_controller_or_parameters_are_refused_before_simulating(
    intersection, profile1, monkeypatch, controller, params, message
):
    def must_not_run(*args, **kwargs):
        raise AssertionError("simulated despite bad input")

    monkeypatch.setattr(evaluation, "build_scenario", must_not_run)
    monkeypatch.setattr(loop, "run", must_not_run)
    with pytest.raises(InputError, match="^" + message.replace("(", r"\(")):
        evaluate(intersection, Demand(profile1), controller, params, 1)


@pytest.mark.sumo
def test_the_route_area_adds_what_platoons_lose_upstream_and_nothing_else(intersection, profile1):
    route = dataclasses.replace(intersection, evaluation=EvaluationSettings("route"))
    random = Demand(profile1, "random", 1.2, 1.2, horizon_s=600.0)
    assert (
        evaluate(route, random, "typical", TYPICAL, 5).to_dict()
        == evaluate(intersection, random, "typical", TYPICAL, 5).to_dict()
    )
    platoon = Demand(profile1, "platoon", 1.2, 1.2, horizon_s=600.0)
    whole = evaluate(route, platoon, "typical", TYPICAL, 5)
    subject = evaluate(intersection, platoon, "typical", TYPICAL, 5)
    assert whole.streets["minor"] == subject.streets["minor"]
    major, major_subject = whole.streets["major"], subject.streets["major"]
    # every major vehicle demanded, those still upstream of the subject approach too,
    # each with the time lost and the stops made at the upstream signal
    assert major.vehicles > major_subject.vehicles
    assert major.delay_s > major_subject.delay_s + 5.0
    assert major.stops > major_subject.stops
    assert whole.overall.delay_s > subject.overall.delay_s
    # the queues, served vehicles and the signal are the subject intersection's in both
    assert (major.queue_m, major.max_queue_m, major.served) == (
        major_subject.queue_m,
        major_subject.max_queue_m,
        major_subject.served,
    )
    assert whole.cycles == subject.cycles
