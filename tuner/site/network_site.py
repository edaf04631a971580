"""A site given as a SUMO network: a `.net.xml`, the traffic light tuner controls, the
route files that are its demand as given, and the simulated period.

An intersection file with a [network] table is one, and so is a four-leg junction
once netconvert has built it (`tuner.simulation.sites.load_site` reads every kind
of intersection file). Paths are relative to the file. The
[timing] table holds one min green per green phase of the light, in program order
(`tuner.simulation.sumo_net` reads the phases), and the yellow, all-red, gap and
upper bound shared by all phases; the optional [groups] table names the street groups
the robustness stage scales (group = [incoming edge ids of the light]).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tuner.config import Table
from tuner.paths import file_sha256
from tuner.site.intersection import Timing

# The paper's stop-bar loop length (scenarios/intersections/*.toml geometry).
STOP_BAR_DETECTOR_M = 5.0


@dataclass(frozen=True)
class NetworkSite:
    """A SUMO network's signalised intersection and its demand as route files;
    `groups` names its street groups (name -> incoming edge ids), where known."""

    net_file: Path
    tls_id: str
    route_files: tuple[Path, ...]
    begin_s: float
    end_s: float
    timing: Timing
    step_length_s: float = 1.0  # SUMO's default, as RESCO runs it
    groups: dict[str, tuple[str, ...]] = field(default_factory=dict)
    design_route_files: tuple[Path, ...] = ()  # see design_routes

    @property
    def duration_s(self) -> float:
        return self.end_s - self.begin_s

    @property
    def design_routes(self) -> tuple[Path, ...]:
        """The route files a computed plan (Webster's) is designed on: the site's own,
        also when the robustness stage runs it on resampled ones."""
        return self.design_route_files or self.route_files

    def record(self) -> dict[str, Any]:
        """The site as simulated at its own demand, as plain data for a results
        identity: its files by content (sha256), so a study moved with its files stays
        the same study; its groups left out (the robustness stage records them)."""
        record = dataclasses.asdict(self)
        del record["groups"], record["design_route_files"]
        record["net_file"] = file_sha256(self.net_file)
        record["route_files"] = [file_sha256(path) for path in self.route_files]
        return record


def read_network_site(table: Table, folder: Path) -> NetworkSite:
    """The site of an intersection file with a [network] table; `folder` is the file's."""
    table.allow(("network", "timing", "simulation", "groups"), "table")
    network = table.table("network")
    network.allow(("net_file", "tls_id", "route_files", "begin_s", "end_s"))
    net_file = _existing(network, "net_file", folder)
    routes = network.strings("route_files")
    network.check(len(routes) > 0, "route_files", "give at least one route file")
    route_files = tuple(_existing(network, "route_files", folder, name) for name in routes)
    begin_s = network.number("begin_s", ge=0)
    end_s = network.number("end_s")
    network.check(end_s > begin_s, "end_s", f"must be after begin_s = {begin_s:g}")
    timing_table = table.table("timing")
    timing = timing_table.to(Timing)
    timing.validate(timing_table)
    simulation = table.table("simulation", Table({}, table.file, "simulation"))
    simulation.allow(("step_length_s",))
    step_s = simulation.number("step_length_s", 1.0, gt=0)
    return NetworkSite(
        net_file,
        network.string("tls_id"),
        route_files,
        begin_s,
        end_s,
        timing,
        step_s,
        _groups(table),
    )


def _groups(table: Table) -> dict[str, tuple[str, ...]]:
    """[groups]: street group -> the signal's incoming edges it holds (checked against
    the net when a scaled demand is built: `tuner.simulation.site_demand`)."""
    if "groups" not in table:
        return {}
    groups_table = table.table("groups")
    groups: dict[str, tuple[str, ...]] = {}
    seen: dict[str, str] = {}  # edge -> its group
    for name in groups_table.data:
        edges = groups_table.strings(name)
        groups_table.check(len(edges) > 0, name, "give at least one incoming edge id")
        for edge in edges:
            groups_table.check(
                edge not in seen,
                name,
                f"edge {edge!r} is also in group {seen.get(edge)}",
                "put each edge in one group",
            )
            seen[edge] = name
        groups[name] = edges
    return groups


def _existing(table: Table, key: str, folder: Path, name: str | None = None) -> Path:
    path = (folder / (name if name is not None else table.string(key))).resolve()
    table.check(path.is_file(), key, f"no file {path}", "give a path relative to this file")
    return path
