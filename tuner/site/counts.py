"""Turning-movement counts: the vehicles of each approach and movement in
consecutive intervals (15 minutes typically), read from a CSV in the layout
count vendors deliver, one row per interval start and approach:

    start,approach,left,through,right,u_turn
    07:00,north,12,85,20,0
    07:00,east,31,190,25,1

`start` is HH:MM, HH:MM:SS or seconds; `approach` the leg the vehicles arrive on
(`tuner.site.movements`); the `u_turn` column may be left out. The counts are
vehicles per interval or per hour, as the file that names the counts says
(`UNITS`); tuner holds them as veh/h.
"""

from __future__ import annotations

import math
import re
import typing
from dataclasses import dataclass
from pathlib import Path

from tuner.config import Table, did_you_mean, read_csv
from tuner.errors import InputError
from tuner.site.movements import LEGS, TURNS, movement, parts

UNITS = ("veh/interval", "veh/h")
TURN_COLUMNS = {"left": "l", "through": "s", "right": "r", "u_turn": "u"}
COLUMNS = ("start", "approach", *TURN_COLUMNS)
REQUIRED_COLUMNS = ("start", "approach", "left", "through", "right")
_CLOCK = re.compile(r"(\d{1,2}):(\d{2})(?::(\d{2}))?")


@dataclass(frozen=True)
class Counts:
    """Counts as hourly rates: `veh_h[movement][k]` in the interval starting
    `first_start_s + k * interval_s` (seconds after midnight for a clock time)."""

    interval_s: float
    first_start_s: float
    veh_h: dict[str, tuple[float, ...]]

    def __post_init__(self) -> None:
        if not self.interval_s > 0:
            raise InputError(f"counts: interval_s must be > 0, got {self.interval_s:g}")
        if not self.veh_h:
            raise InputError("counts: no movement counted; give at least one")
        for name, volumes in self.veh_h.items():
            try:
                parts(name)
            except ValueError as error:
                raise InputError(f"counts: {error}") from None
            if len(volumes) != self.intervals:
                raise InputError(
                    f"counts: {name} has {len(volumes)} intervals, others "
                    f"{self.intervals}; give each movement every interval"
                )
            if not all(v >= 0 and math.isfinite(v) for v in volumes):
                raise InputError(f"counts: {name} has a volume that is not >= 0 veh/h")

    @property
    def intervals(self) -> int:
        return len(next(iter(self.veh_h.values())))

    @property
    def duration_s(self) -> float:
        return self.intervals * self.interval_s

    @property
    def approaches(self) -> tuple[str, ...]:
        counted = {parts(name)[0] for name in self.veh_h}
        return tuple(leg for leg in LEGS if leg in counted)

    def flows(self, scale: dict[str, float] | None = None) -> list[tuple[float, float, str, float]]:
        """(begin_s, end_s, movement, veh_h) of every non-empty interval and
        movement, times from the first interval's start, by begin time; `scale`
        multiplies an approach's volumes (1 for one it leaves out)."""
        scale = scale or {}
        flows = []
        for name, volumes in self.veh_h.items():
            factor = scale.get(parts(name)[0], 1.0)
            for k, volume in enumerate(volumes):
                if volume * factor > 0:
                    begin_s = k * self.interval_s
                    flows.append((begin_s, begin_s + self.interval_s, name, volume * factor))
        return sorted(flows, key=lambda flow: (flow[0], _order(flow[2])))


def _order(name: str) -> tuple[int, int]:
    approach, turn = parts(name)
    return LEGS.index(approach), TURNS.index(turn)


def clock(time_s: float) -> str:
    """A time of day as HH:MM, or HH:MM:SS when it has seconds."""
    minutes, seconds = divmod(round(time_s), 60)
    text = f"{minutes // 60:02d}:{minutes % 60:02d}"
    return f"{text}:{seconds:02d}" if seconds else text


