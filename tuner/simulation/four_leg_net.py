"""A four-leg junction's SUMO files (`tuner.site.four_leg`): its network, built
with netconvert, whose traffic light runs the site's phase plan, and its counts
as flows. What a SUMO-network site needs: `build_four_leg` gives the net, the
traffic light's id and the route file.

The network: the junction `TLS_ID` at the origin, and per leg an end node
`length_m` away with an approach edge `<leg>_approach` and an exit edge
`<leg>_exit`. Each lane's turns are lane-to-lane connections (a lane's lefts to
the exit's median-side lanes, its throughs and rights from the curb), and each
connection is one link of the signal, numbered in `links` order. The signal's
program (static, id "0") is each phase's green (`green_s`, protected movements
'G', permitted 'g'), then yellow on its green links, then all red; netconvert
writes it into the net (`--tllogic-files`), so the net's own program is the site's
fixed-time plan, with each green named as its phase. A static program keeps no
min or max durations: the min greens are the site file's (`four_leg_site` pairs
them with the net's green phases by name). The flows' vehicles are one vType,
`VEHICLE_TYPE`, of the site's car-following model and vType attributes.

Files are cached as `tuner.simulation.network` caches its own, keyed by what
shapes them, SUMO's version and the source of the functions that write them.
"""

from __future__ import annotations

import subprocess
from dataclasses import dataclass
from pathlib import Path

from tuner.errors import InputError
from tuner.simulation.cache import cache_dir, cache_key, write_atomically
from tuner.simulation.network import VEHICLE_TYPE, sumo_binary
from tuner.simulation.sumo_net import NetLights, read_signal
from tuner.site.four_leg import FourLeg
from tuner.site.intersection import Light, Timing
from tuner.site.movements import exit_leg, movement, parts
from tuner.site.network_site import NetworkSite
from tuner.site.signal import Signal

TLS_ID = "C"
PROGRAM_ID = "0"
NET_FILE = "network.net.xml"
ROUTE_FILE = "flows.rou.xml"


def approach_edge(leg: str) -> str:
    return f"{leg}_approach"


def exit_edge(leg: str) -> str:
    return f"{leg}_exit"


@dataclass(frozen=True)
class Link:
    """One connection the signal controls: a movement from an approach lane to an
    exit lane (SUMO's lane indexes, 0 at the curb)."""

    movement: str
    from_lane: int
    to_lane: int


@dataclass(frozen=True)
class FourLegFiles:
    """The files a SUMO-network site reads: the net, its traffic light, the flows."""

    net: Path
    tls_id: str
    routes: Path


def links(site: FourLeg) -> tuple[Link, ...]:
    """The signal's links in link-index order: by leg, lane (median to curb) and turn."""
    found = []
    for name, leg in site.legs.items():
        for i, lane in enumerate(leg.lanes):
            for turn in lane:
                serving = [k for k, other in enumerate(leg.lanes) if turn in other]
                from_median = serving.index(i)  # among the lanes of this turn
                from_curb = len(serving) - 1 - from_median
                exits = site.legs[exit_leg(movement(name, turn))].exit_lanes
                to_lane = (
                    exits - 1 - min(from_median, exits - 1)
                    if turn in "ul"
                    else min(from_curb, exits - 1)
                )
                found.append(Link(movement(name, turn), len(leg.lanes) - 1 - i, to_lane))
    return tuple(found)


def program(site: FourLeg) -> list[tuple[float, str, str]]:
    """The signal's program as (duration_s, state, name): each phase's green, its
    yellow and (when all_red_s > 0) its all red."""
    movements = [link.movement for link in links(site)]
    steps = []
    for phase in site.phases:
        green = "".join(
            "G" if m in phase.protected else "g" if m in phase.permitted else "r" for m in movements
        )
        steps.append((phase.green_s, green, phase.name))
        steps.append((site.timing.yellow_s, "".join("r" if c == "r" else "y" for c in green), ""))
        if site.timing.all_red_s > 0:
            steps.append((site.timing.all_red_s, "r" * len(green), ""))
    return steps


def _plain_xml(site: FourLeg) -> dict[str, str]:
    """netconvert's input files: nodes, edges, connections and the traffic light."""
    direction = {"north": (0, 1), "east": (1, 0), "south": (0, -1), "west": (-1, 0)}
    nodes = [f'  <node id="{TLS_ID}" x="0.00" y="0.00" type="traffic_light" tlType="static"/>']
    edges = []
    for name, leg in site.legs.items():
        dx, dy = direction[name]
        nodes.append(
            f'  <node id="{name}_end" x="{dx * leg.length_m:.2f}" '
            f'y="{dy * leg.length_m:.2f}" type="priority"/>'
        )
        ends = (
            (approach_edge(name), f"{name}_end", TLS_ID, len(leg.lanes)),
            (exit_edge(name), TLS_ID, f"{name}_end", leg.exit_lanes),
        )
        for edge, start, end, lanes in ends:
            if lanes:
                edges.append(
                    f'  <edge id="{edge}" from="{start}" to="{end}" numLanes="{lanes}" '
                    f'speed="{leg.speed_limit_m_s}"/>'
                )
    connections = [
        f'  <connection from="{approach_edge(parts(link.movement)[0])}" '
        f'to="{exit_edge(exit_leg(link.movement))}" '
        f'fromLane="{link.from_lane}" toLane="{link.to_lane}"'
        for link in links(site)
    ]
    logic = [f'  <tlLogic id="{TLS_ID}" type="static" programID="{PROGRAM_ID}" offset="0">']
    for duration_s, state, name in program(site):
        named = f' name="{name}"' if name else ""
        logic.append(f'    <phase duration="{duration_s!r}" state="{state}"{named}/>')
    logic.append("  </tlLogic>")
    signal = [f'{c} tl="{TLS_ID}" linkIndex="{k}"/>' for k, c in enumerate(connections)]
    return {
        "nodes.nod.xml": "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n",
        "edges.edg.xml": "<edges>\n" + "\n".join(edges) + "\n</edges>\n",
        "connections.con.xml": "<connections>\n"
        + "\n".join(f"{c}/>" for c in connections)
        + "\n</connections>\n",
        "signal.tll.xml": "<tlLogics>\n" + "\n".join(logic + signal) + "\n</tlLogics>\n",
    }


