"""The intersection: frozen, validated data read from TOML.

Each file in `scenarios/intersections/` holds one intersection (geometry, signal
timing constants, the upstream signal, simulation settings, optionally the
evaluation area): `calibrated`, the default, is the paper's intersection
calibrated to its VISSIM results by `tuner calibrate`; `hcm` the same site with
an HCM-like saturation flow of about 1,960 veh/h. Its demand is a profile
(`tuner.site.profile`).
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tuner.config import Table, as_written, did_you_mean, read_toml
from tuner.errors import InputError
from tuner.site.movements import LEGS

SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"
INTERSECTIONS_DIR = SCENARIOS_DIR / "intersections"
INTERSECTION_FILE = INTERSECTIONS_DIR / "calibrated.toml"

CAR_FOLLOWING_MODELS = ("Krauss", "IDM", "EIDM", "ACC", "CACC", "W99", "Wiedemann")
# Numeric SUMO vType attributes that shape discharge and delay at a signal
# (sumo.dlr.de/docs/Definition_of_Vehicles,_Vehicle_Types,_and_Routes.html).
VTYPE_ATTRIBUTES = (
    "accel",
    "decel",
    "emergencyDecel",
    "apparentDecel",
    "sigma",
    "tau",
    "minGap",
    "length",
    "maxSpeed",
    "speedFactor",
    "speedDev",
    "startupDelay",
    "actionStepLength",
)


def check_positive(
    obj: object, table: Table, names: typing.Iterable[str], allow_zero: bool = False
) -> None:
    """Each named field of `obj` is > 0 (>= 0 with `allow_zero`), or an error on `table`."""
    for name in names:
        value = getattr(obj, name)
        ok = value >= 0 if allow_zero else value > 0
        table.check(ok, name, f"must be {'>= 0' if allow_zero else '> 0'}, got {value:g}")


@dataclass(frozen=True)
class Geometry:
    """Lengths in metres and the speed limit; see the comments in intersection.toml."""

    speed_limit_m_s: float
    minor_approach_m: float
    exit_m: float
    upstream_distance_m: float
    upstream_two_lane_m: float
    upstream_entry_m: float
    stop_bar_detector_m: float

    def validate(self, table: Table) -> None:
        check_positive(self, table, [f.name for f in dataclasses.fields(self)])
        table.check(
            self.upstream_two_lane_m + 50.0 <= self.upstream_distance_m,
            "upstream_two_lane_m",
            "must leave at least 50 m of single lane before the subject signal",
        )

    @property
    def major_approach_m(self) -> float:
        """The single-lane major approach: from the lane drop to the subject signal."""
        return self.upstream_distance_m - self.upstream_two_lane_m


# The template's lights in its built net (`tuner.simulation.network`): the subject
# signal tuner controls, and the fixed-time signal upstream that forms the platoons.
SUBJECT_TLS = "C"
UPSTREAM_TLS = "U"

# Which end-of-red queue of the other phase QL-B's Eq. 2 reads (`Timing.queue_index`).
QUEUE_INDEXES = ("latest", "paper")


@dataclass(frozen=True)
class Timing:
    """Signal timing constants shared by both controllers (paper section 3), and
    how QL-B reads its queues: `queue_index` "latest" (the default) gives Eq. 2 each
    other phase's latest end-of-red queue, "paper" the one of the previous cycle,
    N_j,k as Eq. 2 prints it (tuner.controllers.actuated)."""

    min_green_s: tuple[float, ...]
    yellow_s: float
    all_red_s: float
    gap_s: float
    max_green_upper_bound_s: float
    queue_index: str = "latest"

    def validate(self, table: Table) -> None:
        table.check(len(self.min_green_s) > 0, "min_green_s", "give one per phase")
        for i, value in enumerate(self.min_green_s):
            table.check(value > 0, f"min_green_s[{i}]", f"must be > 0, got {value:g}")
        check_positive(self, table, ["yellow_s", "gap_s", "max_green_upper_bound_s"])
        check_positive(self, table, ["all_red_s"], allow_zero=True)
        table.check(
            self.max_green_upper_bound_s >= max(self.min_green_s),
            "max_green_upper_bound_s",
            "must be at least the longest min green",
        )
        table.check(
            self.queue_index in QUEUE_INDEXES,
            "queue_index",
            f"unknown {as_written(self.queue_index)}",
            did_you_mean(self.queue_index, QUEUE_INDEXES, "choose"),
        )


@dataclass(frozen=True)
class FixedLight:
    """A light on a fixed plan that tuner writes and never changes: its id in the net,
    its phases as (duration s, SUMO state) in order, and its offset (s: the plan's
    time at the simulation's time 0, SUMO's `offset`)."""

    tls_id: str
    phases: tuple[tuple[float, str], ...]
    offset_s: float = 0.0

    @property
    def cycle_s(self) -> float:
        return sum(duration_s for duration_s, _ in self.phases)


@dataclass(frozen=True)
class Light:
    """One traffic light tuner controls: its id in the net, its timing (one min green
    per green phase, in program order) and each green phase's duration in the net's
    own program (what a network-wide parameter scales: `tuner.controllers.lights`)."""

    tls_id: str
    timing: Timing
    program_green_s: tuple[float, ...] = ()


@dataclass(frozen=True)
class UpstreamSignal:
    """The fixed-time signal upstream on the major street that forms platoons."""

    cycle_s: float
    major_green_s: float
    yellow_s: float

    def light(self) -> FixedLight:
        """As a fixed-time light: major green, yellow, then red to the cycle's end."""
        red_s = self.cycle_s - self.major_green_s - self.yellow_s
        return FixedLight(
            UPSTREAM_TLS, ((self.major_green_s, "GG"), (self.yellow_s, "yy"), (red_s, "rr"))
        )

    def validate(self, table: Table) -> None:
        check_positive(self, table, ["cycle_s", "major_green_s", "yellow_s"])
        table.check(
            self.major_green_s + self.yellow_s < self.cycle_s,
            "major_green_s",
            "green plus yellow must be shorter than the cycle",
        )


