"""Which approach of a SUMO-network site's signal each vehicle comes in on, and which
movement it makes there, read from the net (sumolib) and the route files.

A vehicle's approach is the first incoming edge of the signal on its way: its
route's edges, or for a `<trip>` the shortest path from its `from` to its `to`
edge (sumolib, by length: at a single junction there is one way through it). Its
movement is the direction of the connection from that edge to the next one on its
way, as netconvert classifies it (`dir`: s through, l and L left, r and R right,
t u-turn). A vehicle of a `<flow>` is its flow's (SUMO names it `<flow id>.<n>`).
The street groups of the robustness stage use the same rule
(`tuner.simulation.site_demand`).
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from pathlib import Path

import sumolib

from tuner.paths import file_sha256
from tuner.site.network_site import NetworkSite

ELSEWHERE = ""  # the approach of a vehicle that never reaches the signal
TURNS = {"s": "through", "l": "left", "L": "left", "r": "right", "R": "right", "t": "u-turn"}
_VEHICLES = ("vehicle", "trip", "flow")


def movements(site: NetworkSite) -> dict[str, tuple[str, str]]:
    """Vehicle or flow id -> (approach edge id, movement) over the site's route files;
    (ELSEWHERE, "") for one that never reaches the signal."""
    contents = tuple(file_sha256(path) for path in (site.net_file, *site.route_files))
    return _movements(site.net_file, site.route_files, site.tls_id, contents)


def movement_of(table: dict[str, tuple[str, str]], vehicle: str) -> tuple[str, str]:
    """A vehicle's (approach, movement) from `movements`' table, a flow's vehicle by its
    flow; (ELSEWHERE, "") for a vehicle the table lacks."""
    found = table.get(vehicle)
    if found is None and "." in vehicle:
        found = table.get(vehicle.rsplit(".", 1)[0])
    return found or (ELSEWHERE, "")


def approach_names(site: NetworkSite) -> dict[str, str]:
    """Each incoming edge of the signal -> its street name in the net ("" if none)."""
    net = read_net(site.net_file)
    return {edge.getID(): edge.getName() or "" for edge in _incoming(net, site.tls_id)}


@functools.lru_cache(maxsize=4)
def read_net(net_file: Path):
    """The net, read once per process."""
    return sumolib.net.readNet(str(net_file))


def route_edges(element: ET.Element, root: ET.Element, net) -> list[str]:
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


def _incoming(net, tls_id: str) -> list:
    return list({c[0].getEdge(): None for c in net.getTLS(tls_id).getConnections()})


@functools.lru_cache(maxsize=4)
def _movements(net_file: Path, route_files: tuple[Path, ...], tls_id: str,
               contents: tuple[str, ...]) -> dict[str, tuple[str, str]]:  # fmt: skip
    net = read_net(net_file)
    incoming = {edge.getID() for edge in _incoming(net, tls_id)}
    table = {}
    for path in route_files:
        root = ET.parse(path).getroot()
        for element in root:
            if element.tag in _VEHICLES and element.get("id"):
                table[element.get("id")] = _movement(route_edges(element, root, net),
                                                     incoming, net)  # fmt: skip
    return table


def _movement(edges: list[str], incoming: set[str], net) -> tuple[str, str]:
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
def _shortest_path(net, origin: str, goal: str) -> tuple[str, ...]:
    path, _ = net.getShortestPath(net.getEdge(origin), net.getEdge(goal))
    return tuple(edge.getID() for edge in path or [])
