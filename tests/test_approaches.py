"""tuner.simulation.approaches: each vehicle's approach and movement at the signal, from
the route files, checked against the routes SUMO drives and the flows' own names."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET

import pytest
import sumolib

from tuner.simulation import approaches
from tuner.simulation.network import sumo_binary
from tuner.simulation.sites import load_site

TURN_OF_DIR = {"s": "through", "l": "left", "L": "left", "r": "right", "R": "right", "t": "u-turn"}


def test_a_flows_vehicle_is_its_flows_and_an_unknown_vehicle_reaches_no_approach():
    table = {"north.l.0": ("north_approach", "left"), "car7": ("east_approach", "through")}
    assert approaches.movement_of(table, "north.l.0.12") == ("north_approach", "left")
    assert approaches.movement_of(table, "car7") == ("east_approach", "through")
    assert approaches.movement_of(table, "bus3") == (approaches.ELSEWHERE, "")
    assert approaches.movement_of(table, "car7.2.1") == (approaches.ELSEWHERE, "")


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["cologne1", "ingolstadt1"])
def test_every_vehicle_comes_in_and_turns_as_the_route_sumo_drives_it(name, tmp_path):
    site = load_site(name)
    routes = tmp_path / "routes.xml"
    subprocess.run(
        [
            sumo_binary("sumo"),
            "-n",
            str(site.net_file),
            "-r",
            ",".join(map(str, site.route_files)),
            "-b",
            f"{site.begin_s:g}",
            "-e",
            f"{site.end_s:g}",
            "--seed",
            "1",
            "--no-step-log",
            "--no-warnings",
            "--vehroute-output",
            str(routes),
            "--vehroute-output.write-unfinished",
        ],
        check=True,
        capture_output=True,
        timeout=300,
    )
    net = sumolib.net.readNet(str(site.net_file))
    incoming = {c[0].getEdge().getID() for c in net.getTLS(site.tls_ids[0]).getConnections()}
    turn = {
        (c.attrib["from"], c.attrib["to"]): TURN_OF_DIR.get(c.attrib.get("dir"), "")
        for c in ET.parse(site.net_file).getroot().iter("connection")
        if not c.attrib["from"].startswith(":")
    }
    table = approaches.movements(site)
    driven = 0
    for vehicle in ET.parse(routes).getroot().iter("vehicle"):
        edges = vehicle.findall(".//route")[-1].get("edges").split()  # the last one driven
        k = next((k for k, edge in enumerate(edges) if edge in incoming), None)
        if k is None:
            expected = (approaches.ELSEWHERE, "")
        else:
            expected = (
                edges[k],
                turn.get((edges[k], edges[k + 1]), "") if k + 1 < len(edges) else "",
            )
        assert approaches.movement_of(table, vehicle.get("id")) == expected, vehicle.get("id")
        driven += 1
    assert driven > 1500
    assert {turn for _, turn in table.values()} - {""} <= set(TURN_OF_DIR.values())


@pytest.mark.sumo
def test_a_four_leg_sites_flows_come_in_and_turn_as_their_counts_say():
    site = load_site("main-and-5th")
    table = approaches.movements(site)
    assert len(table) == 48  # 4 approaches x 3 movements x 4 intervals
    for flow, (approach, turn) in table.items():
        leg, letter, _ = flow.split(".")
        assert (approach, turn) == (f"{leg}_approach", TURN_OF_DIR[letter])
    assert approaches.approach_names(site).keys() == {
        f"{leg}_approach" for leg in ("north", "east", "south", "west")
    }


@pytest.mark.sumo
def test_lane_volumes_share_each_counted_movement_over_the_lanes_that_make_it():
    site = load_site("main-and-5th")  # east in 7:00-7:15: 31 left, 172 through, 24 right
    first = approaches.lane_volumes_veh_h(site, 900.0)[0]
    # lanes from the curb: 0 through-right, 1 through, 2 left (the site's "l", "s", "sr")
    assert first[("east_approach_2", "left")] == pytest.approx(31 * 4)
    assert first[("east_approach_1", "through")] == pytest.approx(172 * 4 / 2)
    assert first[("east_approach_0", "through")] == pytest.approx(172 * 4 / 2)
    assert first[("east_approach_0", "right")] == pytest.approx(24 * 4)


@pytest.mark.sumo
def test_lane_volumes_count_every_vehicle_that_reaches_the_light_once():
    site = load_site("cologne1")
    volumes = approaches.lane_volumes_veh_h(site, 900.0)
    assert len(volumes) == 4
    assert sum(sum(v.values()) for v in volumes) / 4 == pytest.approx(2015 - 4)
    links = approaches.link_movements(site)
    assert set(links) == set(range(20))
    assert {key for v in volumes for key in v} <= set(links.values())