@dataclass(frozen=True)
class SimulationSettings:
    """SUMO settings that change results; kept with the scenario so they are saved."""

    step_length_s: float
    car_following_model: str
    vehicle: dict = field(default_factory=dict)

    def validate(self, table: Table) -> None:
        check_positive(self, table, ["step_length_s"])
        model = self.car_following_model
        table.check(
            model in CAR_FOLLOWING_MODELS,
            "car_following_model",
            f"unknown model {model!r}",
            did_you_mean(model, CAR_FOLLOWING_MODELS, "choose"),
        )
        if self.vehicle:  # read from a [vehicle] table
            vehicle = table.table("vehicle")
            for key in self.vehicle:
                check_vtype_attribute(vehicle, key)
                vehicle.number(key, ge=0)
        tau_s = self.vehicle.get("tau", 1.0)  # SUMO's default tau is 1 s
        table.check(
            tau_s >= self.step_length_s,
            "vehicle.tau",
            f"{tau_s:g} s is below the step length {self.step_length_s:g} s, where SUMO's "
            "vehicles collide",
            "raise tau or shorten step_length_s",
        )


# Where the measures are taken: `subject`, the subject intersection's approaches (a major
# vehicle behind the upstream signal counts from its entry to the subject approach);
# `route`, each vehicle's whole route, through the upstream signal with platoon arrivals.
EVALUATION_AREAS = ("subject", "route")


@dataclass(frozen=True)
class EvaluationSettings:
    """The [evaluation] table: which part of the network the measures cover.

    Delay and stops are a vehicle's over its route through the area; the queue
    is always the subject approaches' (the upstream signal's queue is its fixed-
    time program's, whatever the subject controller does). With random arrivals
    no route passes the upstream signal, so both areas measure the same.
    """

    area: str = "subject"

    def validate(self, table: Table) -> None:
        table.string("area", "subject", choices=EVALUATION_AREAS)


def check_vtype_attribute(table: Table, name: str) -> None:
    """A one-line error for an attribute that is not a numeric SUMO vType attribute."""
    table.check(
        name in VTYPE_ATTRIBUTES,
        name,
        f"unknown vType attribute {name!r}",
        did_you_mean(name, VTYPE_ATTRIBUTES, "choose one of"),
    )


