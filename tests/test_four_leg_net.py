"""A four-leg junction's SUMO files, read back with sumolib: the net's lanes turn as
the site says, its traffic light runs the phase plan, the flows carry the counts,
and SUMO runs it without a teleport."""

import csv
import dataclasses
import subprocess

import pytest
import sumolib

from tests.test_four_leg import EXAMPLE, T_SITE, write
from tuner.simulation import four_leg_net
from tuner.simulation.four_leg_net import TLS_ID, Link, build_four_leg, build_net, links
from tuner.simulation.network import sumo_binary
from tuner.site.four_leg import load_four_leg
from tuner.site.movements import exit_leg, movement

# netconvert's direction of a connection for each turn ("t": turnaround).
DIRECTION = {"u": "t", "l": "l", "s": "s", "r": "r"}


@pytest.fixture(scope="module")
def site():
    return load_four_leg(EXAMPLE)


def read_net(path):
    return sumolib.net.readNet(str(path), withPrograms=True)


def link_movements(net) -> dict[int, str]:
    """Each link index of the net's traffic light: the movement its connection makes."""
    found = {}
    for edge in net.getEdges():
        approach = edge.getID().removesuffix("_approach")
        for lane in edge.getLanes():
            for connection in lane.getOutgoing():
                to = connection.getTo().getID().removesuffix("_exit")
                turns = [t for t in "ulsr" if exit_leg(movement(approach, t)) == to]
                assert connection.getTLSID() == TLS_ID and len(turns) == 1
                assert connection.getTLLinkIndex() not in found
                found[connection.getTLLinkIndex()] = movement(approach, turns[0])
    return found


def test_links_turn_lefts_to_the_median_side_and_the_rest_from_the_curb(site):
    found = links(site)
    assert Link("north.l", 1, 1) in found  # 5th's left lane into Main's inner exit lane
    assert Link("east.l", 2, 0) in found  # Main's left lane into 5th's one exit lane
    assert [k for k in found if k.movement == "east.s"] == [
        Link("east.s", 1, 1),
        Link("east.s", 0, 0),
    ]
    assert len(found) == 14  # two through lanes each on Main


def test_the_program_is_each_green_then_its_yellow_then_all_red(site):
    steps = four_leg_net.program(site)
    assert len(steps) == 3 * len(site.phases)
    assert [s[0] for s in steps[:3]] == [12.0, 3.5, 1.5]
    assert steps[0][2] == "Main lefts" and steps[1][2] == steps[2][2] == ""
    assert steps[1][1] == steps[0][1].replace("G", "y") and set(steps[2][1]) == {"r"}


@pytest.mark.sumo
@pytest.mark.parametrize("kind", ["four legs", "a T with a u-turn"])
def test_the_net_turns_its_lanes_and_runs_the_phase_plan(tmp_path, site, kind):
    if kind != "four legs":
        u_turn = T_SITE.replace('lanes = ["l", "s"]', 'lanes = ["ul", "s"]').replace(
            'permitted = ["east.l"]', 'permitted = ["east.l", "east.u"]'
        )
        site = load_four_leg(write(tmp_path, u_turn))
        assert "east.u" in site.movements
    net = read_net(build_net(site))
    assert [tls.getID() for tls in net.getTrafficLights()] == [TLS_ID]
    by_link = link_movements(net)
    assert sorted(by_link) == list(range(len(links(site))))
    for name, leg in site.legs.items():
        if not leg.lanes:
            continue
        lanes = net.getEdge(four_leg_net.approach_edge(name)).getLanes()
        assert len(lanes) == len(leg.lanes)
        for i, turns in enumerate(leg.lanes):  # median to curb; SUMO's lane 0 is at the curb
            lane = lanes[len(leg.lanes) - 1 - i]
            assert {c.getDirection() for c in lane.getOutgoing()} == {DIRECTION[t] for t in turns}
        assert net.getEdge(four_leg_net.exit_edge(name)).getLaneNumber() == leg.exit_lanes
        assert lanes[0].getSpeed() == pytest.approx(leg.speed_limit_m_s)
        assert lanes[0].getLength() < leg.length_m  # the junction takes some of it
    (logic,) = net.getTLS(TLS_ID).getPrograms().values()
    phases = logic.getPhases()
    clearance = 2 if site.timing.all_red_s > 0 else 1
    assert len(phases) == (1 + clearance) * len(site.phases)
    for k, plan in enumerate(site.phases):
        green, yellow, *all_red = phases[(1 + clearance) * k : (1 + clearance) * (k + 1)]
        assert green.name == plan.name and float(green.duration) == plan.green_s
        expected = [
            "G" if m in plan.protected else "g" if m in plan.permitted else "r"
            for _, m in sorted(by_link.items())
        ]
        assert list(green.state) == expected
        assert yellow.state == "".join("r" if c == "r" else "y" for c in expected)
        assert float(yellow.duration) == site.timing.yellow_s
        assert [p.state for p in all_red] == ["r" * len(expected)] * (clearance - 1)


