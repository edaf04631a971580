"""tuner.simulation.site_demand: a network site's route files scaled per street group
with an explicit seed."""

from __future__ import annotations

import collections
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.simulation.site_demand import COPY_SHIFT_S, scale_routes, scaled_site
from tuner.simulation.sites import load_site
from tuner.site.intersection import INTERSECTIONS_DIR


def routes(n: int = 1000) -> ET.Element:
    """n trips from edge a, n from edge b, 10 from c, one second apart, and two flows."""
    trips = "".join(
        f'<trip id="{e}{k}" depart="{k}.00" from="{e}" to="x"/>' for k in range(n) for e in "ab"
    ) + "".join(f'<trip id="c{k}" depart="{k}.00" from="c" to="x"/>' for k in range(10))
    flows = (
        '<flow id="fa" from="a" to="x" begin="0" end="900" vehsPerHour="300"/>'
        '<flow id="fb" from="b" to="x" begin="0" end="900" period="exp(0.05)"/>'
    )
    return ET.fromstring(f'<routes><vType id="car"/>{trips}{flows}</routes>')


def group_of(element: ET.Element) -> str | None:
    return {"a": "up", "b": "down"}.get(element.get("from"))


def scaled(seed: int) -> ET.Element:
    root = routes()
    scale_routes(
        root, group_of, {"up": 1.2, "down": 0.8}, np.random.default_rng(seed), (0.0, 1000.0)
    )
    return root


def test_a_group_scaled_by_s_keeps_each_vehicle_and_adds_or_drops_at_random():
    root = scaled(1)
    trips = root.findall("trip")
    by_origin = collections.Counter(t.get("from") for t in trips)
    assert 1200 - 4 * 12.7 < by_origin["a"] < 1200 + 4 * 12.7  # binomial(1000, 0.2) copies
    assert 800 - 4 * 12.7 < by_origin["b"] < 800 + 4 * 12.7  # binomial(1000, 0.8) kept
    assert by_origin["c"] == 10  # no group: as it was
    originals = {t.get("id"): float(t.get("depart")) for t in routes().findall("trip")}
    copies = [t for t in trips if "#copy" in t.get("id")]
    assert len(copies) == by_origin["a"] - 1000 and all(t.get("from") == "a" for t in copies)
    assert len({t.get("id") for t in trips}) == len(trips)  # ids stay unique
    for copy in copies:
        original_s = originals[copy.get("id").split("#")[0]]
        assert abs(float(copy.get("depart")) - original_s) <= COPY_SHIFT_S
        assert 0.0 <= float(copy.get("depart")) <= 999.0  # within the simulated period
    kept_b = {t.get("id") for t in trips if t.get("from") == "b"}
    assert kept_b <= {k for k in originals if k.startswith("b")}  # b loses, never gains
    departs = [float(e.get("depart", e.get("begin"))) for e in root if e.tag != "vType"]
    assert departs == sorted(departs)  # as SUMO reads them
    assert root[0].tag == "vType"  # definitions stay first


def test_flows_are_scaled_in_rate():
    flows = {f.get("id"): f for f in scaled(1).findall("flow")}
    assert flows["fa"].get("vehsPerHour") == "360"
    assert flows["fb"].get("period") == "exp(0.04)"  # a Poisson rate times 0.8


def test_the_same_seed_gives_the_same_vehicles_another_seed_others():
    assert ET.tostring(scaled(7)) == ET.tostring(scaled(7))
    assert ET.tostring(scaled(7)) != ET.tostring(scaled(8))


@pytest.fixture
def cologne1():
    return load_site("cologne1")


def test_cologne1_is_scaled_by_the_incoming_edge_each_trip_takes(cologne1):
    assert list(cologne1.groups) == ["north-south", "east-west"]
    site = scaled_site(cologne1, {"north-south": 1.2, "east-west": 0.8}, seed=3)
    assert site.route_files != cologne1.route_files and site.net_file == cologne1.net_file

    def origins(path):
        return collections.Counter(t.get("from") for t in ET.parse(path).getroot().iter("trip"))

    before, after = origins(cologne1.route_files[0]), origins(site.route_files[0])
    # north-south: from the south (23429231#1) and from the north (27115123#2 and
    # 130165204 reach the light by 27115123#3); east-west: -32038056#3 and 28198821#3
    for edge in ("23429231#1", "27115123#2", "130165204"):
        assert after[edge] > before[edge]
    for edge in ("-32038056#3", "28198821#3"):
        assert after[edge] < before[edge]
    assert after["32324544#0"] == before["32324544#0"] == 1  # never reaches the light
    again = scaled_site(cologne1, {"north-south": 1.2, "east-west": 0.8}, seed=3)
    assert again.route_files == site.route_files  # cached: the same files
    assert scaled_site(cologne1, {"east-west": 1.0}, seed=3) is cologne1  # nothing scaled


