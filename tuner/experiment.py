"""Experiment files (studies/*.toml): which studies to tune, how to test them,
and where their outputs go.

An experiment names a set of studies (profile x controller), each with its
search space, budget, sampler and pruner, plus the robustness stage's settings.
Training seeds and robustness seeds are disjoint by construction and checked.
On a SUMO-network site (cologne1, a four-leg junction: `tuner.simulation.sites`) the
demand is the site's own (a study's `demand` is the site's name, its arrivals
`SITE_DEMAND`), each per-phase parameter is one per green phase
(`registry.Controller.parameters_for`), and the robustness stage runs its held-out
seeds at that demand, and with `perturbation` each of its two street groups scaled
as the paper's streets are (`tuner.simulation.site_demand`); no CV queue sources.
Read through `tuner.config` into frozen dataclasses; every check is made on
loading, so a bad file fails every command the same way, naming its field.

Outputs live under a root directory, the current one unless `--root` says
otherwise, never beside the file: ROOT/studies/<name>.db (the Optuna studies),
ROOT/results/<name>/ (the robustness stage), ROOT/reports/<name>/ (the report)
and ROOT/reports/estimation/ (the queue-estimator experiment). Input paths in
the file (an intersection) are relative to the file's folder.
"""

from __future__ import annotations

import argparse
import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Final, Literal

from tuner.config import Table, read_toml
from tuner.controllers import registry
from tuner.errors import InputError
from tuner.search.engine import search_budget, search_mode
from tuner.search.objective import Parallel, Pruner, Sampler, Stop
from tuner.search.samplers import SAMPLERS
from tuner.simulation.estimators import ESTIMATORS
from tuner.simulation.saturation import controller_context
from tuner.simulation.sites import load_site
from tuner.site.demand import ARRIVALS, Arrivals, Demand
from tuner.site.intersection import (
    INTERSECTION_FILE,
    Intersection,
    intersection_path,
)
from tuner.site.network_site import NetworkSite
from tuner.site.profile import Profile

# The arrivals of a SUMO-network site's runs: its own route files or counts, as given.
SITE_DEMAND: Final = "site"
StudyArrivals = Arrivals | Literal["site"]  # "site": a SUMO-network site's own demand
# The scenarios where QL control matters most (the paper's Figs. 7-10).
SWEEP_SCENARIOS = ("1-1", "3-1")
FIELDS = (
    "name",
    "intersection",
    "horizon_s",
    "training_seeds",
    "defaults",
    "study",
    "robustness",
    "estimation",
)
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
    "arrivals",
    "enqueue_paper",
    "tie",
)
ROBUSTNESS_FIELDS = (
    "seeds",
    "perturbation",
    "arrivals",
    "penetration_rates",
    "sweep_scenarios",
    "estimator",
    "controllers",
)
ROOT_HELP = (
    "the directory for outputs: ROOT/studies/<name>.db, ROOT/results/<name>/ and "
    "ROOT/reports/<name>/ (default: the current directory)"
)


@dataclass(frozen=True)
class Parameter:
    """One dimension of a search space: [low, high] with an optional step."""

    name: str
    low: float
    high: float
    step: float | None
    integer: bool

    def grid(self) -> list[float]:
        """The stepped values (a grid study's parameters all have a step)."""
        assert self.step is not None, f"{self.name} has no step"
        n = int(round((self.high - self.low) / self.step))
        return [self.low + k * self.step for k in range(n + 1)]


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

    def with_ties(self, sampled: dict[str, float]) -> dict[str, float]:
        """A trial's parameters with the tied ones filled in."""
        return sampled | {tied: sampled[source] for tied, source in self.ties}

    @property
    def paper_params(self) -> dict[str, float] | None:
        return None if self.profile is None else self.profile.paper_optimum.get(self.controller)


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


@dataclass(frozen=True)
class Estimation:
    """The queue-estimator experiment that `tuner run` runs before the report."""

    seeds: int = 5
    horizon_s: float = 3600.0