def csv_totals(path) -> dict[str, float]:
    """Vehicles per approach in a count file, summed by csv, not by tuner."""
    totals = {}
    with open(path) as handle:
        rows = csv.DictReader(line for line in handle if not line.startswith("#"))
        for row in rows:
            counted = sum(float(row[c]) for c in ("left", "through", "right", "u_turn"))
            totals[row["approach"]] = totals.get(row["approach"], 0.0) + counted
    return totals


def flow_totals(files) -> dict[str, float]:
    """Expected vehicles per approach of the route file's flows; their edges exist."""
    net = read_net(files.net)
    routes = {r.id: r.edges.split() for r in sumolib.xml.parse(str(files.routes), "route")}
    assert routes and all(net.hasEdge(e) for edges in routes.values() for e in edges)
    totals = {}
    for flow in sumolib.xml.parse(str(files.routes), "flow"):
        rate = float(flow.period.removeprefix("exp(").removesuffix(")"))
        approach = routes[flow.route][0].removesuffix("_approach")
        vehicles = rate * (float(flow.end) - float(flow.begin))
        totals[approach] = totals.get(approach, 0.0) + vehicles
    return totals


@pytest.mark.sumo
def test_the_flows_carry_the_counts_on_edges_of_the_net(site):
    counted = csv_totals(EXAMPLE.parent / "../counts/main-and-5th.csv")
    assert flow_totals(build_four_leg(site)) == pytest.approx(counted, rel=1e-8)
    scaled = flow_totals(build_four_leg(site, {"main": 1.2}))
    assert scaled["east"] == pytest.approx(1.2 * counted["east"], rel=1e-8)
    assert scaled["north"] == pytest.approx(counted["north"], rel=1e-8)


@pytest.mark.sumo
def test_files_are_built_once_per_what_shapes_them(site):
    files = build_four_leg(site)
    assert build_four_leg(site) == files
    slower = dataclasses.replace(site, timing=dataclasses.replace(site.timing, yellow_s=4.0))
    other = build_four_leg(slower)
    assert other.net != files.net and other.routes == files.routes
    assert build_four_leg(site, {"fifth": 0.8}).routes != files.routes


@pytest.mark.sumo
def test_sumo_runs_ten_minutes_of_the_example_without_a_teleport(tmp_path, site):
    files = build_four_leg(site)
    stats, trips = tmp_path / "stats.xml", tmp_path / "trips.xml"
    subprocess.run(
        [
            sumo_binary("sumo"),
            "-n",
            str(files.net),
            "-r",
            str(files.routes),
            "--end",
            "600",
            "--seed",
            "1",
            "--no-step-log",
            "--statistic-output",
            str(stats),
            "--tripinfo-output",
            str(trips),
            "--tripinfo-output.write-unfinished",
        ],
        check=True,
        capture_output=True,
        timeout=120,
    )
    (vehicles,) = sumolib.xml.parse(str(stats), "vehicles")
    (teleports,) = sumolib.xml.parse(str(stats), "teleports")
    assert int(teleports.total) == 0
    assert int(vehicles.waiting) == 0 and int(vehicles.inserted) == int(vehicles.loaded) > 300
    departed = {trip.id.rsplit(".", 1)[0] for trip in sumolib.xml.parse(str(trips), "tripinfo")}
    first = {f.id for f in sumolib.xml.parse(str(files.routes), "flow") if float(f.begin) < 600}
    assert len(first) == 12 and first <= departed  # every movement's first-interval flow
