"""A SUMO-network site's bad route files: `tuner evaluate` stops before any simulation
with one line naming the file and line, the vehicle and the edge (exit status 2), and
the route files are parsed once for every use of them."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest

from tests.checks import assert_one_line_error
from tuner.cli import main
from tuner.errors import InputError
from tuner.simulation import approaches
from tuner.simulation.site_demand import scaled_site
from tuner.simulation.sites import load_site
from tuner.site.intersection import INTERSECTIONS_DIR

NETWORKS = INTERSECTIONS_DIR.parent / "networks"
ROUTES = NETWORKS / "cologne1" / "cologne1.rou.xml"
FIRST_TRIP = (
    '<trip id="124779_406_0" type="pkw" depart="25205.00" from="28198821#3" to="32038051#0"/>'
)
TYPICAL = ["--controller", "typical", "--params", "gmax1=30,gmax2=10,gmax3=30,gmax4=10"]


def site_with_routes(tmp_path: Path, text: str) -> tuple[Path, Path]:
    """cologne1's intersection file on a route file of `text`: (the file, the routes)."""
    routes = tmp_path / "mine.rou.xml"
    routes.write_text(text)
    site = tmp_path / "mine.toml"
    cologne1 = (INTERSECTIONS_DIR / "cologne1.toml").read_text()
    site.write_text(
        cologne1.replace("../networks/cologne1/cologne1.rou.xml", str(routes)).replace(
            "../networks", str(NETWORKS)
        )
    )
    return site, routes


def evaluate(capsys, site: Path) -> tuple[int, str]:
    code = main(["evaluate", "--intersection", str(site), *TYPICAL, "--seed", "1"])
    return code, capsys.readouterr().err


def line_of(text: str, fragment: str) -> int:
    return text[: text.index(fragment)].count("\n") + 1


def test_a_route_file_cut_short_is_one_line_naming_it_and_the_line(tmp_path, capsys):
    text = ROUTES.read_text()[:100_000]  # cut in the middle of a trip
    site, routes = site_with_routes(tmp_path, text)
    code, err = evaluate(capsys, site)
    line = text.count("\n") + 1
    assert_one_line_error(code, err, f"{routes}:{line}: not well-formed XML", "cut short")


@pytest.mark.parametrize(
    "element, described, edge",
    [
        (  # a trip from an edge the net lacks
            '<trip id="t1" type="pkw" depart="25205.00" from="nope" to="32038051#0"/>',
            "trip 't1'",
            "nope",
        ),
        (  # a route through the light on to an unknown edge
            '<vehicle id="v1" depart="25205.00"><route edges="28198821#3 elsewhere"/></vehicle>',
            "vehicle 'v1'",
            "elsewhere",
        ),
        (  # a route that never reaches the light: SUMO alone would have stopped on it
            '<vehicle id="v2" depart="25205.00"><route edges="32038051#0 far_away"/></vehicle>',
            "vehicle 'v2'",
            "far_away",
        ),
        (
            '<flow id="f1" begin="25200" end="25300" number="3" from="28198821#3" '
            'to="32038051#0" via="gone"/>',
            "flow 'f1'",
            "gone",
        ),
        ('<route id="r1" edges="28198821#3 missing"/>', "route 'r1'", "missing"),
    ],
)
def test_a_route_naming_an_edge_the_net_lacks_is_one_line_naming_file_vehicle_and_edge(
    tmp_path, capsys, element, described, edge
):
    text = ROUTES.read_text().replace(FIRST_TRIP, element, 1)
    site, routes = site_with_routes(tmp_path, text)
    code, err = evaluate(capsys, site)
    assert_one_line_error(
        code,
        err,
        f"{routes}:{line_of(text, element)}: {described} names edge {edge!r}, which the network ",
        "cologne1.net.xml lacks; correct the route file",
    )


def test_a_bad_route_file_is_refused_before_it_is_resampled(tmp_path):
    _, routes = site_with_routes(tmp_path, ROUTES.read_text()[:100_000])
    site = dataclasses.replace(load_site("cologne1"), route_files=(routes,))
    with pytest.raises(InputError, match=re.escape(f"{routes}:")):
        scaled_site(site, {"north-south": 1.2}, seed=1)


def test_each_route_file_is_parsed_once_for_movements_and_lane_volumes():
    site = load_site("cologne1")
    approaches.read_routes.cache_clear()
    approaches._movements.cache_clear()
    approaches.movements(site)
    approaches.lane_volumes_veh_h(site, 900.0)  # reads the same file again: from the cache
    info = approaches.read_routes.cache_info()
    assert (info.misses, info.hits) == (1, 1)


def test_a_route_file_is_read_with_the_line_of_each_vehicle(tmp_path):
    path = tmp_path / "lines.rou.xml"
    path.write_text(
        '<?xml version="1.0"?>\n<routes>\n  <vType id="car"/>\n\n'
        '  <vehicle id="a" depart="0">\n    <route edges="x y"/>\n  </vehicle>\n'
        '  <trip id="b" depart="1" from="x" to="y"/>\n</routes>\n'
    )
    routes = approaches.read_routes(path, "any")
    assert [child.tag for child in routes.root] == ["vType", "vehicle", "trip"]
    assert routes.lines == (3, 5, 8)
    assert routes.root[1].find("route").get("edges") == "x y"
