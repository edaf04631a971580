"""Which approach of a SUMO-network site's lights each vehicle comes in on, and which
movement it makes there, read from the net (sumolib) and the route files.

A vehicle's approach is the first incoming edge of a controlled light on its way: its
route's edges, or for a `<trip>` the shortest path from its `from` to its `to`
edge (sumolib, by length: at a single junction there is one way through it). Its
movement is the direction of the connection from that edge to the next one on its
way, as netconvert classifies it (`dir`: s through, l and L left, r and R right,
t u-turn). A vehicle of a `<flow>` is its flow's (SUMO names it `<flow id>.<n>`).
The street groups of the robustness stage use the same rule
(`tuner.simulation.site_demand`).

`lane_volumes_veh_h` turns the same routes into demand per incoming lane and
interval, for Webster's plan: a vehicle counts in the interval it departs in (at
one junction it reaches the stop line within a minute or so), a flow by its rate
over the interval, and a movement's vehicles are shared equally by the approach's
lanes that make it.

The route files are parsed once per process (`read_routes`) and checked as they are
read: one that is not well-formed XML, or a vehicle, trip, flow or route naming an
edge the net lacks, is an InputError naming the file and line (and the vehicle and the
edge), before any simulation starts.
"""

from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
import xml.parsers.expat
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import sumolib

from tuner.errors import InputError
from tuner.paths import file_sha256, shown
from tuner.site.network_site import NetworkSite

ELSEWHERE = ""  # the approach of a vehicle that never reaches the signal
TURNS = {"s": "through", "l": "left", "L": "left", "r": "right", "R": "right", "t": "u-turn"}
_VEHICLES = ("vehicle", "trip", "flow")
_NAMING_EDGES = (*_VEHICLES, "route", "routeDistribution")  # what SUMO checks edges of


@dataclass(frozen=True)
class RouteFile:
    """A route file as parsed: its root element (read it, never change it: it is
    shared) and the line each of the root's children starts on, in order."""

    root: ET.Element
    lines: tuple[int, ...]


def movements(site: NetworkSite) -> dict[str, tuple[str, str]]:
    """Vehicle or flow id -> (approach edge id, movement) over the site's route files;
    (ELSEWHERE, "") for one that never reaches the signal. InputError for a bad route
    file (module docstring)."""
    contents = tuple(file_sha256(path) for path in (site.net_file, *site.route_files))
    return _movements(site.net_file, site.route_files, site.tls_ids, contents)


def check_routes(site: NetworkSite) -> None:
    """InputError, naming the file and line, for a route file of the site that is not
    well-formed XML or names an edge the net lacks: the check `movements` makes as it
    reads them (once per process)."""
    movements(site)


@functools.lru_cache(maxsize=8)
def read_routes(path: Path, sha256: str) -> RouteFile:
    """The route file at `path` (`sha256`, its content's, keys the cache), parsed once
    per process; InputError naming the file and line where it is not well-formed XML."""
    builder, parser, lines = ET.TreeBuilder(), xml.parsers.expat.ParserCreate(), []
    depth = 0

    def start(tag: str, attributes: dict[str, str]) -> None:
        nonlocal depth
        if depth == 1:
            lines.append(parser.CurrentLineNumber)
        depth += 1
        builder.start(tag, attributes)

    def end(tag: str) -> None:
        nonlocal depth
        depth -= 1
        builder.end(tag)

    parser.StartElementHandler, parser.EndElementHandler = start, end
    try:
        parser.Parse(Path(path).read_bytes(), True)
    except xml.parsers.expat.ExpatError as error:
        raise InputError(
            f"{shown(path)}:{error.lineno}: not well-formed XML "
            f"({xml.parsers.expat.ErrorString(error.code)} at column {error.offset}); "
            "give a complete SUMO route file (is it cut short?)"
        ) from None
    return RouteFile(builder.close(), tuple(lines))


def movement_of(table: Mapping[str, tuple[str, str]], vehicle: str) -> tuple[str, str]:
    """A vehicle's (approach, movement) from `movements`' table, a flow's vehicle by its
    flow; (ELSEWHERE, "") for a vehicle the table lacks."""
    found = table.get(vehicle)
    if found is None and "." in vehicle:
        found = table.get(vehicle.rsplit(".", 1)[0])
    return found or (ELSEWHERE, "")


