"""A study of an experiment file (a [[study]] table, over [defaults]): tune one
controller on one profile, with its search space (`tuner.experiment.space`), budget,
sampler and pruner. On a SUMO-network site (cologne1, a four-leg junction:
`tuner.simulation.sites`) the demand is the site's own: a study's `demand` is the
site's name, its arrivals `SITE_DEMAND`, and it names no profile."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final, Literal

from tuner.config import Table
from tuner.controllers import registry
from tuner.controllers.lights import SHARES, Share
from tuner.errors import InputError
from tuner.experiment.space import Parameter, read_space, read_ties
from tuner.search.engine import search_budget, search_mode
from tuner.search.objective import Parallel, Pruner, Sampler, Stop
from tuner.search.samplers import SAMPLERS
from tuner.site.demand import ARRIVALS, Arrivals, Demand
from tuner.site.profile import Profile
from tuner.site.site import Site

# The arrivals of a SUMO-network site's runs: its own route files or counts, as given.
SITE_DEMAND: Final = "site"
StudyArrivals = Arrivals | Literal["site"]  # "site": a SUMO-network site's own demand
STUDY_FIELDS = (
    "name",
    "profile",
    "controller",
    "space",
    "trials",
    "sampler",
    "sampler_seed",
    "pruner",
    "p_threshold",
    "parallel",
    "batch_size",
    "stop",
    "share",
    "arrivals",
    "enqueue_paper",
    "tie",
)


@dataclass(frozen=True)
class Study:
    """One Optuna study: tune one controller on one profile (on a SUMO-network site,
    on its own demand: no profile)."""

    name: str
    profile: Profile | None
    controller: str
    space: tuple[Parameter, ...]
    trials: int
    sampler: Sampler
    sampler_seed: int
    pruner: Pruner
    p_threshold: float
    parallel: Parallel  # "batches" (the same trials whatever the workers) or "async"
    batch_size: int
    arrivals: StudyArrivals
    training_seeds: tuple[int, ...]
    enqueue_paper: bool
    demand: str  # what it is tuned on: the profile's name, or a network site's own ("cologne1")
    # Tied parameters (`tie = { gmax3 = "gmax1" }`): each first one takes the second's
    # value, so it is not searched.
    ties: tuple[tuple[str, str], ...] = ()
    stop: Stop = "trials"  # or "converged" (`tuner.search.stopping`), `trials` the cap
    # On a site of several lights: a set of parameters per light, or one for the
    # network (`tuner.controllers.lights`).
    share: Share = "light"

    def with_ties(self, sampled: dict[str, float]) -> dict[str, float]:
        """A trial's parameters with the tied ones filled in."""
        return sampled | {tied: sampled[source] for tied, source in self.ties}

    @property
    def paper_params(self) -> dict[str, float] | None:
        return None if self.profile is None else self.profile.paper_optimum.get(self.controller)


def read_study(
    table: Table,
    training_seeds: tuple[int, ...],
    intersection: Site,
    site_name: str,
) -> Study:
    """A [[study]] table (its [defaults] beneath it) as a checked `Study`; on a
    SUMO-network site, tuned on the site's own demand, named `site_name`."""
    controller = table.string("controller", choices=registry.CONTROLLERS)
    table.check(
        registry.get(controller).tuned,
        "controller",
        f"{controller} is computed, not tuned",
        f"drop the study and list {controller} in robustness.controllers",
    )
    profile: Profile | None = None
    demand: Demand | None = None
    if intersection.own_demand:
        for key in ("profile", "arrivals"):
            table.check(
                key not in table,
                key,
                "a SUMO-network site's demand is its own (its "
                "route files, a four-leg junction's counts)",
                "leave it out",
            )
        table.check(
            registry.get(controller).tuned_on(intersection),
            "controller",
            f"{controller} runs the network's own program here: nothing to tune",
            f"drop the study and list {controller} in robustness.controllers",
        )
    else:
        profile = table.located("profile", registry.load_profile, table.string("profile"))
        demand = Demand(profile)
    spaces = table.table("space", None)
    if spaces is not None and controller in spaces:
        space_table = spaces.table(controller)
    elif spaces is not None and not any(name in spaces for name in registry.CONTROLLERS):
        space_table = spaces  # one flat space for this study
    else:
        space_table = None  # the registry's default ranges
    sampler = table.choice("sampler", SAMPLERS, "tpe")
    share = table.choice("share", SHARES, "light")
    context = registry.Context(intersection, demand)
    specs = registry.get(controller).parameters_for(intersection, share)
    ties = read_ties(table, [spec.name for spec in specs])
    where = table.where("controller")
    space = read_space(space_table, controller, sampler, context, where, ties, share)
    trials, pruner, p_threshold = search_budget(
        table, len(training_seeds), "training seeds", "raise training_seeds.count"
    )
    parallel, batch_size, stop = search_mode(table)
    study = Study(
        name=table.string("name", f"{profile.name if profile else site_name}-{controller}"),
        profile=profile,
        controller=controller,
        space=space,
        trials=trials,
        sampler=sampler,
        sampler_seed=table.integer("sampler_seed", 0),
        pruner=pruner,
        p_threshold=p_threshold,
        parallel=parallel,
        batch_size=batch_size,
        arrivals=SITE_DEMAND if profile is None else table.choice("arrivals", ARRIVALS, "random"),
        training_seeds=training_seeds,
        enqueue_paper=table.boolean("enqueue_paper", True),
        demand=site_name if profile is None else profile.name,
        ties=ties,
        stop=stop,
        share=share,
    )
    if study.paper_params:
        try:
            registry.get(controller).validate(study.paper_params, context)
        except InputError as error:
            raise table.error("profile", f"its paper_optimum.{controller}: {error}") from None
    return study
