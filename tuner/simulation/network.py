"""SUMO input files for one scenario: network, detectors, signal programs, demand.

Files are written once into a cache directory named by the hash of everything
that shapes them (`tuner.simulation.cache`), with a `.sumocfg` beside them, so
`sumo-gui scenario.sumocfg`
opens the scenario as it is (there SUMO's own actuated program with the paper's
timings stands in for tuner's controller). One of SUMO's programs with tuned
parameters (`sumo_programs`) is a small extra file per run (`program_additional`),
so the cache does not grow with the parameter sets a search tries.

Edge and detector ids used by the simulation are the constants below; the subject
signal (its links, phases and their lanes) is read from the built network
(`subject_signal`), a SUMO-network site's lights from its net (`site_signals`), and
they travel with the files (`ScenarioFiles.signals`).

"""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from tuner.controllers import registry, sumo_programs
from tuner.errors import InputError
from tuner.paths import file_sha256
from tuner.simulation import approaches, simulator
from tuner.simulation.cache import cache_dir, cache_key, write_atomically
from tuner.simulation.sumo_net import read_signal
from tuner.site import network_site
from tuner.site.demand import Demand
from tuner.site.intersection import SUBJECT_TLS, UPSTREAM_TLS, FixedLight, Intersection, Light
from tuner.site.network_site import NetworkSite
from tuner.site.profile import Profile
from tuner.site.signal import Signal
from tuner.site.site import Site
from tuner.vocabulary import STREETS

APPROACH = {"major": "major_approach", "minor": "minor_approach"}
EXIT = {"major": "major_exit", "minor": "minor_exit"}
QUEUE_DETECTOR = {street: f"{street}_queue" for street in STREETS}
SERVED_DETECTOR = {street: f"{street}_served" for street in STREETS}
ENTRY_DETECTOR = "major_approach_entry"
# Queued: at or below 10 km/h, the paper's (and VISSIM's default) queue speed.
QUEUE_SPEED_M_S = 10.0 / 3.6
# VISSIM's default max clear distance between vehicles of one queue.
QUEUE_MAX_GAP_M = 20.0
VEHICLE_TYPE = "car"
# SUMO's names for the programs' parameters ("minTimeloss" with a small l; SUMO 1.28
# silently ignores the documented "minTimeLoss").
_SUMO_KEYS = {
    "max_gap_s": "max-gap",
    "detector_gap_s": "detector-gap",
    "passing_time_s": "passing-time",
    "detector_range_m": "detectorRange",
    "min_time_loss_s": "minTimeloss",
}


def sumo_binary(name: str) -> str:
    """Path of one of the SUMO programs tuner runs (`tuner.simulation.simulator`: the
    eclipse-sumo wheel's unless TUNER_SUMO_HOME names another install)."""
    return simulator.binary(name)


def sumo_version() -> str:
    """The SUMO tuner runs, as the first line of its `--version` names it after any
    "Version" ("Eclipse SUMO sumo 1.28.0", "1.9.2"): what reports print and
    calibrations record."""
    return simulator.version_line().split("Version")[-1].strip()


def stop_bar_detector(lane: str) -> str:
    """The id of the stop-bar presence loop on an incoming lane of the subject signal."""
    return f"stop_bar.{lane}"


def queue_detector(lane: str) -> str:
    """The id of the queue detector on an incoming lane of a SUMO-network site's signal."""
    return f"queue.{lane}"