@pytest.mark.sumo
def test_sumo_runs_every_vehicle_of_a_scaled_demand(cologne1):
    site = scaled_site(cologne1, {"north-south": 0.8, "east-west": 1.2}, seed=4)
    trips = len(ET.parse(site.route_files[0]).getroot().findall("trip"))
    assert trips != 2015
    assert evaluate(site, None, "fixed", {}, seed=4).overall.vehicles == trips


def test_a_group_edge_that_does_not_enter_the_light_is_refused(cologne1, tmp_path):
    import dataclasses

    site = dataclasses.replace(cologne1, groups={"a": ("27115123#2",), "b": ("28198821#3",)})
    with pytest.raises(
        InputError,
        match=r"groups.a: '27115123#2' is not an incoming edge of "
        r"GS_cluster_357187_359543; its incoming edges: -32038056#3, ",
    ):
        scaled_site(site, {"a": 1.2}, seed=1)
    with pytest.raises(InputError, match="no street group 'c'; known: a, b"):
        scaled_site(site, {"c": 1.2}, seed=1)


def test_an_edge_in_two_groups_is_refused_on_loading(tmp_path):
    networks = str(INTERSECTIONS_DIR.parent / "networks")
    text = (INTERSECTIONS_DIR / "cologne1.toml").read_text().replace("../networks", networks)
    text = text.replace(
        'east-west = ["-32038056#3", "28198821#3"]', 'east-west = ["-32038056#3", "23429231#1"]'
    )
    (tmp_path / "mine.toml").write_text(text)
    with pytest.raises(
        InputError, match="groups.east-west: edge '23429231#1' is also in group north-south"
    ):
        load_site(tmp_path / "mine.toml")


def test_street_groups_by_heading_split_at_45_degrees():
    from tuner.site.network_site import by_heading

    headings_deg = {"n": 0.0, "s": 180.0, "e": 90.0, "w": 270.0, "ne": 45.0, "ene": 46.0}
    headings_deg |= {"nnw": 350.0, "ssw": 200.0, "wsw": 240.0}
    assert by_heading(headings_deg) == {
        "north-south": ("n", "ne", "nnw", "s", "ssw"),
        "east-west": ("e", "ene", "w", "wsw"),
    }
    assert by_heading({"e": 90.0}) == {"east-west": ("e",)}


def _cologne_file(tmp_path, name: str, groups: str):
    networks = str(INTERSECTIONS_DIR.parent / "networks")
    text = (INTERSECTIONS_DIR / f"{name}.toml").read_text().replace("../networks", networks)
    text = text.partition("[groups]")[0] + groups
    (tmp_path / "mine.toml").write_text(text)
    return tmp_path / "mine.toml"


def test_groups_by_heading_are_cologne1s_own_and_hold_every_incoming_edge_of_cologne8(tmp_path):
    from tuner.simulation.approaches import incoming_edges, read_net

    by_heading = load_site(_cologne_file(tmp_path, "cologne1", '[groups]\nby = "heading"\n'))
    assert by_heading.groups == load_site("cologne1").groups  # written by hand from a map
    cologne8 = load_site("cologne8")
    incoming = {e.getID() for e in incoming_edges(read_net(cologne8.net_file), *cologne8.tls_ids)}
    assert sorted(e for edges in cologne8.groups.values() for e in edges) == sorted(incoming)
    assert {name: len(edges) for name, edges in cologne8.groups.items()} == {
        "north-south": 16,
        "east-west": 11,
    }


def test_an_unknown_way_of_grouping_is_one_line_naming_the_field(tmp_path):
    path = _cologne_file(tmp_path, "cologne1", '[groups]\nby = "direction"\n')
    with pytest.raises(InputError, match=r"groups\.by.*unknown 'direction'.*heading"):
        load_site(path)
    path = _cologne_file(tmp_path, "cologne1", '[groups]\nby = "heading"\nmain = ["x"]\n')
    with pytest.raises(InputError, match="main"):
        load_site(path)
