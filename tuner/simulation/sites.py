"""Any intersection file as the site a simulation runs (`load_site`): the paper's
template (an `Intersection`), a SUMO network's signal or a four-leg junction (a
`NetworkSite`, the junction's net and flows built with netconvert and cached:
`tuner.simulation.four_leg_net`); one model, so one simulation loop, for both
of the latter."""

from __future__ import annotations

from pathlib import Path

from tuner.config import read_toml
from tuner.simulation.four_leg_net import four_leg_site
from tuner.simulation.sumo_net import NetLights
from tuner.site.four_leg import load_four_leg
from tuner.site.intersection import (
    FOUR_LEG,
    INTERSECTION_FILE,
    NETWORK,
    intersection_path,
    load_intersection,
    site_kind,
)
from tuner.site.network_site import read_network_site
from tuner.site.site import Site


def load_site(name_or_path: Path | str = INTERSECTION_FILE) -> Site:
    """Read and validate an intersection file of any kind, by name or path."""
    path = intersection_path(name_or_path)
    table = read_toml(path, "intersection")
    kind = site_kind(table)
    if kind == NETWORK:
        return read_network_site(table, path.parent, NetLights)
    if kind == FOUR_LEG:
        return four_leg_site(load_four_leg(path))
    return load_intersection(path)