def build_net(site: FourLeg) -> Path:
    """Run netconvert once per legs, phases and timings; return the cached net."""
    key = cache_key(__name__, site.legs, site.phases, site.timing)
    directory = cache_dir() / f"four-leg-net-{key}"

    def write(tmp: Path) -> None:
        for name, text in _plain_xml(site).items():
            (tmp / name).write_text(text)
        subprocess.run(
            [
                sumo_binary("netconvert"),
                "--node-files",
                "nodes.nod.xml",
                "--edge-files",
                "edges.edg.xml",
                "--connection-files",
                "connections.con.xml",
                "--tllogic-files",
                "signal.tll.xml",
                "--no-turnarounds",
                "true",
                "--output-file",
                NET_FILE,
            ],
            cwd=tmp,
            check=True,
            capture_output=True,
            timeout=120,
        )

    write_atomically(directory, write)
    return directory / NET_FILE


def _routes(site: FourLeg, group_scale: dict[str, float]) -> str:
    """Poisson arrivals: one flow per interval, approach and movement with
    exponential headways (`period="exp(rate)"`), sorted by begin time as SUMO
    requires, each on the route from its approach to its exit."""
    flows = site.counts.flows(site.approach_scale(group_scale))
    model = site.simulation.car_following_model
    vehicle = "".join(f' {k}="{v:g}"' for k, v in site.simulation.vehicle.items())
    lines = ["<routes>", f'  <vType id="{VEHICLE_TYPE}" carFollowModel="{model}"{vehicle}/>']
    for name in dict.fromkeys(flow[2] for flow in flows):
        edges = f"{approach_edge(parts(name)[0])} {exit_edge(exit_leg(name))}"
        lines.append(f'  <route id="{name}" edges="{edges}"/>')
    for begin_s, end_s, name, veh_h in flows:
        k = round(begin_s / site.counts.interval_s)
        lines.append(
            f'  <flow id="{name}.{k}" type="{VEHICLE_TYPE}" route="{name}" begin="{begin_s:g}" '
            f'end="{end_s:g}" period="exp({veh_h / 3600.0:.9f})" departLane="best" '
            'departSpeed="max"/>'
        )
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def build_four_leg(site: FourLeg, group_scale: dict[str, float] | None = None) -> FourLegFiles:
    """The site's net and its flows, each street group's counts scaled by
    `group_scale` (1 for a group left out); written once each."""
    net = build_net(site)
    scale = site.approach_scale(group_scale or {})
    vehicles = (site.simulation.car_following_model, site.simulation.vehicle)
    key = cache_key(__name__, site.counts, scale, vehicles)
    directory = cache_dir() / f"four-leg-routes-{key}"

    def write(tmp: Path) -> None:
        (tmp / ROUTE_FILE).write_text(_routes(site, group_scale or {}))

    write_atomically(directory, write)
    return FourLegFiles(net, TLS_ID, directory / ROUTE_FILE)


def four_leg_site(site: FourLeg) -> NetworkSite:
    """The junction as a SUMO-network site: its net, traffic light and flows
    (`build_four_leg`), the period of its counts, its timings with each green
    phase's min green (`min_greens_s`), its step length and its street groups
    (each approach's edge)."""
    files = build_four_leg(site)
    timing = Timing(
        min_green_s=min_greens_s(site, read_signal(files.net, files.tls_id)),
        yellow_s=site.timing.yellow_s,
        all_red_s=site.timing.all_red_s,
        gap_s=site.timing.gap_s,
        max_green_upper_bound_s=site.timing.max_green_upper_bound_s,
    )
    groups = {name: tuple(approach_edge(leg) for leg in legs) for name, legs in site.groups.items()}
    return NetworkSite(
        files.net,
        (Light(files.tls_id, timing, NetLights(files.net).program_greens(files.tls_id)[1]),),
        (files.routes,),
        0.0,
        site.counts.duration_s,
        site.simulation.step_length_s,
        groups,
    )


def min_greens_s(site: FourLeg, signal: Signal) -> tuple[float, ...]:
    """Each green phase's min green in the net's program order, from the site's
    phase of the same name (netconvert drops minDur from a static program);
    InputError unless the net shows the site's phases in the site's order."""
    shown, planned = [p.name for p in signal.phases], [p.name for p in site.phases]
    if shown != planned:
        raise InputError(
            f"{site.name}: the built net's signal {signal.tls_id!r} shows the green phases "
            f"{', '.join(shown)}, not the [[phase]] plan {', '.join(planned)}, so their min "
            f"greens cannot be paired; delete {cache_dir()} to rebuild it"
        )
    return tuple(p.min_green_s for p in site.phases)