@dataclass(frozen=True)
class ScenarioFiles:
    """Paths of one scenario's SUMO files; the signals tuner controls, they were written
    for (the paper's subject; a SUMO-network site's lights, in the site's order);
    the streets measured apart (the paper's; none on a SUMO-network site), the
    fixed-time lights tuner writes a plan for (the upstream signal), the time the
    simulation begins and whether each run needs a fresh process
    (`tuner.simulation.fresh_process`: a SUMO-network site's, whose results depend
    on the process's history); on a
    SUMO-network site, each vehicle's approach and movement (`approaches.movements`)."""

    directory: Path
    signals: tuple[Signal, ...]
    streets: tuple[str, ...]
    fixed_tls: tuple[str, ...]
    begin_s: float
    fresh_process: bool = False
    # every vehicle enters an incoming lane at its start, never inserted part-way along
    # it (tuner's own flows); a route file may insert one anywhere
    enters_at_lane_start: bool = False
    movements: Mapping[str, tuple[str, str]] = dataclasses.field(
        default_factory=dict, compare=False
    )

    @property
    def signal(self) -> Signal:
        """The first signal: the paper's subject, or a one-light site's light."""
        return self.signals[0]

    @property
    def sumocfg(self) -> Path:
        return self.directory / "scenario.sumocfg"

    @property
    def net(self) -> Path:
        return self.directory / "network.net.xml"

    @property
    def additional(self) -> Path:
        """Detectors and the signal programs the scenario starts with."""
        return self.directory / "signals_detectors.add.xml"


def _nodes_and_edges(intersection: Intersection) -> tuple[str, str, str]:
    g = intersection.geometry
    entry_x = -(g.upstream_distance_m + g.upstream_entry_m)
    nodes = [
        ("major_entry", entry_x, 0.0, "priority"),
        (UPSTREAM_TLS, -g.upstream_distance_m, 0.0, "traffic_light"),
        ("lane_drop", -g.major_approach_m, 0.0, "zipper"),
        (SUBJECT_TLS, 0.0, 0.0, "traffic_light"),
        ("major_end", g.exit_m, 0.0, "priority"),
        ("minor_entry", 0.0, g.minor_approach_m, "priority"),
        ("minor_end", 0.0, -g.exit_m, "priority"),
    ]
    edges = [
        ("major_upstream", "major_entry", UPSTREAM_TLS, 2),
        ("major_two_lane", UPSTREAM_TLS, "lane_drop", 2),
        (APPROACH["major"], "lane_drop", SUBJECT_TLS, 1),
        (EXIT["major"], SUBJECT_TLS, "major_end", 1),
        (APPROACH["minor"], "minor_entry", SUBJECT_TLS, 1),
        (EXIT["minor"], SUBJECT_TLS, "minor_end", 1),
    ]
    nod = "\n".join(
        f'  <node id="{n}" x="{x:.2f}" y="{y:.2f}" type="{t}"/>' for n, x, y, t in nodes
    )
    edg = "\n".join(
        f'  <edge id="{e}" from="{a}" to="{b}" numLanes="{lanes}" speed="{g.speed_limit_m_s}"/>'
        for e, a, b, lanes in edges
    )
    con = "\n".join(
        [
            '  <connection from="major_two_lane" to="major_approach" fromLane="0" toLane="0"/>',
            '  <connection from="major_two_lane" to="major_approach" fromLane="1" toLane="0"/>',
            '  <connection from="major_approach" to="major_exit"/>',
            '  <connection from="minor_approach" to="minor_exit"/>',
        ]
    )
    return (
        f"<nodes>\n{nod}\n</nodes>\n",
        f"<edges>\n{edg}\n</edges>\n",
        f"<connections>\n{con}\n</connections>\n",
    )


