"""The robustness stage's settings (the [robustness] table): held-out seeds, disjoint
from the training seeds by construction and checked (`until = "decided"`: as many as
`tuner.stages.replication` needs), the perturbation, the arrival types, the
penetration sweep and the stage's controllers. On a SUMO-network site the stage runs
its held-out seeds at the site's own demand, and with `perturbation` each of its two
street groups scaled as the paper's streets are (`tuner.simulation.site_demand`); no
CV queue sources."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from tuner.config import Table
from tuner.controllers import registry
from tuner.errors import InputError
from tuner.experiment.study import SITE_DEMAND, Study
from tuner.simulation.estimators import ESTIMATORS
from tuner.simulation.saturation import controller_context
from tuner.site.demand import ARRIVALS, Demand
from tuner.site.site import Site

# The scenarios where QL control matters most (the paper's Figs. 7-10).
SWEEP_SCENARIOS = ("1-1", "3-1")
ROBUSTNESS_FIELDS = (
    "seeds",
    "perturbation",
    "arrivals",
    "penetration_rates",
    "sweep_scenarios",
    "estimator",
    "controllers",
)


@dataclass(frozen=True)
class Robustness:
    """The robustness stage (paper section 4): frozen parameters, perturbed demand."""

    seeds: tuple[int, ...]
    perturbation: float
    arrivals: tuple[str, ...]
    penetration_rates: tuple[float, ...] = ()
    # The penetration sweep (QL control from CV estimates at each rate above) runs
    # on these scenario labels ("P-S"), with this estimator; no rates, no sweep.
    sweep_scenarios: tuple[str, ...] = SWEEP_SCENARIOS
    estimator: str = "est2"
    # The controllers the stage runs (registry order), typical actuated control, the
    # baseline, among them; a tuned one needs a study for every profile.
    controllers: tuple[str, ...] = ()
    # "all": every seed; "decided": seeds added until each comparison is decided, up to
    # all of them (`tuner.stages.replication`).
    until: str = "all"


def _held_out(rob: Table, training_seeds: tuple[int, ...]) -> tuple[tuple[int, ...], str]:
    """The stage's seeds and how many it runs: `{ first, count }` (all of them) or
    `{ first, max, until = "decided" }` (`tuner.stages.replication`: up to max)."""
    if "until" in rob.table("seeds").data:
        table = rob.table("seeds")
        table.allow(("first", "max", "until"))
        until = table.string("until", choices=("decided",))
        count = table.integer("max", ge=2)  # a paired interval needs two seeds
        first = table.integer("first", 10_000, ge=0)
        seeds = tuple(range(first, first + count))
    else:
        seeds, until = rob.seeds("seeds", 10_000), "all"
    overlap = set(seeds) & set(training_seeds)
    rob.check(
        not overlap,
        "seeds",
        f"overlaps the training seeds ({min(overlap or [0])}...)",
        "held-out seeds must be disjoint: raise robustness.seeds.first",
    )
    return seeds, until


def _robustness(
    rob: Table,
    training_seeds: tuple[int, ...],
    studies: Sequence[Study],
    intersection: Site,
) -> Robustness:
    rob.allow(ROBUSTNESS_FIELDS)
    seeds, until = _held_out(rob, training_seeds)
    rates = rob.numbers("penetration_rates", (), gt=0, le=1)
    rob.check(
        until == "all" or not rates,
        "seeds.until",
        "decided does not drive the penetration sweep",
        "leave until out, or drop penetration_rates",
    )
    rob.check(
        len(set(rates)) == len(rates),
        "penetration_rates",
        "a rate is given twice",
        "give each once",
    )
    scenarios = rob.strings("sweep_scenarios", SWEEP_SCENARIOS)
    for i, label in enumerate(scenarios):
        rob.check(
            re.fullmatch(r"\d+-[0-4]", label) is not None,
            f"sweep_scenarios[{i}]",
            f"{label!r} is not a scenario label",
            "write one like '1-1' (profile number, then demand level 0-4)",
        )
    return Robustness(
        seeds=seeds,
        until=until,
        perturbation=rob.number("perturbation", 0.2, gt=0, lt=1),
        arrivals=rob.strings("arrivals", ARRIVALS, choices=ARRIVALS),
        penetration_rates=tuple(sorted(rates)),
        sweep_scenarios=scenarios,
        estimator=rob.string("estimator", "est2", choices=ESTIMATORS),
        controllers=_stage_controllers(rob, studies, intersection),
    )


def _stage_controllers(rob: Table, studies: Sequence[Study], intersection: Site) -> tuple[str, ...]:
    """The stage's controllers: `robustness.controllers`, or every studied one; a
    computed one (Webster) must make a plan for every profile."""
    studied = {s.controller for s in studies}
    listed = rob.strings(
        "controllers",
        tuple(c for c in registry.CONTROLLERS if c in studied),
        choices=registry.CONTROLLERS,
    )
    for controller in listed:
        tuned = registry.get(controller).tuned_on(intersection)
        rob.check(
            not tuned or controller in studied,
            "controllers",
            f"{controller} has no study",
            f'add a [[study]] with controller = "{controller}" for each profile, or drop it here',
        )
        for demand in dict.fromkeys(s.demand for s in studies):
            if not tuned:
                profile = next(s.profile for s in studies if s.demand == demand)
                try:
                    designed_on = None if profile is None else Demand(profile)
                    context = controller_context(intersection, designed_on, controller)
                    registry.get(controller).validate({}, context)
                except InputError as error:
                    raise rob.error("controllers", f"{controller} on {demand}: {error}") from None
    return tuple(c for c in registry.CONTROLLERS if c in listed)


def read_robustness(
    table: Table,
    training_seeds: tuple[int, ...],
    studies: Sequence[Study],
    intersection: Site,
) -> Robustness:
    """The [robustness] table as the site runs it: the paper's stage, or on a
    site of its own demand that demand, scaled per street group."""
    if not intersection.own_demand:
        return _robustness(table.table("robustness"), training_seeds, studies, intersection)
    rob = table.table("robustness")
    rob.allow(
        ("seeds", "controllers", "perturbation"),
        "field (a SUMO-network site's stage "
        "runs its own demand, scaled per street group, on held-out seeds)",
    )
    perturbation = rob.number("perturbation", 0.0, ge=0, lt=1)
    groups = list(intersection.groups)
    rob.check(
        perturbation == 0 or len(groups) == 2,
        "perturbation",
        f"the +-{perturbation:g} design scales two street groups, and the site names "
        f"{len(groups)} ({', '.join(groups) or 'none'})",
        "give two in its intersection file's [groups] table",
    )
    seeds, until = _held_out(rob, training_seeds)
    return Robustness(
        seeds=seeds,
        perturbation=perturbation,
        arrivals=(SITE_DEMAND,),
        controllers=_stage_controllers(rob, studies, intersection),
        until=until,
    )