@dataclass(frozen=True)
class Experiment:
    """A whole experiment file, resolved and validated, and its output root."""

    name: str
    path: Path
    root: Path
    intersection: Intersection | NetworkSite
    intersection_file: Path
    horizon_s: float | None
    studies: tuple[Study, ...]
    robustness: Robustness
    estimation: Estimation | None = None

    @property
    def profiles(self) -> tuple[str, ...]:
        """The studies' profile names, each once, in file order."""
        return tuple(dict.fromkeys(s.profile.name for s in self.studies if s.profile))

    @property
    def demands(self) -> tuple[str, ...]:
        """The studies' demands, each once, in file order: the profiles, or a network
        site's own (its name)."""
        return tuple(dict.fromkeys(s.demand for s in self.studies))

    @property
    def on_network_site(self) -> bool:
        return isinstance(self.intersection, NetworkSite)

    def profile(self, demand: str) -> Profile | None:
        """The profile a demand name stands for (None: a network site's own)."""
        return next((s.profile for s in self.studies if s.demand == demand), None)

    @property
    def storage_path(self) -> Path:
        """The default storage's SQLite file."""
        return self.root / "studies" / f"{self.name}.db"

    @property
    def storage_url(self) -> str:
        return f"sqlite:///{self.storage_path}"

    @property
    def results_dir(self) -> Path:
        return self.root / "results" / self.name

    @property
    def report_dir(self) -> Path:
        return self.root / "reports" / self.name

    @property
    def estimation_dir(self) -> Path:
        """The queue-estimator experiment's tables and figure, which the report reads."""
        return self.root / "reports" / "estimation"

    def study(self, name: str) -> Study:
        for study in self.studies:
            if study.name == name:
                return study
        known = ", ".join(s.name for s in self.studies)
        raise InputError(f"--only: no study named {name!r} in {self.path.name}; known: {known}")


def add_root_argument(parser: argparse.ArgumentParser, help: str = ROOT_HELP) -> None:
    """The `--root DIR` option of every command that reads or writes outputs."""
    parser.add_argument("--root", type=Path, metavar="DIR", help=help)


def output_root(root: Path | str | None) -> Path:
    """Where outputs go: `root`, an existing directory, or the current one."""
    root = Path.cwd() if root is None else Path(root)
    if not root.is_dir():
        raise InputError(f"--root: {root} is not a directory; create it or give another")
    return root.resolve()


def _ties(table: Table, names: list[str]) -> tuple[tuple[str, str], ...]:
    """`tie = { gmax3 = "gmax1", ... }`: each key a parameter taking the value of the
    one it names, which is searched (not itself tied)."""
    ties = table.table("tie", None)
    if ties is None:
        return ()
    ties.allow(names, "parameter")
    pairs = []
    for tied in ties.data:
        source = ties.string(tied, choices=names)
        ties.check(
            source != tied and source not in ties.data,
            tied,
            f"{source} is not searched (tied itself)",
            "tie it to a searched one",
        )
        pairs.append((tied, source))
    return tuple(pairs)


def _space(
    space: Table | None,
    controller: str,
    sampler: Sampler,
    context: registry.Context,
    where: str,
    ties: tuple[tuple[str, str], ...] = (),
) -> tuple[Parameter, ...]:
    """The search space (the registry's default ranges where the file gives none,
    `where` naming the study in errors), the tied parameters left out; its low and
    high bounds must each make a valid controller."""
    tied = dict(ties)
    all_specs = registry.get(controller).parameters_for(context.intersection)
    specs = [spec for spec in all_specs if spec.name not in tied]
    parameters = []
    if space is None:
        for spec in specs:
            low, high = map(float, spec.search_range)
            if sampler == "grid" and not spec.integer:
                raise InputError(
                    f"{where}: the grid sampler needs a step for "
                    f"{spec.name}; write space.{controller}.{spec.name} = "
                    "[low, high, step]"
                )
            parameters.append(
                Parameter(spec.name, low, high, 1.0 if sampler == "grid" else None, spec.integer)
            )
    else:
        for name in tied:
            space.check(
                name not in space,
                name,
                f"{name} is tied to {tied[name]}",
                "give its range to that one, or untie it",
            )
        space.allow([spec.name for spec in specs], "parameter")
        for spec in specs:
            name = spec.name
            low, high, step = space.interval(name, step=True)
            if spec.integer:
                space.check(
                    low.is_integer() and high.is_integer(),
                    name,
                    f"{name} is whole-numbered ({spec.unit})",
                    "use whole-number bounds",
                )
                space.check(
                    step is None or step.is_integer(), name, f"step {step or 0:g} must be whole"
                )
            space.check(
                sampler != "grid" or step is not None,
                name,
                "the grid sampler needs a step",
                "write [low, high, step]",
            )
            parameters.append(Parameter(name, low, high, step, spec.integer))
    # Every corner: the parameters' constraints are linear (a step below a limit,
    # say), so a box whose corners are valid controllers holds no invalid point.
    for corner in itertools.product(*[(p.low, p.high) for p in parameters]):
        params = {p.name: value for p, value in zip(parameters, corner)}
        params |= {name: params[source] for name, source in ties}
        try:
            registry.get(controller).validate(params, context)
        except InputError as error:
            at = space.where(None) if space is not None else f"{where} (default space)"
            shown = ", ".join(f"{name} = {value:g}" for name, value in params.items())
            raise InputError(f"{at}: its corner {shown}: {error}") from None
    return tuple(parameters)


