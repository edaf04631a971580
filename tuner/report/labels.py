"""The report's names for controllers, parameters and measures, and how our
scenarios map onto the paper's. Pure; imports nothing of the report."""

from __future__ import annotations

import re

from tuner.controllers import registry

CONTROLLERS = tuple(registry.CONTROLLERS)  # the registry's order: the baseline first
CONTROLLER_NAMES = {name: c.label for name, c in registry.CONTROLLERS.items()}
PARAMS = {name: c.parameter_names for name, c in registry.CONTROLLERS.items()}
SHORT = {"delay_s": "delay", "stops": "stops", "queue_m": "queue"}
# What `tuner estimation` writes, as the report reads it.
ESTIMATION_FILES = {
    "table3": "table3_estimators.csv",
    "errors": "estimation_errors.csv",
    "cycles": "estimation_cycles.csv",
}
PAPER_PROFILES = ("profile1", "profile2", "profile3")  # the paper's Table 2
# The paper's Figs. 7-10: these scenarios, platoon arrivals, and their figure numbers
# (time series, green times).
FIGURE_SCENARIOS = {"1-1": (7, 9), "3-1": (8, 10)}


def paper_key(profile: str, scenario: str) -> str | None:
    """The paper's label of our scenario, only for the paper's own profiles
    (profile1-3); None for a user's profile."""
    match = re.fullmatch(r"profile([123])", str(profile))
    if not match:
        return None
    return f"{match.group(1)}-{str(scenario).rsplit('-', 1)[-1]}"


def has_paper_values(profile: str) -> bool:
    """True for the paper's profiles, whose scenarios have rows in its tables."""
    return paper_key(profile, "x-0") is not None


def scenario_order(scenario: str) -> tuple[int, str, int]:
    """Sort key of a "P-S" label: by profile number, then demand level."""
    parts = str(scenario).rsplit("-", 1)
    head = int(parts[0]) if parts[0].isdigit() else 10**6
    return (head, parts[0], int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0)
