"""One simulation of the robustness stage: what it runs, and its row key in the results
database (`tuner.stages.results`)."""

from __future__ import annotations

import json
from dataclasses import dataclass

from tuner.simulation.estimators import TRUE_QUEUES, QueueSource


@dataclass(frozen=True)
class Run:
    """One simulation of the robustness stage, and its row key."""

    profile: str
    scenario: str
    major_scale: float
    minor_scale: float
    arrivals: str
    controller: str
    params_source: str
    params: dict[str, float]
    seed: int
    estimator: str = "true"  # where QL's queues come from: true counts or a CV estimator
    penetration: float = 1.0  # CV penetration rate for an estimator

    @property
    def key(self) -> tuple:
        return (
            self.profile,
            self.scenario,
            self.arrivals,
            self.controller,
            self.params_source,
            self.estimator,
            self.penetration,
            self.seed,
        )

    @property
    def simulation(self) -> tuple:
        """Runs that differ only in params_source (tuned optimum = paper's) are one
        simulation: the key without it, and the parameters."""
        return (
            self.profile,
            self.scenario,
            self.arrivals,
            self.controller,
            self.estimator,
            self.penetration,
            self.seed,
            json.dumps(self.params, sort_keys=True),
        )

    @property
    def is_sweep(self) -> bool:
        return QueueSource(self.estimator, self.penetration) != TRUE_QUEUES