def lane_volumes_veh_h(site: NetworkSite, interval_s: float) -> list[dict[tuple[str, str], float]]:
    """Per interval of `interval_s` from the site's begin (the last one may be short):
    the demand (veh/h) of each movement on each incoming lane that makes it, (lane,
    movement) -> veh/h, by the module docstring's rule; a movement no lane makes (a
    lane's connections say which it makes) is left out."""
    net, table = read_net(site.net_file), movements(site)
    n = max(1, math.ceil(site.duration_s / interval_s - 1e-9))
    vehicles = [dict[tuple[str, str], float]() for _ in range(n)]
    for path in site.route_files:
        for element in read_routes(path, file_sha256(path)).root:
            if element.tag not in _VEHICLES:
                continue
            where = movement_of(table, element.get("id", ""))
            if where[0] == ELSEWHERE:
                continue
            for k, count in _counts(element, site.begin_s, site.end_s, interval_s, n):
                vehicles[k][where] = vehicles[k].get(where, 0.0) + count
    lanes = _lanes_making(net, {where for counts in vehicles for where in counts})
    volumes = []
    for k, counts in enumerate(vehicles):
        length_s = min(interval_s, site.duration_s - k * interval_s)
        veh_h: dict[tuple[str, str], float] = {}
        for (approach, turn), count in counts.items():
            for lane in lanes[(approach, turn)]:
                share = count / len(lanes[(approach, turn)]) * 3600.0 / length_s
                veh_h[(lane, turn)] = veh_h.get((lane, turn), 0.0) + share
        volumes.append(veh_h)
    return volumes


def link_movements(site: NetworkSite) -> dict[int, tuple[str, str]]:
    """Each link of the site's one light -> (its incoming lane, its movement)."""
    net = read_net(site.net_file)
    out = {}
    tls_id = site.one_light("a plan designed on the demand per lane (Webster's)").tls_id
    for in_lane, out_lane, index in net.getTLS(tls_id).getConnections():
        turn = next(
            (
                TURNS.get(c.getDirection(), "")
                for c in in_lane.getOutgoing()
                if c.getToLane() == out_lane
            ),
            "",
        )
        out[index] = (in_lane.getID(), turn)
    return out


