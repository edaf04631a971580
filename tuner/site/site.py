"""What every stage asks of a site (`Site`), whatever its kind: the paper's template
(`tuner.site.intersection.Intersection`) or a SUMO network's lights
(`tuner.site.network_site.NetworkSite`, a four-leg junction included).

The stages read a site through these questions only, so a new kind of site is one
class that answers them. What a kind alone has (the template's geometry, a net's
files) is read where its SUMO files are written (`tuner.simulation.network`) and in
its own report.
"""

from __future__ import annotations

from typing import Any, Protocol

from tuner.site.intersection import FixedLight, Light


class Site(Protocol):
    """A site a simulation runs on: its lights, its demand's source, its SUMO settings."""

    @property
    def lights(self) -> tuple[Light, ...]:
        """The lights tuner controls, in the site's order, each with its timing."""
        ...

    @property
    def fixed_lights(self) -> tuple[FixedLight, ...]:
        """The lights on a fixed plan tuner writes (the template's upstream signal);
        a net's other lights keep the net's own programs."""
        ...

    def one_light(self, feature: str) -> Light:
        """The site's light, for a `feature` that serves one light only; InputError
        naming the feature on a site of several."""
        ...

    @property
    def step_length_s(self) -> float:
        """SUMO's step length, s."""
        ...

    @property
    def own_demand(self) -> bool:
        """True: its demand is its own files (no profile; one scenario, its street
        `groups` scaled); False: each run is given a profile's `Demand`."""
        ...

    @property
    def duration_s(self) -> float | None:
        """The simulated time of a run at its own demand, s; None where each run's
        `Demand` sets it."""
        ...

    @property
    def groups(self) -> dict[str, tuple[str, ...]]:
        """Its street groups (name -> incoming edge ids) that the robustness stage
        scales at its own demand; none where a profile scales the streets."""
        ...

    @property
    def paper_template(self) -> bool:
        """True: the paper's two named one-lane streets: the registry's parameters as
        declared for them, no program of its own (`fixed` is a tuned pair of greens),
        the CV queue estimators, a saturation flow measured at its stop line, the
        estimator experiment and calibration. False: parameters per phase of each
        light, its own program as `fixed`, true queues only."""
        ...

    @property
    def platoons_from_entry(self) -> bool:
        """Whether a run with platoon arrivals measures major vehicles from their entry
        to the subject approach (the template's `subject` evaluation area)."""
        ...

    def record(self) -> dict[str, Any]:
        """The site as plain data for a results identity (stored studies and results
        resume only on an equal record)."""
        ...
