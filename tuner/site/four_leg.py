"""A four-leg (or T) junction described in TOML: frozen, validated data, no SUMO.

Per leg (`[north]`, `[east]`, `[south]`, `[west]`; one left out for a T): the lanes
arriving on it, each the turns it allows, from the median to the curb ("l", "s",
"sr"; `tuner.site.movements`), the lanes leaving by it, its length and speed
limit. Then the signal's green phases in cycle order (`[[phase]]`: the movements
each serves protected, and those it lets go permitted, yielding, like a left turn
across oncoming traffic; its min green and its green in the site's fixed-time
plan), the timings every phase shares (`[timing]`), the street groups the
robustness stage scales (`[groups]`), the turning-movement counts (`[counts]`,
a CSV `tuner.site.counts` reads, by a path relative to this file) and,
optionally, SUMO's step and the vehicles' settings (`[simulation]`, as the
paper's intersection files give them; SUMO's defaults without it).
`tuner.simulation.four_leg_net` builds its SUMO network and flows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from tuner.config import Table, read_toml
from tuner.site.counts import UNITS, Counts, read_counts
from tuner.site.intersection import SimulationSettings
from tuner.site.movements import LEGS, TURN_NAMES, TURNS, conflict, exit_leg, movement, parts


@dataclass(frozen=True)
class Leg:
    """One leg: `lanes` its incoming lanes from the median to the curb, each the
    turns it allows in TURNS order ("sr"), and `exit_lanes` its outgoing lanes."""

    lanes: tuple[str, ...]
    exit_lanes: int
    length_m: float
    speed_limit_m_s: float

    @property
    def turns(self) -> tuple[str, ...]:
        """The turns some lane allows, in TURNS order."""
        return tuple(t for t in TURNS if any(t in lane for lane in self.lanes))


@dataclass(frozen=True)
class Phase:
    """A green phase: the movements it serves protected ('G') and permitted ('g'),
    its min green and its green in the site's fixed-time plan."""

    name: str
    protected: tuple[str, ...]
    permitted: tuple[str, ...]
    min_green_s: float
    green_s: float

    @property
    def movements(self) -> tuple[str, ...]:
        return self.protected + self.permitted


@dataclass(frozen=True)
class Timing:
    """What every phase shares: its yellow and all-red after the green, the gap
    that ends an actuated green, and the bound on any max green."""

    yellow_s: float
    all_red_s: float
    gap_s: float
    max_green_upper_bound_s: float


@dataclass(frozen=True)
class FourLeg:
    """The junction: its legs (in LEGS order), green phases, timings, street groups
    (name -> approaches), counts and SUMO settings."""

    name: str
    legs: dict[str, Leg]
    phases: tuple[Phase, ...]
    timing: Timing
    groups: dict[str, tuple[str, ...]]
    counts: Counts
    simulation: SimulationSettings
    description: str = field(default="", compare=False)

    @property
    def movements(self) -> tuple[str, ...]:
        return movements_of(self.legs)

    def approach_scale(self, group_scale: dict[str, float]) -> dict[str, float]:
        """Each approach's demand factor from its group's (1 for a group left out)."""
        return {
            approach: group_scale.get(group, 1.0)
            for group, members in self.groups.items()
            for approach in members
        }


def movements_of(legs: dict[str, Leg]) -> tuple[str, ...]:
    """Every movement some lane allows, by leg and turn."""
    return tuple(movement(name, t) for name, leg in legs.items() for t in leg.turns)


def _lanes(table: Table) -> tuple[str, ...]:
    """The `lanes` list: each lane's turns, put in TURNS order, lefts on the median side."""
    lanes = table.data.get("lanes", [])
    table.check(
        isinstance(lanes, list) and all(isinstance(v, str) for v in lanes),
        "lanes",
        'must be a list of each lane\'s turns, like ["l", "s", "sr"]',
    )
    ordered = []
    for i, lane in enumerate(lanes):
        turns_ok = bool(lane) and set(lane) <= set(TURNS) and len(set(lane)) == len(lane)
        table.check(
            turns_ok,
            f"lanes[{i}]",
            f"{lane!r} is no set of turns",
            "write each once, of u, l, s and r",
        )
        ordered.append("".join(t for t in TURNS if t in lane))
    for i, (inner, outer) in enumerate(zip(ordered, ordered[1:])):
        table.check(
            TURNS.index(inner[-1]) <= TURNS.index(outer[0]),
            f"lanes[{i + 1}]",
            f"{lanes[i + 1]!r} has a turn left of lane {i}'s {lanes[i]!r}",
            "list the lanes from the median to the curb, lefts first",
        )
    return tuple(ordered)


def _leg(table: Table) -> Leg:
    table.allow(("lanes", "exit_lanes", "length_m", "speed_limit_m_s"))
    leg = Leg(
        lanes=_lanes(table),
        exit_lanes=table.integer("exit_lanes", ge=0),
        length_m=table.number("length_m", gt=0),
        speed_limit_m_s=table.number("speed_limit_m_s", gt=0),
    )
    table.check(
        bool(leg.lanes) or leg.exit_lanes > 0,
        "lanes",
        "the leg has no lane in or out",
        "give lanes, exit_lanes or both",
    )
    return leg


def _check_exits(table: Table, legs: dict[str, Leg]) -> None:
    for name, leg in legs.items():
        for i, lane in enumerate(leg.lanes):
            for turn in lane:
                to = exit_leg(movement(name, turn))
                table.table(name).check(
                    to in legs and legs[to].exit_lanes > 0,
                    f"lanes[{i}]",
                    f"its {TURN_NAMES[turn]} turn leaves by the {to} leg, which has no exit lane",
                    f"give [{to}] exit_lanes or take {turn!r} off the lane",
                )