def _counts(
    element: ET.Element, begin_s: float, end_s: float, interval_s: float, n: int
) -> list[tuple[int, float]]:
    """(interval, vehicles) that a vehicle, trip or flow adds; nothing outside the period."""
    if element.tag != "flow":
        try:
            depart_s = float(element.get("depart", "nan")) - begin_s
        except ValueError:
            return []  # "triggered" and the like
        k = int(depart_s // interval_s) if 0 <= depart_s < end_s - begin_s else -1
        return [(k, 1.0)] if 0 <= k < n else []
    start_s = max(float(element.get("begin", begin_s)), begin_s) - begin_s
    stop_s = min(float(element.get("end", end_s)), end_s) - begin_s
    rate_veh_s = _flow_rate_veh_s(element, stop_s - start_s)
    out = []
    for k in range(n):
        overlap_s = min(stop_s, (k + 1) * interval_s) - max(start_s, k * interval_s)
        if overlap_s > 0:
            out.append((k, rate_veh_s * overlap_s))
    return out


def poisson_rate_veh_s(period: str) -> float | None:
    """The rate of a flow's Poisson `period="exp(rate)"` (veh/s), None for a fixed period."""
    if period.startswith("exp(") and period.endswith(")"):
        return float(period[4:-1])
    return None


def _flow_rate_veh_s(flow: ET.Element, length_s: float) -> float:
    """A flow's mean rate (veh/s) in SUMO's terms (vehsPerHour, perHour, period,
    exp(rate), probability per second, number over its begin-end)."""
    for name in ("vehsPerHour", "perHour"):
        per_hour = flow.get(name)
        if per_hour is not None:
            return float(per_hour) / 3600.0
    period = flow.get("period")
    if period is not None:
        rate = poisson_rate_veh_s(period)
        return 1.0 / float(period) if rate is None else rate
    probability = flow.get("probability")
    if probability is not None:
        return float(probability)
    number = flow.get("number")
    if number is not None and length_s > 0:
        return float(number) / length_s
    return 0.0


def _lanes_making(
    net: sumolib.net.Net, wheres: set[tuple[str, str]]
) -> dict[tuple[str, str], list[str]]:
    """(approach, movement) -> the approach's lanes with a connection of that movement."""
    lanes: dict[tuple[str, str], list[str]] = {}
    for approach, turn in wheres:
        lanes[(approach, turn)] = [
            lane.getID()
            for lane in net.getEdge(approach).getLanes()
            if any(TURNS.get(c.getDirection(), "") == turn for c in lane.getOutgoing())
        ]
    return lanes


def approach_names(site: NetworkSite) -> dict[str, str]:
    """Each incoming edge of the site's lights -> its street name in the net ("" if none)."""
    net = read_net(site.net_file)
    return {edge.getID(): edge.getName() or "" for edge in incoming_edges(net, *site.tls_ids)}


@functools.lru_cache(maxsize=4)
def read_net(net_file: Path) -> sumolib.net.Net:
    """The net, read once per process."""
    return sumolib.net.readNet(str(net_file))


def route_edges(element: ET.Element, root: ET.Element, net: sumolib.net.Net) -> list[str]:
    """The edges a vehicle, trip or flow under `root` drives (module docstring)."""
    route = element.find("route")
    if route is not None:
        return route.get("edges", "").split()
    if element.get("route"):
        named = root.find(f"route[@id='{element.get('route')}']")
        return named.get("edges", "").split() if named is not None else []
    origin, goal = element.get("from"), element.get("to")
    if origin is None or goal is None:
        return [origin] if origin else []
    return list(_shortest_path(net, origin, goal))


def incoming_edges(net: sumolib.net.Net, *tls_ids: str) -> list[sumolib.net.edge.Edge]:
    """The lights' incoming edges (sumolib edges), each once, in link order light by
    light."""
    connections = (c for tls_id in tls_ids for c in net.getTLS(tls_id).getConnections())
    return list({c[0].getEdge(): None for c in connections})


@functools.lru_cache(maxsize=4)
def _movements(
    net_file: Path,
    route_files: tuple[Path, ...],
    tls_ids: tuple[str, ...],
    contents: tuple[str, ...],
) -> dict[str, tuple[str, str]]:
    net = read_net(net_file)
    incoming = {edge.getID() for edge in incoming_edges(net, *tls_ids)}
    table: dict[str, tuple[str, str]] = {}
    for path, sha256 in zip(route_files, contents[1:], strict=True):
        routes = read_routes(path, sha256)
        for element, line in zip(routes.root, routes.lines, strict=True):
            unknown = _unknown_edge(element, net)
            if unknown is not None:
                raise InputError(
                    f"{shown(path)}:{line}: {element.tag} {element.get('id')!r} names edge "
                    f"{unknown!r}, which the network {shown(net_file)} lacks; correct the "
                    "route file, or give the network its routes were made for"
                )
            vehicle = element.get("id")
            if element.tag in _VEHICLES and vehicle:
                table[vehicle] = _movement(route_edges(element, routes.root, net), incoming, net)
    return table


def _unknown_edge(element: ET.Element, net: sumolib.net.Net) -> str | None:
    """The first edge a vehicle, trip, flow or route (or route distribution) names
    (its routes' edges, its from, to and via) that `net` lacks; None if none does."""
    if element.tag not in _NAMING_EDGES:
        return None
    named = [edge for route in element.iter("route") for edge in route.get("edges", "").split()]
    named += [element.get("from", ""), element.get("to", ""), *element.get("via", "").split()]
    return next((edge for edge in named if edge and not net.hasEdge(edge)), None)


def _movement(edges: list[str], incoming: set[str], net: sumolib.net.Net) -> tuple[str, str]:
    k = next((k for k, edge in enumerate(edges) if edge in incoming), None)
    if k is None:
        return ELSEWHERE, ""
    approach = edges[k]
    if k + 1 == len(edges):
        return approach, ""  # its trip ends on the approach
    connections = net.getEdge(approach).getOutgoing().get(net.getEdge(edges[k + 1]), [])
    turns = [TURNS.get(c.getDirection(), "") for c in connections]
    return approach, turns[0] if turns else ""


@functools.lru_cache(maxsize=4096)
def _shortest_path(net: sumolib.net.Net, origin: str, goal: str) -> tuple[str, ...]:
    path, _ = net.getShortestPath(net.getEdge(origin), net.getEdge(goal))
    return tuple(edge.getID() for edge in path or [])
