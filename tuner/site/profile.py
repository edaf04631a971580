"""A demand profile: constant volumes (veh/h) per street in consecutive intervals,
read from a TOML file in `scenarios/profiles/` (the paper's Table 2) or a path.
A user adds an intersection's demand by writing a profile file: no code changes."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from tuner.config import Table, read_toml
from tuner.errors import InputError
from tuner.site.intersection import SCENARIOS_DIR, check_positive
from tuner.vocabulary import STREETS

PROFILES_DIR = SCENARIOS_DIR / "profiles"


@dataclass(frozen=True)
class Profile:
    """One demand profile: constant volumes (veh/h) in consecutive intervals."""

    name: str
    description: str
    interval_s: float
    major_veh_h: tuple[float, ...]
    minor_veh_h: tuple[float, ...]
    # Published optimum parameters by controller name (the paper's Table 4, an
    # engineer's reference); `tuner.controllers.registry.load_profile` checks the names.
    paper_optimum: dict = field(default_factory=dict, compare=False)

    def validate(self, table: Table) -> None:
        check_positive(self, table, ["interval_s"])
        for street in STREETS:
            volumes = getattr(self, f"{street}_veh_h")
            table.check(len(volumes) > 0, f"{street}_veh_h", "give at least one interval")
            for i, value in enumerate(volumes):
                table.check(
                    value >= 0, f"{street}_veh_h[{i}]", f"volumes must be >= 0 veh/h, got {value:g}"
                )
        table.check(
            len(self.major_veh_h) == len(self.minor_veh_h),
            "minor_veh_h",
            f"has {len(self.minor_veh_h)} intervals but major_veh_h has {len(self.major_veh_h)}",
            "give one volume per interval for each street",
        )

    @property
    def duration_s(self) -> float:
        return self.interval_s * len(self.major_veh_h)

    def volumes_veh_h(self, street: str) -> tuple[float, ...]:
        return getattr(self, f"{street}_veh_h")


def profile_names() -> list[str]:
    return sorted(p.stem for p in PROFILES_DIR.glob("*.toml"))


def profile_path(name_or_path: str) -> Path:
    """A profile's file: by name, in scenarios/profiles/; or the path given."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = PROFILES_DIR / f"{name_or_path}.toml"
        if not path.exists():
            raise InputError(
                f"unknown profile {name_or_path!r}; choose one of "
                f"{', '.join(profile_names())} or give a path to a .toml profile file"
            )
    return path


def load_profile(name_or_path: str) -> Profile:
    """Read a profile by name (a file in scenarios/profiles/) or by path."""
    path = profile_path(name_or_path)
    table = Table(
        {"name": path.stem, "description": "", **read_toml(path, "profile").data}, path.name
    )
    profile = table.to(Profile)
    profile.validate(table)
    return profile