def _start_s(row: Table) -> float:
    text = row.string("start")
    found = _CLOCK.fullmatch(text)
    if found:
        hours, minutes, seconds = (int(g or 0) for g in found.groups())
        row.check(minutes < 60 and seconds < 60, "start", f"{text!r} is no time of day")
        return 3600.0 * hours + 60.0 * minutes + seconds
    try:
        start_s = float(text)
    except ValueError:
        start_s = math.nan
    row.check(
        start_s >= 0 and math.isfinite(start_s),
        "start",
        f"must be HH:MM, HH:MM:SS or seconds >= 0, got {text!r}",
    )
    return start_s


def read_counts(
    path: Path | str,
    unit: str,
    interval_s: float = 900.0,
    movements: typing.Collection[str] | None = None,
) -> Counts:
    """Read a count file of `unit` (one of UNITS) and intervals of `interval_s`.
    With a site's `movements` ("north.l", ...), every row's approach must be one
    of the site's, a movement the site lacks must count zero, and every approach
    of the site must be counted."""
    if unit not in UNITS:
        raise InputError(f"counts unit: unknown {unit!r}; {did_you_mean(unit, UNITS, 'choose')}")
    if not interval_s > 0:
        raise InputError(f"counts interval_s: must be > 0, got {interval_s:g}")
    path = Path(path)
    rows = read_csv(path, COLUMNS, "counts")
    missing = [c for c in REQUIRED_COLUMNS if c not in rows[0].data]
    if missing:
        raise InputError(
            f"{path.name}: no column {missing[0]!r}; the header needs "
            f"{', '.join(REQUIRED_COLUMNS)} (and u_turn if counted)"
        )
    columns = [c for c in TURN_COLUMNS if c in rows[0].data]
    site = None if movements is None else set(movements)
    approaches = (
        LEGS
        if site is None
        else tuple(a for a in LEGS if any(movement(a, t) in site for t in TURNS))
    )
    to_veh_h = 3600.0 / interval_s if unit == "veh/interval" else 1.0
    by_row: dict[tuple[float, str], dict[str, float]] = {}
    first_row: dict[float, Table] = {}
    for row in rows:
        start_s = _start_s(row)
        approach = row.string("approach").lower()
        if approach in LEGS:
            row.check(
                approach in approaches,
                "approach",
                f"the site has no {approach} approach",
                f"it has {', '.join(approaches)}",
            )
        row.check(
            approach in approaches,
            "approach",
            f"unknown {approach!r}",
            did_you_mean(approach, approaches, "choose"),
        )
        row.check(
            (start_s, approach) not in by_row,
            "approach",
            f"a second row for {approach} at {clock(start_s)}",
            "give one row per interval and approach",
        )
        volumes = {}
        for column in columns:
            name = movement(approach, TURN_COLUMNS[column])
            count = row.number(column, ge=0)
            row.check(
                site is None or name in site or count == 0,
                column,
                f"{count:g} vehicles, but no lane of {approach} allows {column}",
                "give 0 or add the movement to the site",
            )
            volumes[name] = count * to_veh_h
        by_row[start_s, approach] = volumes
        first_row.setdefault(start_s, row)
    starts = sorted(first_row)
    for k, start_s in enumerate(starts):
        expected_s = starts[0] + k * interval_s
        first_row[start_s].check(
            abs(start_s - expected_s) < 1e-6,
            "start",
            f"{clock(start_s)} does not follow the interval before it "
            f"(every {interval_s:g} s from {clock(starts[0])})",
            f"expected {clock(expected_s)}",
        )
    counted = [a for a in approaches if any(a == key[1] for key in by_row)]
    for approach in approaches if site is not None else counted:
        for start_s in starts:
            if (start_s, approach) not in by_row:
                raise InputError(
                    f"{path.name}: no row for {approach} at {clock(start_s)}; "
                    "give one (zeros if no vehicle came)"
                )
    veh_h = {
        name: tuple(by_row[start_s, approach][name] for start_s in starts)
        for approach in counted
        for name in by_row[starts[0], approach]
    }
    return Counts(interval_s, starts[0], veh_h)
