"""The words every stage shares, defined once. Imports nothing of tuner's.

Glossary:
- *intersection*: the site and its SUMO settings (`scenarios/intersections/*.toml`);
- *profile*: a one-hour demand profile (`scenarios/profiles/*.toml`);
- *scenario* (demand level): a profile scaled on each street, labelled as the paper
  labels them, "P-k" (P the profile number, k = 0 base demand, 1-4 the +-20 %
  perturbations); `scenarios` lists them;
- *scenario files*: the SUMO network, routes and detectors built for one
  intersection, profile and arrival type (`tuner.simulation.network.ScenarioFiles`).
"""

from __future__ import annotations

import re

STREETS = ("major", "minor")  # the phases, in order
# A phase's intervals, written as the letters of SUMO's signal states (G also: protected green).
GREEN, YELLOW, RED = "G", "y", "r"
STREET_ROWS = ("overall", *STREETS)  # a run's result rows
PAPER_MEASURES = ("delay_s", "stops", "queue_m")  # the paper's three measures
RUN_MEASURES = (*PAPER_MEASURES, "max_queue_m", "vehicles", "served", "max_outs")


def scenarios(profile_number: int, perturbation: float = 0.2) -> list[tuple[str, float, float]]:
    """The paper's five demand levels of one profile: (label, major_scale, minor_scale).

    >>> scenarios(1)
    [('1-0', 1.0, 1.0), ('1-1', 1.2, 1.2), ('1-2', 1.2, 0.8), ('1-3', 0.8, 1.2), ('1-4', 0.8, 0.8)]
    """
    up, down = round(1.0 + perturbation, 10), round(1.0 - perturbation, 10)
    levels = [(1.0, 1.0), (up, up), (up, down), (down, up), (down, down)]
    return [(f"{profile_number}-{k}", major, minor) for k, (major, minor) in enumerate(levels)]


# The one scenario of a SUMO-network site so far: its own demand, as given.
SITE_SCENARIO = "own"


def is_base(scenario: str) -> bool:
    """True for a base-demand label ("P-0", or a network site's own demand)."""
    return scenario == SITE_SCENARIO or str(scenario).rsplit("-", 1)[-1] == "0"


def profile_numbers(profiles: tuple[str, ...]) -> dict[str, int]:
    """Each profile's number for the scenario labels: the name's trailing digits
    ("profile3" -> 3), or, if any name has none or two names share one, the
    position in the experiment (1, 2, ...)."""
    derived = [re.search(r"(\d+)$", name) for name in profiles]
    numbers = [int(m.group(1)) for m in derived if m]
    if len(numbers) != len(profiles) or len(set(numbers)) != len(numbers):
        numbers = list(range(1, len(profiles) + 1))
    return dict(zip(profiles, numbers, strict=True))