def _study(
    table: Table,
    training_seeds: tuple[int, ...],
    intersection: Intersection | NetworkSite,
    site_name: str,
) -> Study:
    controller = table.string("controller", choices=registry.CONTROLLERS)
    table.check(
        registry.get(controller).tuned,
        "controller",
        f"{controller} is computed, not tuned",
        f"drop the study and list {controller} in robustness.controllers",
    )
    profile: Profile | None = None
    demand: Demand | None = None
    if isinstance(intersection, NetworkSite):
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
    context = registry.Context(intersection, demand)
    names = [spec.name for spec in registry.get(controller).parameters_for(intersection)]
    ties = _ties(table, names)
    space = _space(space_table, controller, sampler, context, table.where("controller"), ties)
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
    )
    if study.paper_params:
        try:
            registry.get(controller).validate(study.paper_params, context)
        except InputError as error:
            raise table.error("profile", f"its paper_optimum.{controller}: {error}") from None
    return study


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
    intersection: Intersection,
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


def _stage_controllers(
    rob: Table, studies: Sequence[Study], intersection: Intersection | NetworkSite
) -> tuple[str, ...]:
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


def _estimation(table: Table | None) -> Estimation | None:
    if table is None:
        return None
    table.allow(("seeds", "horizon_s"))
    return Estimation(
        table.integer("seeds", Estimation.seeds, ge=1),
        table.number("horizon_s", Estimation.horizon_s, gt=0),
    )


def load_experiment(path: Path | str, root: Path | str | None = None) -> Experiment:
    """Read and validate an experiment file; its outputs go under `root` (an
    existing directory; default: the current directory)."""
    path = Path(path)
    root = output_root(root)
    table = read_toml(path, "experiment")
    table.allow(FIELDS)
    name = table.string("name", path.stem)
    table.check(
        re.fullmatch(r"[\w-][\w.-]*", name) is not None,
        "name",
        f"{name!r} cannot name files",
        "use letters, digits, '-', '_' and '.'",
    )
    intersection_name = table.string("intersection", str(INTERSECTION_FILE))
    intersection_file = table.located(
        "intersection", intersection_path, intersection_name, path.parent
    ).resolve()
    intersection = table.located("intersection", load_site, intersection_file)
    if isinstance(intersection, NetworkSite):
        table.check(
            "horizon_s" not in table,
            "horizon_s",
            "a SUMO-network site runs its own period ([network] begin_s to end_s)",
            "leave it out",
        )
    training_seeds = table.seeds("training_seeds")
    defaults = table.table("defaults", Table({}, table.file, "defaults"))
    defaults.allow(STUDY_FIELDS)
    studies = []
    for study in table.tables("study"):
        study.allow(STUDY_FIELDS)
        with_defaults = Table(study.data, study.file, study.name, defaults=defaults)
        studies.append(_study(with_defaults, training_seeds, intersection, intersection_file.stem))
    names = [s.name for s in studies]
    table.check(
        len(set(names)) == len(names),
        "study",
        f"study names must be unique, got {', '.join(names)}",
        "give the studies of one profile and controller a name each",
    )
    return Experiment(
        name=name,
        path=path.resolve(),
        root=root,
        intersection=intersection,
        intersection_file=intersection_file,
        horizon_s=table.number("horizon_s", None, gt=0),
        studies=tuple(studies),
        robustness=_site_robustness(table, training_seeds, studies, intersection),
        estimation=_site_estimation(table, intersection),
    )


def _site_robustness(
    table: Table,
    training_seeds: tuple[int, ...],
    studies: Sequence[Study],
    intersection: Intersection | NetworkSite,
) -> Robustness:
    if not isinstance(intersection, NetworkSite):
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


def _site_estimation(table: Table, intersection: Intersection | NetworkSite) -> Estimation | None:
    if isinstance(intersection, NetworkSite):
        table.check(
            "estimation" not in table,
            "estimation",
            "the queue-estimator experiment needs the paper's one-lane approaches",
            "leave [estimation] out",
        )
        return None
    return _estimation(table.table("estimation", None))