def _additional(intersection: Intersection, profile: Profile, signal: Signal) -> str:
    """Detectors (a stop-bar loop on every incoming lane of a phase; per street a
    queue detector and a loop where it leaves), and signal programs: SUMO's actuated
    one at C (for sumo-gui and the benchmark; tuner drives C itself) with the
    profile's published max greens, and the site's fixed-time lights (upstream)."""
    t = intersection.timing
    ub_s = t.max_green_upper_bound_s
    published = profile.paper_optimum.get(registry.BASELINE, {})
    gmax1, gmax2 = published.get("gmax1", ub_s), published.get("gmax2", ub_s)
    lines = ["<additional>", *_stop_bars((signal,), intersection.geometry.stop_bar_detector_m)]
    for street in STREETS:
        lines.append(_queue_area(QUEUE_DETECTOR[street], f"{APPROACH[street]}_0"))
        lines.append(
            f'  <inductionLoop id="{SERVED_DETECTOR[street]}" lane="{EXIT[street]}_0" pos="1" '
            f'{simulator.period_attribute()}="86400" file="NUL" friendlyPos="true"/>'
        )
    lines.append(
        f'  <inductionLoop id="{ENTRY_DETECTOR}" lane="{APPROACH["major"]}_0" pos="1" '
        f'{simulator.period_attribute()}="86400" file="NUL" friendlyPos="true"/>'
    )
    gui = sumo_programs.actuated_with_max_greens({"gmax1": gmax1, "gmax2": gmax2}, t, "tuner")
    lines += _tl_logic(gui, signal)
    for light in intersection.fixed_lights:
        lines += _fixed_program(light)
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _fixed_program(light: FixedLight) -> list[str]:
    """A fixed-time light's plan as a static SUMO program, "tuner", which the run
    switches it to (`ScenarioFiles.fixed_tls`)."""
    return [
        f'  <tlLogic id="{light.tls_id}" type="static" programID="tuner" '
        f'offset="{light.offset_s:g}">',
        *(f'    <phase duration="{d}" state="{state}"/>' for d, state in light.phases),
        "  </tlLogic>",
    ]


def _stop_bars(signals: tuple[Signal, ...], length_m: float) -> list[str]:
    """A stop-bar presence loop on every incoming lane of a green phase, ending at
    the stop line."""
    return [
        f'  <inductionLoop id="{stop_bar_detector(lane)}" lane="{lane}" '
        f'pos="{-length_m / 2:.2f}" length="{length_m}" '
        f'{simulator.period_attribute()}="86400" file="NUL" friendlyPos="true"/>'
        for lane in _incoming_lanes(signals)
    ]


def _incoming_lanes(signals: tuple[Signal, ...]) -> list[str]:
    """Every incoming lane of a green phase of the signals, once each, in order."""
    lanes = (lane for s in signals for phase in s.phases for lane in phase.lanes)
    return list(dict.fromkeys(lanes))


def _queue_area(detector: str, lane: str) -> str:
    """A lane-area detector over a whole lane counting the vehicles at or below
    10 km/h, a gap of up to 20 m within one jam (VISSIM's)."""
    return (
        f'  <laneAreaDetector id="{detector}" lane="{lane}" pos="0" '
        f'endPos="-0.1" speedThreshold="{QUEUE_SPEED_M_S:.6f}" timeThreshold="0" '
        f'jamThreshold="{QUEUE_MAX_GAP_M:g}" {simulator.period_attribute()}="86400" '
        'file="NUL" friendlyPos="true"/>'
    )


def _tl_logic(program: sumo_programs.SumoProgram, signal: Signal) -> list[str]:
    """One of SUMO's programs for the subject signal (the paper's "C" or a network
    site's light), as tlLogic lines."""
    lines = [
        f'  <tlLogic id="{signal.tls_id}" type="{program.sumo_type}" '
        f'programID="{program.program_id}" offset="0">'
    ]
    for name, value in program.params.items():
        if name in _SUMO_KEYS:
            lines.append(f'    <param key="{_SUMO_KEYS[name]}" value="{value!r}"/>')
    for p in program.phases():
        state = signal.state(p.phase, p.interval, p.upcoming)
        limits = "" if p.min_s is None else f' minDur="{p.min_s!r}" maxDur="{p.max_s!r}"'
        lines.append(f'    <phase duration="{p.duration_s!r}"{limits} state="{state}"/>')
    return [*lines, "  </tlLogic>"]


def program_additional(
    programs: Mapping[str, sumo_programs.SumoProgram], signals: tuple[Signal, ...]
) -> str:
    """An additional file with one of SUMO's programs for each signal (`programs` by
    its id), under its programID; loaded after the scenario's own file, it is the
    program SUMO runs there."""
    logic = [line for s in signals for line in _tl_logic(programs[s.tls_id], s)]
    return "\n".join(["<additional>", *logic, "</additional>"]) + "\n"


