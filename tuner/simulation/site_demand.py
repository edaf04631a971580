"""A SUMO-network site's demand scaled per street group, for the robustness stage's
+-20 % design: its route files resampled with an explicit seed.

A vehicle belongs to the group of its approach, the first incoming edge of the
signal on its way (`tuner.simulation.approaches`); one that never reaches the
signal is left as it is.
A group scaled by s keeps each of its vehicles floor(s) times and once more with
probability s - floor(s) (so 0.8 drops one in five at random, 1.2 adds a copy of one
in five); a copy departs within `COPY_SHIFT_S` of its original, drawn uniformly (and
within the simulated period), so that no two vehicles are inserted at once where
there was one, and the 15-minute profile of the demand is kept. A `<flow>` has its
rate scaled instead (vehsPerHour, perHour, probability, number, the rate of a Poisson
`period="exp(rate)"`; a fixed period divided). Vehicles are written sorted by
departure, as SUMO reads them. The same site, scales and seed give the same files:
every controller run on a seed sees the same vehicles (common random numbers).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
import sumolib

from tuner.errors import InputError
from tuner.paths import file_sha256
from tuner.simulation.approaches import (
    check_routes,
    incoming_edges,
    poisson_rate_veh_s,
    read_net,
    route_edges,
)
from tuner.simulation.cache import cache_dir, cache_key, write_atomically
from tuner.site.network_site import NetworkSite

COPY_SHIFT_S = 60.0  # a copy departs within +-this of its original
ET.register_namespace("xsi", "http://www.w3.org/2001/XMLSchema-instance")  # kept as written
_VEHICLES = ("vehicle", "trip")
_RATES = ("vehsPerHour", "perHour", "probability", "number")


def scaled_site(site: NetworkSite, group_scale: Mapping[str, float], seed: int) -> NetworkSite:
    """`site` with its route files scaled by `group_scale` (group name -> factor;
    1 for a group left out), drawn with `seed`; written once, in the cache."""
    unknown = sorted(set(group_scale) - set(site.groups))
    if unknown:
        raise InputError(
            f"groups: {', '.join(site.tls_ids)} has no street group {unknown[0]!r}; known: "
            f"{', '.join(site.groups) or 'none'}"
        )
    scale = {group: float(group_scale.get(group, 1.0)) for group in site.groups}
    if all(value == 1.0 for value in scale.values()):
        return site
    contents = [file_sha256(path) for path in (site.net_file, *site.route_files)]
    key = cache_key(__name__, contents, site.tls_ids, site.groups, scale, seed)
    folder = cache_dir() / f"demand-{key}"
    names = [f"scaled{k}.rou.xml" for k in range(len(site.route_files))]

    def write(tmp: Path) -> None:
        check_routes(site)  # one line for a bad route file, before it is resampled here
        net = read_net(site.net_file)
        edge_group = _edge_groups(net, site)
        rng = np.random.default_rng([seed, 20])  # a stream of its own: 20, "resampled demand"
        for source, name in zip(site.route_files, names):
            tree = ET.parse(source)
            root = tree.getroot()
            group_of = functools.partial(_group_of, root=root, net=net, edge_group=edge_group)
            scale_routes(root, group_of, scale, rng, (site.begin_s, site.end_s))
            tree.write(tmp / name, encoding="unicode", xml_declaration=True)

    write_atomically(folder, write)
    return dataclasses.replace(
        site,
        route_files=tuple(folder / name for name in names),
        design_route_files=site.design_routes,
    )


def _edge_groups(net: sumolib.net.Net, site: NetworkSite) -> dict[str, str]:
    """Incoming edge id -> its group; InputError for an edge entering no light of the site."""
    incoming = {edge.getID() for edge in incoming_edges(net, *site.tls_ids)}
    edge_group: dict[str, str] = {}
    for group, edges in site.groups.items():
        for edge in edges:
            if edge not in incoming:
                raise InputError(
                    f"groups.{group}: {edge!r} is not an incoming edge of "
                    f"{', '.join(site.tls_ids)}; its incoming edges: "
                    f"{', '.join(sorted(incoming))}"
                )
            edge_group[edge] = group
    return edge_group


def _group_of(
    element: ET.Element, root: ET.Element, net: sumolib.net.Net, edge_group: Mapping[str, str]
) -> str | None:
    """The group of a vehicle, trip or flow: its first incoming edge's; None if none."""
    edges = route_edges(element, root, net)
    return next((edge_group[e] for e in edges if e in edge_group), None)


def scale_routes(
    root: ET.Element,
    group_of: Callable[[ET.Element], str | None],
    scale: Mapping[str, float],
    rng: np.random.Generator,
    period_s: tuple[float, float],
) -> None:
    """Resample the vehicles and flows under `root` in place (module docstring);
    `group_of(element)` names an element's group (None: not scaled); a copy departs
    within the simulated `period_s` (begin, end)."""
    kept: list[ET.Element] = []
    for element in list(root):
        if element.tag not in (*_VEHICLES, "flow"):
            continue
        root.remove(element)
        group = group_of(element)
        factor = 1.0 if group is None else scale.get(group, 1.0)
        if element.tag == "flow":
            kept.append(_scaled_flow(element, factor))
            continue
        copies = math.floor(factor) + int(rng.random() < factor - math.floor(factor))
        for k in range(copies):
            vehicle = element if k == 0 else _copy(element, k, rng, period_s)
            kept.append(vehicle)
    kept.sort(key=_depart_s)  # stable: a file's own order among equal departures
    root.extend(kept)


def _copy(
    element: ET.Element, k: int, rng: np.random.Generator, period_s: tuple[float, float]
) -> ET.Element:
    copy = ET.fromstring(ET.tostring(element))
    copy.set("id", f"{element.get('id')}#copy{k}")
    depart_s = float(element.attrib["depart"]) + rng.uniform(-COPY_SHIFT_S, COPY_SHIFT_S)
    begin_s, end_s = period_s  # SUMO loads no vehicle departing outside it
    copy.set("depart", f"{min(max(depart_s, begin_s), end_s - 1.0):.2f}")
    return copy


def _scaled_flow(flow: ET.Element, factor: float) -> ET.Element:
    for name in _RATES:
        written = flow.get(name)
        if written is not None:
            value = float(written) * factor
            value = min(value, 1.0) if name == "probability" else value
            flow.set(name, str(round(value)) if name == "number" else f"{value:.6g}")
    period = flow.get("period")
    rate = None if period is None else poisson_rate_veh_s(period)
    if rate is not None:
        flow.set("period", f"exp({rate * factor:.9g})")
    elif period is not None:
        flow.set("period", f"{float(period) / factor:.6g}")
    return flow


def _depart_s(element: ET.Element) -> float:
    depart = element.get("depart") or element.get("begin") or "0"
    try:
        return float(depart)
    except ValueError:
        return 0.0  # "triggered" and the like: first, as SUMO reads them
