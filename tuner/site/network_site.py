"""A site given as a SUMO network: a `.net.xml`, the traffic lights tuner controls
(`Light`: one, several or all of the net's; the others keep their programs), the
route files that are its demand as given, and the simulated period.

An intersection file with a [network] table is one, and so is a four-leg junction
once netconvert has built it (`tuner.simulation.sites.load_site` reads every kind
of intersection file). Paths are relative to the file. [network] names the lights:
`tls_id = "id"` (one), `tls_ids = ["a", "b"]` or `tls_ids = "all"`. The [timing]
table holds the yellow, all-red, gap and upper bound shared by every phase, and each
green phase's min green in program order (`tuner.simulation.sumo_net` reads the
phases): `min_green_s = [...]` for a site of one light, or a table
`[timing.min_green_s]` of light id = [...]; a light not given one takes its program's
minDur per phase (netconvert's 5 s where the program gives none). The optional
[groups] table names the street groups the robustness stage scales (group =
[incoming edge ids of the lights]), or `by = "heading"` groups every incoming edge
by its heading at the light: north-south and east-west.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from tuner.config import Table
from tuner.errors import InputError
from tuner.paths import file_sha256
from tuner.site.intersection import FixedLight, Light, Timing

# The paper's stop-bar loop length (scenarios/intersections/*.toml geometry).
STOP_BAR_DETECTOR_M = 5.0


@dataclass(frozen=True)
class NetworkSite:
    """A SUMO network's signalised intersections and its demand as route files;
    `groups` names its street groups (name -> incoming edge ids), where known."""

    net_file: Path
    lights: tuple[Light, ...]
    route_files: tuple[Path, ...]
    begin_s: float
    end_s: float
    step_length_s: float = 1.0  # SUMO's default, as RESCO runs it
    groups: dict[str, tuple[str, ...]] = field(default_factory=dict)
    design_route_files: tuple[Path, ...] = ()  # see design_routes

    # As a `tuner.site.site.Site`: its route files as demand, its lights' programs.
    own_demand = True
    paper_template = False
    platoons_from_entry = False

    @property
    def fixed_lights(self) -> tuple[FixedLight, ...]:
        return ()  # the net's other lights keep its own programs

    @property
    def duration_s(self) -> float:
        return self.end_s - self.begin_s

    @property
    def tls_ids(self) -> tuple[str, ...]:
        return tuple(light.tls_id for light in self.lights)

    def one_light(self, feature: str) -> Light:
        """The site's light, for a `feature` that serves one light only; InputError
        naming the feature on a site of several."""
        if len(self.lights) != 1:
            raise InputError(
                f"{feature} serves a site of one traffic light; this site controls "
                f"{len(self.lights)} ({', '.join(self.tls_ids)}): name one in [network] tls_id"
            )
        return self.lights[0]

    @property
    def design_routes(self) -> tuple[Path, ...]:
        """The route files a computed plan (Webster's) is designed on: the site's own,
        also when the robustness stage runs it on resampled ones."""
        return self.design_route_files or self.route_files

    def record(self) -> dict[str, Any]:
        """The site as simulated at its own demand, as plain data for a results
        identity: its files by content (sha256), so a study moved with its files stays
        the same study; its groups left out (the robustness stage records them)."""
        record: dict[str, Any] = {"net_file": file_sha256(self.net_file)}
        if len(self.lights) == 1:  # as recorded before sites held several lights
            record["tls_id"] = self.lights[0].tls_id
        else:
            record["lights"] = [
                {"tls_id": light.tls_id, "timing": dataclasses.asdict(light.timing)}
                for light in self.lights
            ]
        record["route_files"] = [file_sha256(path) for path in self.route_files]
        record["begin_s"], record["end_s"] = self.begin_s, self.end_s
        if len(self.lights) == 1:
            record["timing"] = dataclasses.asdict(self.lights[0].timing)
        record["step_length_s"] = self.step_length_s
        return record


class NetLights(Protocol):
    """What reading a site needs of its net (`tuner.simulation.sumo_net` gives it):
    its traffic lights' ids, and of one light each green phase's min green (minDur, or
    netconvert's default) and duration in its program; and the compass heading of each
    incoming edge of some lights."""

    def ids(self) -> list[str]: ...

    def program_greens(self, tls_id: str) -> tuple[tuple[float, ...], tuple[float, ...]]: ...

    def headings_deg(self, tls_ids: tuple[str, ...]) -> dict[str, float]: ...


def read_network_site(
    table: Table, folder: Path, net_lights: Callable[[Path], NetLights]
) -> NetworkSite:
    """The site of an intersection file with a [network] table; `folder` is the file's,
    `net_lights` reads a net's lights."""
    table.allow(("network", "timing", "simulation", "groups"), "table")
    network = table.table("network")
    network.allow(("net_file", "tls_id", "tls_ids", "route_files", "begin_s", "end_s"))
    net_file = _existing(network, "net_file", folder)
    routes = network.strings("route_files")
    network.check(len(routes) > 0, "route_files", "give at least one route file")
    route_files = tuple(_existing(network, "route_files", folder, name) for name in routes)
    begin_s = network.number("begin_s", ge=0)
    end_s = network.number("end_s")
    network.check(end_s > begin_s, "end_s", f"must be after begin_s = {begin_s:g}")
    net = net_lights(net_file)
    tls_ids = _tls_ids(network, net.ids())
    lights = _lights(table.table("timing"), tls_ids, net)
    simulation = table.table("simulation", Table({}, table.file, "simulation"))
    simulation.allow(("step_length_s",))
    step_s = simulation.number("step_length_s", 1.0, gt=0)
    groups = _groups(table, tls_ids, net)
    return NetworkSite(net_file, lights, route_files, begin_s, end_s, step_s, groups)


def _tls_ids(network: Table, known: list[str]) -> tuple[str, ...]:
    """[network] tls_id (one light) or tls_ids (a list, or "all" of the net's)."""
    network.check(
        ("tls_id" in network) != ("tls_ids" in network),
        "tls_ids",
        'give tls_id (one light) or tls_ids (a list, or "all"), not both or neither',
    )
    listing = f"the net's are {', '.join(known) or 'none: choose a net with traffic lights'}"
    if "tls_id" in network:
        ids: tuple[str, ...] = (network.string("tls_id"),)
        key = "tls_id"
    elif network.data["tls_ids"] == "all":
        network.check(
            bool(known), "tls_ids", "the net has no traffic light", "choose a net with one"
        )
        return tuple(known)
    else:
        ids, key = network.strings("tls_ids"), "tls_ids"
        network.check(len(ids) > 0, key, "empty", 'name at least one light, or write "all"')
    for tls_id in ids:
        network.check(tls_id in known, key, f"no traffic light {tls_id!r} in the net", listing)
    return ids


def _lights(timing_table: Table, tls_ids: tuple[str, ...], net: NetLights) -> tuple[Light, ...]:
    """Each light with its timing: the shared constants of [timing], and its min greens
    (given, or its program's)."""
    given = timing_table.data.get("min_green_s")
    shared = {key: value for key, value in timing_table.data.items() if key != "min_green_s"}
    per_light: Table | None = None
    if isinstance(given, dict):
        per_light = timing_table.table("min_green_s")
        per_light.allow(tls_ids, "light")
    elif given is not None:
        timing_table.check(
            len(tls_ids) == 1,
            "min_green_s",
            f"a list serves one light; this site controls {len(tls_ids)}",
            "give a table [timing.min_green_s] of light id = [min greens], or none (programs')",
        )
    lights = []
    for tls_id in tls_ids:
        program_min_s, program_green_s = net.program_greens(tls_id)
        if per_light is not None and tls_id in per_light:
            min_green_s = per_light.numbers(tls_id)
            where = per_light
        elif given is not None and per_light is None:
            min_green_s = timing_table.numbers("min_green_s")
            where = timing_table
        else:
            min_green_s, where = program_min_s, timing_table
        key = "min_green_s" if where is timing_table else tls_id
        where.check(
            len(min_green_s) == len(program_min_s),
            key,
            f"{len(min_green_s)} values for the {len(program_min_s)} green phases of {tls_id!r}",
            "give one per phase",
        )
        data = {**shared, "min_green_s": list(min_green_s)}
        light_table = Table(data, timing_table.file, timing_table.name)
        timing = light_table.to(Timing)
        timing.validate(light_table)
        lights.append(Light(tls_id, timing, program_green_s))
    return tuple(lights)


def _groups(table: Table, tls_ids: tuple[str, ...], net: NetLights) -> dict[str, tuple[str, ...]]:
    """[groups]: street group -> the lights' incoming edges it holds (checked against
    the net when a scaled demand is built: `tuner.simulation.site_demand`), or
    `by = "heading"`: `by_heading`."""
    if "groups" not in table:
        return {}
    groups_table = table.table("groups")
    if "by" in groups_table.data:
        groups_table.allow(("by",))
        by = groups_table.string("by")
        groups_table.check(by == "heading", "by", f'unknown {by!r}; choose "heading"')
        return by_heading(net.headings_deg(tls_ids))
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


def by_heading(headings_deg: dict[str, float]) -> dict[str, tuple[str, ...]]:
    """The incoming edges heading within 45 degrees of north or south, and of east or
    west (exactly 45 off: north-south), each group sorted; an empty group left out."""
    groups: dict[str, list[str]] = {"north-south": [], "east-west": []}
    for edge, heading in sorted(headings_deg.items()):
        off_north_south_deg = min(heading % 180, 180 - heading % 180)
        groups["north-south" if off_north_south_deg <= 45 else "east-west"].append(edge)
    return {name: tuple(edges) for name, edges in groups.items() if edges}


def _existing(table: Table, key: str, folder: Path, name: str | None = None) -> Path:
    path = (folder / (name if name is not None else table.string(key))).resolve()
    table.check(path.is_file(), key, f"no file {path}", "give a path relative to this file")
    return path