@dataclass(frozen=True)
class Intersection:
    """Everything about the site except its demand."""

    geometry: Geometry
    timing: Timing
    upstream_signal: UpstreamSignal
    simulation: SimulationSettings
    evaluation: EvaluationSettings = field(default_factory=EvaluationSettings)
    # Where calibrated settings came from (written by `tuner calibrate`); it
    # changes no simulation, so it stays out of equality and cache keys.
    calibration: dict = field(default_factory=dict, compare=False)

    def validate(self, table: Table) -> None:
        for f in dataclasses.fields(self):
            if f.name != "calibration":
                empty = Table({}, table.file, f.name)  # an optional table left out
                getattr(self, f.name).validate(table.table(f.name, empty))
        timing = table.table("timing")
        timing.check(len(self.timing.min_green_s) == 2, "min_green_s", "give [major, minor]")

    # As a `tuner.site.site.Site`: the subject light, demand from a profile.
    own_demand = False
    duration_s = None
    paper_template = True

    @property
    def lights(self) -> tuple[Light, ...]:
        return (Light(SUBJECT_TLS, self.timing),)

    @property
    def fixed_lights(self) -> tuple[FixedLight, ...]:
        return (self.upstream_signal.light(),)

    def one_light(self, feature: str) -> Light:
        return self.lights[0]

    @property
    def step_length_s(self) -> float:
        return self.simulation.step_length_s

    @property
    def groups(self) -> dict[str, tuple[str, ...]]:
        return {}

    @property
    def platoons_from_entry(self) -> bool:
        return self.evaluation.area == "subject"

    def record(self) -> dict[str, Any]:
        """The intersection as plain data (`dataclasses.asdict`), without the
        settings that came later while they hold their defaults (the [evaluation]
        table, `timing.queue_index`), so identities recorded before them stay valid."""
        record = dataclasses.asdict(self)
        if self.evaluation == EvaluationSettings():
            del record["evaluation"]
        if self.timing.queue_index == "latest":
            del record["timing"]["queue_index"]
        return record


class Recordable(typing.Protocol):
    """A site that records itself as plain data: an `Intersection` or a `NetworkSite`."""

    def record(self) -> dict[str, Any]: ...


def simulated_settings(intersection: Recordable) -> dict[str, Any]:
    """The intersection (or a `NetworkSite`) as plain data for a results identity:
    its `record()` but the calibration record, which changes no simulation."""
    site = intersection.record()
    site.pop("calibration", None)
    return site


# The kinds of intersection file (`site_kind`): the paper's template, a SUMO network's
# signal ([network]: `tuner.site.network_site`), a four-leg junction (legs and
# [[phase]] tables: `tuner.site.four_leg`).
TEMPLATE, NETWORK, FOUR_LEG = "template", "network", "four-leg"


def site_kind(table: Table) -> str:
    """Which kind of intersection file `table` is (TEMPLATE, NETWORK or FOUR_LEG)."""
    if "network" in table:
        return NETWORK
    if "phase" in table or any(leg in table for leg in LEGS):
        return FOUR_LEG
    return TEMPLATE


def intersection_names() -> list[str]:
    return sorted(p.stem for p in INTERSECTIONS_DIR.glob("*.toml"))


def intersection_path(name_or_path: Path | str, relative_to: Path | None = None) -> Path:
    """An intersection by name (a file in scenarios/intersections/) or by path
    (a relative one taken from `relative_to`, e.g. an experiment file's folder)."""
    path = Path(name_or_path)
    if path.suffix == ".toml":
        return path if relative_to is None else relative_to / path
    path = INTERSECTIONS_DIR / f"{name_or_path}.toml"
    if not path.exists():
        raise InputError(
            f"unknown intersection {str(name_or_path)!r}; choose one of "
            f"{', '.join(intersection_names())} or give a path to a .toml intersection file"
        )
    return path


def load_intersection(name_or_path: Path | str = INTERSECTION_FILE) -> Intersection:
    """Read and validate an intersection file of the paper's template, by name or path
    (`tuner.simulation.sites.load_site` reads every kind)."""
    path = intersection_path(name_or_path)
    table = read_toml(path, "intersection")
    kind = site_kind(table)
    if kind != TEMPLATE:
        what = "a SUMO-network site" if kind == NETWORK else "a four-leg junction"
        raise InputError(
            f"{path}: {what}; only `tuner evaluate` runs those so far: give an "
            "intersection of the paper's template here"
        )
    intersection = table.to(Intersection)
    intersection.validate(table)
    return intersection
