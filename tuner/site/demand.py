"""What arrives at an intersection: a demand profile scaled per street, as random
(Poisson) or platoon arrivals, over the profile's length or a shorter horizon."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from tuner.errors import InputError
from tuner.site.profile import Profile
from tuner.vocabulary import STREETS

Arrivals = Literal["random", "platoon"]
ARRIVALS: tuple[Arrivals, ...] = ("random", "platoon")


@dataclass(frozen=True)
class Demand:
    """What arrives: a profile scaled per street, as random or platoon arrivals."""

    profile: Profile
    arrivals: str = "random"  # one of ARRIVALS, checked
    major_scale: float = 1.0
    minor_scale: float = 1.0
    horizon_s: float | None = None

    def __post_init__(self) -> None:
        if self.arrivals not in ARRIVALS:
            raise InputError(f"arrivals: unknown {self.arrivals!r}; choose random or platoon")
        for street in STREETS:
            scale = self.scale(street)
            if not scale >= 0:
                raise InputError(f"{street}_scale: must be >= 0, got {scale}")
        if self.horizon_s is not None and not self.horizon_s > 0:
            raise InputError(f"horizon_s: must be > 0, got {self.horizon_s}")

    def scale(self, street: str) -> float:
        return self.major_scale if street == "major" else self.minor_scale

    @property
    def end_s(self) -> float:
        """Demand and simulation end: the profile's length or the shorter horizon."""
        if self.horizon_s is None:
            return self.profile.duration_s
        return min(self.horizon_s, self.profile.duration_s)

    def rate_veh_s(self, street: str, time_s: float) -> float:
        """The demanded arrival rate of a street at a time (veh/s)."""
        volumes = self.profile.volumes_veh_h(street)
        k = min(int(time_s // self.profile.interval_s), len(volumes) - 1)
        return volumes[k] * self.scale(street) / 3600.0

    def flows(self) -> list[tuple[float, float, str, float]]:
        """(begin_s, end_s, street, veh_h) for each non-empty interval, by begin time."""
        flows = []
        for street in STREETS:
            for k, volume in enumerate(self.profile.volumes_veh_h(street)):
                begin_s = k * self.profile.interval_s
                end_s = min(begin_s + self.profile.interval_s, self.end_s)
                veh_h = volume * self.scale(street)
                if begin_s < end_s and veh_h > 0:
                    flows.append((begin_s, end_s, street, veh_h))
        return sorted(flows, key=lambda flow: (flow[0], flow[2]))