def _routes(intersection: Intersection, demand: Demand) -> str:
    """Poisson arrivals: one flow per street and interval with exponential
    headways (`period="exp(rate)"`), sorted by begin time as SUMO requires."""
    model = intersection.simulation.car_following_model
    vehicle = "".join(f' {k}="{v:g}"' for k, v in intersection.simulation.vehicle.items())
    major_edges = ["major_approach", "major_exit"]
    major_lane = "best"
    if demand.arrivals == "platoon":
        major_edges = ["major_upstream", "major_two_lane", *major_edges]
        major_lane = "free"
    lines = [
        "<routes>",
        f'  <vType id="{VEHICLE_TYPE}" carFollowModel="{model}"{vehicle}/>',
        f'  <route id="major" edges="{" ".join(major_edges)}"/>',
        f'  <route id="minor" edges="{APPROACH["minor"]} {EXIT["minor"]}"/>',
    ]
    for k, (begin_s, end_s, street, veh_h) in enumerate(demand.flows()):
        lane = major_lane if street == "major" else "best"
        lines.append(
            f'  <flow id="{street}.{k}" type="{VEHICLE_TYPE}" route="{street}" '
            f'begin="{begin_s:g}" end="{end_s:g}" period="exp({veh_h / 3600.0:.9f})" '
            f'departLane="{lane}" departSpeed="max"/>'
        )
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _sumocfg(
    net: str, routes: str, additional: str, begin_s: float, end_s: float, step_length_s: float
) -> str:
    """The configuration that `sumo-gui scenario.sumocfg` opens (file names relative)."""
    return f"""<configuration>
  <input>
    <net-file value="{net}"/>
    <route-files value="{routes}"/>
    <additional-files value="{additional}"/>
  </input>
  <time>
    <begin value="{begin_s:g}"/>
    <end value="{end_s:g}"/>
    <step-length value="{step_length_s}"/>
  </time>
  <processing>
    <time-to-teleport value="-1"/>
  </processing>
  <report>
    <no-step-log value="true"/>
    <duration-log.disable value="true"/>
  </report>
</configuration>
"""


def build_network(intersection: Intersection) -> Path:
    """Run netconvert once per geometry; return the cached network file."""
    directory = cache_dir() / f"net-{cache_key(__name__, intersection.geometry)}"

    def write(tmp: Path) -> None:
        nod, edg, con = _nodes_and_edges(intersection)
        (tmp / "nodes.nod.xml").write_text(nod)
        (tmp / "edges.edg.xml").write_text(edg)
        (tmp / "connections.con.xml").write_text(con)
        subprocess.run(
            [
                sumo_binary("netconvert"),
                "--node-files",
                "nodes.nod.xml",
                "--edge-files",
                "edges.edg.xml",
                "--connection-files",
                "connections.con.xml",
                "--no-turnarounds",
                "true",
                "--output-file",
                "network.net.xml",
            ],
            cwd=tmp,
            check=True,
            capture_output=True,
        )

    write_atomically(directory, write)
    return directory / "network.net.xml"


def subject_signal(intersection: Intersection) -> Signal:
    """The subject signal read from the built network, its phases those of the
    streets (`STREETS`: each street's one approach lane) with their min greens."""
    signal = read_signal(build_network(intersection), SUBJECT_TLS)
    by_lanes = {phase.lanes: phase for phase in signal.phases}
    phases = tuple(
        dataclasses.replace(by_lanes[(f"{APPROACH[street]}_0",)], name=street, min_green_s=min_s)
        for street, min_s in zip(STREETS, intersection.timing.min_green_s)
    )
    return dataclasses.replace(signal, phases=phases)


