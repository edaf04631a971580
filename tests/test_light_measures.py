"""Each light's own measures on a site of several lights: the delay on its incoming edges
from SUMO's edge data, its max-outs, queue and cycles (`measures.LightMeasures`), kept in
`Evaluation.lights` and nowhere on a site of one light."""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

import pytest

from tuner.controllers.base import GreenRecord
from tuner.simulation import measures
from tuner.simulation.approaches import incoming_edges, read_net
from tuner.simulation.estimators import TRUE_QUEUES
from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import sumo_args
from tuner.simulation.network import build_scenario
from tuner.simulation.outcome import ROUTE_FILES, Evaluation
from tuner.simulation.recording import light_edges, read_edge_data
from tuner.simulation.sites import load_site
from tuner.site.signal import GreenPhase, Signal


def _cycle(start_s: float, length_s: float, complete: bool) -> measures.Cycle:
    green = measures.CycleGreen("phase 0", 20.0, 30.0, False, 2.0)
    return measures.Cycle(start_s, length_s, complete, (green,))


def test_a_lights_delay_is_its_edges_time_loss_over_the_vehicles_that_left_them():
    edges = [
        measures.EdgeTotals(120.0, 10),
        measures.EdgeTotals(30.0, 5),
        measures.EdgeTotals(0.0, 0),  # an edge no vehicle used
    ]
    greens = [
        GreenRecord(0, 0.0, 30.0, 30.0, True, 4.0),
        GreenRecord(1, 34.0, 50.0, 20.0, False, 2.0),
        GreenRecord(0, 54.0, 84.0, 30.0, True, 5.0),
    ]
    queues = [measures.QueueMeasures(6.0, 30.0), measures.QueueMeasures(2.0, 10.0)]
    cycles = [_cycle(0.0, 54.0, True), _cycle(54.0, 60.0, True), _cycle(114.0, 6.0, False)]
    m = measures.light_measures(edges, greens, queues, cycles)
    assert m == measures.LightMeasures(
        delay_s=(120.0 + 30.0) / (10 + 5),
        vehicles=15,
        max_outs=2,
        queue_m=4.0,
        cycles=2,
        cycle_s=57.0,
    )
    none_left = measures.light_measures([measures.EdgeTotals(55.0, 0)], [], queues, cycles[2:])
    assert none_left.delay_s is None and none_left.vehicles == 0  # still queued at the end
    assert none_left.cycles == 0 and none_left.cycle_s is None


def test_edge_data_is_summed_over_its_intervals(tmp_path):
    path = tmp_path / "edgedata.xml"
    path.write_text(
        "<meandata>\n"
        '  <interval begin="0.00" end="100.00" id="tuner-lights">\n'
        '    <edge id="a#1" timeLoss="12.50" left="3"/>\n'
        '    <edge id="b" left="0"/>\n'
        "  </interval>\n"
        '  <interval begin="100.00" end="200.00" id="tuner-lights">\n'
        '    <edge id="a#1" timeLoss="7.50" left="2"/>\n'
        "  </interval>\n"
        "</meandata>\n"
    )
    assert read_edge_data(path) == {
        "a#1": measures.EdgeTotals(20.0, 5),
        "b": measures.EdgeTotals(0.0, 0),
    }
    assert read_edge_data(None) == {}


def test_a_lights_incoming_edges_are_its_phases_lanes_edges():
    phases = (
        GreenPhase("phase 0", (0, 1), (), ("-12#3_0", "-12#3_1"), 5.0),
        GreenPhase("phase 2", (2,), (), ("north_in_0",), 5.0),
        GreenPhase("phase 4", (3,), (), ("-12#3_1",), 5.0),
    )
    assert light_edges(Signal("j", 4, phases)) == ("-12#3", "north_in")


def _evaluation(lights: dict[str, measures.LightMeasures]) -> Evaluation:
    overall = measures.StreetMeasures(30.0, 1.2, 4.0, 40.0, 900, None, 12)
    return Evaluation(
        controller="typical",
        params={"gmax_scale": 1.2},
        seed=3,
        arrivals=ROUTE_FILES,
        major_scale=1.0,
        minor_scale=1.0,
        queue_source=TRUE_QUEUES,
        overall=overall,
        streets={},
        cycles=[],
        time_series=[],
        phases={"a phase 0": measures.QueueMeasures(4.0, 40.0)},
        light_cycles={"a": [_cycle(0.0, 54.0, True)], "b": [_cycle(0.0, 60.0, True)]},
        lights=lights,
    )


def test_an_evaluation_with_lights_round_trips_through_json():
    lights = {
        "a": measures.LightMeasures(12.25, 410, 3, 4.5, 61, 58.75),
        "b": measures.LightMeasures(None, 0, 0, 0.0, 0, None),
    }
    result = _evaluation(lights)
    data = json.loads(json.dumps(result.to_dict()))
    assert data["lights"]["a"]["delay_s"] == 12.25
    back = Evaluation.from_dict(data)
    assert back == result and back.lights == lights
    summary = result.summary()
    assert "  a: 12.25 s/veh over 410 veh, 3 max-outs, 4.5 m, 61 cycles of 58.8 s" in summary
    assert "  b: - s/veh over 0 veh, 0 max-outs, 0.0 m, 0 cycles" in summary
    assert "complete cycles, mean" not in summary  # each light's cycles on its own line
    old = _evaluation({})  # a run saved before tuner measured lights
    assert "lights" not in old.to_dict() and Evaluation.from_dict(old.to_dict()).lights == {}
    assert "a: 1 complete cycles, mean 54.0 s" in old.summary()


@pytest.mark.sumo
def test_each_lights_delay_is_what_sumos_edge_data_says():
    """cologne8 under its own programs: each light's delay equals the sum of timeLoss
    over the sum of left on its incoming edges (as sumolib reads them from the net) in
    edge data that bare sumo writes for every edge of the net on the same seed."""
    site = load_site("cologne8")
    result = evaluate(site, None, "fixed", {}, seed=1)
    files = build_scenario(site, None)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "every-edge.xml"
        additional = Path(tmp) / "every-edge.add.xml"
        additional.write_text(f'<additional><edgeData id="all" file="{out}"/></additional>\n')
        args = sumo_args(files, 1, Path(tmp) / "tripinfo.xml", [additional])
        subprocess.run(args, check=True, timeout=300)
        every_edge = read_edge_data(out)
    net = read_net(site.net_file)
    assert set(result.lights) == set(site.tls_ids)
    for light, m in result.lights.items():
        mine = [every_edge[edge.getID()] for edge in incoming_edges(net, light)]
        time_loss_s = sum(edge.time_loss_s for edge in mine)
        left = sum(edge.left for edge in mine)
        assert left > 0 and m.vehicles == left
        assert m.delay_s == pytest.approx(time_loss_s / left, rel=1e-12)
        assert m.max_outs == 0  # a pretimed green never maxes out
        complete = [c for c in result.light_cycles[light] if c.complete]
        assert m.cycles == len(complete) > 0
        assert m.cycle_s == pytest.approx(sum(c.length_s for c in complete) / len(complete))
        keys = [k for k in result.phases if k.startswith(f"{light} ")]
        assert m.queue_m == pytest.approx(sum(result.phases[k].queue_m for k in keys) / len(keys))
    served = sum(m.vehicles for m in result.lights.values())
    assert served > result.overall.vehicles / 2  # most vehicles pass at least one light


@pytest.mark.sumo
def test_a_site_of_one_light_records_no_lights():
    result = evaluate(load_site("ingolstadt1"), None, "fixed", {}, seed=1)
    assert result.lights == {} and "lights" not in result.to_dict()