def _movements(table: Table, key: str, legs: dict[str, Leg]) -> tuple[str, ...]:
    names = table.strings(key, ())
    for i, name in enumerate(names):
        try:
            approach, turn = parts(name)
        except ValueError as error:
            raise table.error(f"{key}[{i}]", str(error)) from None
        lanes = legs[approach].turns if approach in legs else ()
        table.check(
            turn in lanes,
            f"{key}[{i}]",
            f"no lane of {approach} allows {TURN_NAMES[turn]} ({name})",
            f"serve one of {', '.join(movement(approach, t) for t in lanes) or 'none'}"
            if approach in legs
            else f"the site has no {approach} leg",
        )
    return names


def _phase(table: Table, k: int, legs: dict[str, Leg]) -> Phase:
    table.allow(("name", "protected", "permitted", "min_green_s", "green_s"))
    phase = Phase(
        name=table.string("name", f"phase {k + 1}"),
        protected=_movements(table, "protected", legs),
        permitted=_movements(table, "permitted", legs),
        min_green_s=table.number("min_green_s", gt=0),
        green_s=table.number("green_s", gt=0),
    )
    table.check(
        bool(phase.movements),
        "protected",
        "the phase serves no movement",
        "name its movements in protected (and permitted)",
    )
    both = sorted(set(phase.protected) & set(phase.permitted))
    table.check(not both, "permitted", f"{', '.join(both)} also protected", "give each once")
    for i, a in enumerate(phase.protected):
        for b in phase.protected[i + 1 :]:
            table.check(
                not conflict(a, b),
                "protected",
                f"{a} and {b} cross or merge, and neither yields",
                "make one permitted or serve them in different phases",
            )
    table.check(
        phase.green_s >= phase.min_green_s,
        "green_s",
        f"{phase.green_s:g} s is below the min green {phase.min_green_s:g} s",
    )
    return phase


def _timing(table: Table, phases: tuple[Phase, ...]) -> Timing:
    table.allow(("yellow_s", "all_red_s", "gap_s", "max_green_upper_bound_s"))
    timing = Timing(
        yellow_s=table.number("yellow_s", gt=0),
        all_red_s=table.number("all_red_s", ge=0),
        gap_s=table.number("gap_s", gt=0),
        max_green_upper_bound_s=table.number("max_green_upper_bound_s", gt=0),
    )
    longest = max(p.min_green_s for p in phases)
    table.check(
        timing.max_green_upper_bound_s >= longest,
        "max_green_upper_bound_s",
        f"must be at least the longest min green, {longest:g} s",
    )
    return timing


def _groups(table: Table, approaches: tuple[str, ...]) -> dict[str, tuple[str, ...]]:
    groups = {name: table.strings(name, choices=approaches) for name in table.data}
    table.check(bool(groups), None, "no street group", 'name one, like ns = ["north", "south"]')
    seen: dict[str, str] = {}
    for name, members in groups.items():
        for approach in members:
            table.check(
                approach not in seen,
                name,
                f"{approach} is also in group {seen.get(approach)}",
                "put each approach in one group",
            )
            seen[approach] = name
    for approach in approaches:
        table.check(
            approach in seen, None, f"the {approach} approach is in no group", "add it to one"
        )
    return groups


def _simulation(table: Table) -> SimulationSettings:
    """SUMO's step and the vehicles' car-following model and vType attributes."""
    table.allow(("step_length_s", "car_following_model", "vehicle"))
    settings = SimulationSettings(
        step_length_s=table.number("step_length_s", 1.0),  # SUMO's defaults
        car_following_model=table.string("car_following_model", "Krauss"),
        vehicle=dict(table.table("vehicle").data) if "vehicle" in table else {},
    )
    settings.validate(table)
    return settings


def load_four_leg(path: Path | str) -> FourLeg:
    """Read and validate a four-leg junction file, its counts by the path it names."""
    path = Path(path)
    table = read_toml(path, "four-leg intersection")
    table.allow(("description", *LEGS, "phase", "timing", "groups", "counts", "simulation"))
    legs = {name: _leg(table.table(name)) for name in LEGS if name in table}
    table.check(
        len(legs) >= 3,
        None,
        f"{len(legs)} legs",
        f"describe three or four of [{'], ['.join(LEGS)}]",
    )
    _check_exits(table, legs)
    phase_tables = table.tables("phase")
    phases = tuple(_phase(t, k, legs) for k, t in enumerate(phase_tables))
    names = [p.name for p in phases]
    table.check(
        len(set(names)) == len(names),
        "phase",
        f"names repeat ({', '.join(names)})",
        "give each phase its own name",
    )
    table.check(len(phases) >= 2, "phase", "one green phase", "give at least two [[phase]] tables")
    site = FourLeg(
        name=path.stem,
        legs=legs,
        phases=phases,
        timing=_timing(table.table("timing"), phases),
        groups=_groups(table.table("groups"), tuple(n for n, leg in legs.items() if leg.lanes)),
        counts=_counts(table.table("counts"), path.parent, legs),
        simulation=_simulation(table.table("simulation", Table({}, table.file, "simulation"))),
        description=table.string("description", ""),
    )
    served = {name for p in phases for name in p.movements}
    for name in site.movements:
        table.check(
            name in served,
            "phase",
            f"no phase serves {name}",
            "add it to a phase's protected or permitted",
        )
    return site


def _counts(table: Table, folder: Path, legs: dict[str, Leg]) -> Counts:
    table.allow(("file", "unit", "interval_s"))
    file = folder / table.string("file")
    unit = table.string("unit", choices=UNITS)
    interval_s = table.number("interval_s", 900.0, gt=0)
    return table.located("file", read_counts, file, unit, interval_s, movements_of(legs))