def build_scenario(intersection: Site, demand: Demand | None) -> ScenarioFiles:
    """Write (once) every file SUMO needs for this site and demand (a SUMO-network
    site's demand is its route files: `build_site_scenario`); the one place that
    knows how each kind of site becomes SUMO files."""
    if isinstance(intersection, NetworkSite):
        return build_site_scenario(intersection)
    if not isinstance(intersection, Intersection) or demand is None:
        raise TypeError("build_scenario: the paper's intersection and a Demand, or a NetworkSite")
    net = build_network(intersection)
    signal = subject_signal(intersection)
    settings = (
        intersection.geometry,
        intersection.timing,
        intersection.upstream_signal,
        intersection.simulation,
    )
    key = cache_key(__name__, *settings, demand, net.parent.name)
    files = ScenarioFiles(
        cache_dir() / f"scenario-{key}",
        (signal,),
        STREETS,
        tuple(light.tls_id for light in intersection.fixed_lights),
        0.0,
        enters_at_lane_start=True,
    )

    def write(tmp: Path) -> None:
        shutil.copyfile(net, tmp / "network.net.xml")
        (tmp / files.additional.name).write_text(_additional(intersection, demand.profile, signal))
        (tmp / "demand.rou.xml").write_text(_routes(intersection, demand))
        (tmp / "scenario.sumocfg").write_text(
            _sumocfg(
                "network.net.xml",
                "demand.rou.xml",
                files.additional.name,
                0.0,
                demand.end_s,
                intersection.simulation.step_length_s,
            )
        )

    write_atomically(files.directory, write)
    return files


def site_signals(site: NetworkSite) -> tuple[Signal, ...]:
    """A SUMO-network site's signals, in the site's order, each green phase with its
    light's min green."""
    return tuple(light_signal(site.net_file, light) for light in site.lights)


def light_signal(net_file: Path, light: Light) -> Signal:
    """One light's signal from the net, each green phase with the light's min green."""
    signal = read_signal(net_file, light.tls_id)
    names = ", ".join(p.name for p in signal.phases)
    min_green_s = light.timing.min_green_s
    if len(min_green_s) != len(signal.phases):
        raise InputError(
            f"timing.min_green_s: {len(min_green_s)} values for the "
            f"{len(signal.phases)} green phases of {light.tls_id!r} ({names}); give one per phase"
        )
    phases = tuple(
        dataclasses.replace(p, min_green_s=min_s) for p, min_s in zip(signal.phases, min_green_s)
    )
    return dataclasses.replace(signal, phases=phases)


def build_site_scenario(site: NetworkSite) -> ScenarioFiles:
    """Write (once) a SUMO-network site's files: its network and route files as
    given, a stop-bar loop and a queue detector on every incoming lane of a green
    phase, and a .sumocfg for the site's period (teleporting off, as RESCO runs it)."""
    signals = site_signals(site)
    given = (site.net_file, *site.route_files)
    contents = [file_sha256(path) for path in given]
    settings = (site.lights, site.begin_s, site.end_s, site.step_length_s)
    key = cache_key(__name__, contents, settings)
    files = ScenarioFiles(
        cache_dir() / f"site-{key}",
        signals,
        (),
        tuple(light.tls_id for light in site.fixed_lights),
        site.begin_s,
        fresh_process=True,
        movements=approaches.movements(site),
    )
    routes = [f"demand{k}.rou.xml" for k in range(len(site.route_files))]

    def write(tmp: Path) -> None:
        shutil.copyfile(site.net_file, tmp / files.net.name)
        for source, name in zip(site.route_files, routes):
            shutil.copyfile(source, tmp / name)
        detectors = [
            *_stop_bars(signals, network_site.STOP_BAR_DETECTOR_M),
            *(_queue_area(queue_detector(lane), lane) for lane in _incoming_lanes(signals)),
            *(line for light in site.fixed_lights for line in _fixed_program(light)),
        ]
        (tmp / files.additional.name).write_text(
            "\n".join(["<additional>", *detectors, "</additional>"]) + "\n"
        )
        (tmp / files.sumocfg.name).write_text(
            _sumocfg(
                files.net.name,
                ",".join(routes),
                files.additional.name,
                site.begin_s,
                site.end_s,
                site.step_length_s,
            )
        )

    write_atomically(files.directory, write)
    return files
