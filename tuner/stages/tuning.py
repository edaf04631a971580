"""Tuning: Optuna studies that replace the paper's grid search (section 2.1, Table 4).

Each `Study` of an experiment file becomes one plain Optuna study, searched by
the engine of `tuner.search.engine` (worker processes, pruning, resume, heartbeats) in
ROOT/studies/<name>.db unless `--storage` names another. A trial evaluates one
parameter set seed by seed on the training seeds; each seed's overall average
delay is one pruning step. The paper's Table 4 optimum is enqueued once.

Per trial `user_attrs`: `seeds`, `delay_s`, `stops`, `queue_m` (lists, one
entry per seed), `simulations` (kept current while the trial runs), `recalled`
(seeds taken from an earlier trial at the same parameters, not simulated again),
`wall_s`, `pruned`, and `paper` on the trial enqueued with the paper's Table 4
optimum.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from tuner.errors import InputError
from tuner.experiment.file import Experiment, load_experiment
from tuner.experiment.root import add_root_argument
from tuner.experiment.space import Parameter
from tuner.experiment.study import Study
from tuner.paths import shown_url
from tuner.search import batches
from tuner.search.engine import Outcome, run_search, target_trials
from tuner.search.objective import Search, TrialObjective
from tuner.search.samplers import make_pruner, make_sampler
from tuner.search.storage import open_storage
from tuner.search.trials import best_trial, same_params, state
from tuner.simulation import simulator
from tuner.site.intersection import simulated_settings

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    from multiprocessing.synchronize import Lock

    import optuna

    from tuner.search.objective import ObjectiveTrial
    from tuner.search.postgres import StudyLock
    from tuner.simulation.measures import StreetMeasures


@dataclasses.dataclass(frozen=True)
class ControllerSearch(Search):
    """Tune one controller's parameters on one profile (a `[[study]]`)."""

    experiment: Experiment
    study: Study

    @property
    def owner(self) -> str:
        return self.experiment.name

    def config(self) -> dict:
        study = self.study
        config = {
            "profile": study.profile.name if study.profile else None,
            "controller": study.controller,
            "arrivals": study.arrivals,
            "training_seeds": list(study.training_seeds),
            "horizon_s": self.experiment.horizon_s,
            "space": {p.name: [p.low, p.high, p.step] for p in study.space},
            **({"ties": dict(study.ties)} if study.ties else {}),
            # the site simulated: a study resumed on another one is refused
            "intersection": simulated_settings(self.experiment.intersection),
            **simulator.identity_settings(),
        }
        return config

    def objective(self, lock: Lock | StudyLock | None = None) -> Objective:
        return Objective(self.experiment, self.study, lock)

    def enqueue(self, optuna_study: optuna.Study) -> None:
        _enqueue_paper(optuna_study, self.study)

    @property
    def reference_params(self) -> dict | None:
        return self.study.paper_params if self.study.enqueue_paper else None


def suggest(trial: ObjectiveTrial, study: Study) -> dict[str, float]:
    """Ints with a step for whole-second parameters, floats for beta."""
    params: dict[str, float] = {}
    for p in study.space:
        if p.integer:
            step = int(p.step) if p.step is not None else 1
            params[p.name] = trial.suggest_int(p.name, int(p.low), int(p.high), step=step)
        else:
            params[p.name] = trial.suggest_float(p.name, p.low, p.high, step=p.step)
    return params


class _Recalled(NamedTuple):
    """One seed's measures, from an earlier trial."""

    delay_s: float
    stops: float
    queue_m: float | None


_MEASURES = _Recalled._fields  # kept per seed in a trial's user attrs


class Objective(TrialObjective):
    """Mean overall delay over the training seeds, evaluated and reported seed by seed."""

    def __init__(
        self, experiment: Experiment, study: Study, lock: Lock | StudyLock | None = None
    ) -> None:
        from tuner.site.demand import Demand

        super().__init__(study.pruner, lock)
        self.experiment = experiment
        self.study = study
        self.demand = (
            None
            if study.profile is None
            # a SUMO-network site's own
            else Demand(study.profile, study.arrivals, 1.0, 1.0, experiment.horizon_s)
        )
        self.measures: dict[int, StreetMeasures | _Recalled] = {}

    def suggest(self, trial: ObjectiveTrial) -> dict[str, float]:
        return self.study.with_ties(suggest(trial, self.study))

    def instances(self) -> list[int]:
        return list(self.study.training_seeds)

    def run(self, params: dict, seed: int) -> tuple[float, int]:
        from tuner.simulation.evaluation import evaluate

        result = evaluate(
            self.experiment.intersection, self.demand, self.study.controller, params, seed
        )
        self.measures[seed] = result.overall
        return result.overall.delay_s, 1

    def recall(self, earlier: optuna.trial.FrozenTrial, seed: int) -> float | None:
        attrs = earlier.user_attrs
        if seed not in attrs.get("seeds", ()):
            return None
        k = attrs["seeds"].index(seed)
        self.measures[seed] = _Recalled(*(attrs[name][k] for name in _MEASURES))
        return self.measures[seed].delay_s

    def value(self, trial: ObjectiveTrial, done: list[int]) -> float:
        overall = [self.measures[seed] for seed in done]
        trial.set_user_attr("seeds", done)
        for name in _MEASURES:
            trial.set_user_attr(name, [getattr(m, name) for m in overall])
        return sum(m.delay_s for m in overall) / len(overall)


def _on_step(p: Parameter, value: float) -> bool:
    if not p.low - 1e-9 <= value <= p.high + 1e-9:
        return False
    if p.step is None:
        return True
    k = (value - p.low) / p.step
    return abs(k - round(k)) < 1e-9


def _enqueue_paper(optuna_study: optuna.Study, study: Study) -> None:
    """Enqueue the paper's Table 4 optimum once (a retry or a finished one counts)."""
    params = study.paper_params
    if not (study.enqueue_paper and params):
        return
    space = {p.name: p for p in study.space}
    for name, value in params.items():
        p = space.get(name)
        if p is None or not _on_step(p, float(value)):
            print(
                f"tuner: note: {study.name}: the paper's {name}={value:g} is outside the search "
                "space or off its step; not enqueued",
                file=sys.stderr,
            )
            return
    for t in optuna_study.get_trials(deepcopy=False):
        if t.state == state().FAIL:
            continue
        fixed = t.system_attrs.get("fixed_params")
        if t.user_attrs.get("paper") or same_params(t.params, params) or same_params(fixed, params):
            return
    typed = {n: (int(v) if space[n].integer else float(v)) for n, v in params.items()}
    optuna_study.enqueue_trial(typed, user_attrs={"paper": True})


# ---------------------------------------------------------------- tuned studies


def _study_of(experiment: Experiment, study: Study | str) -> Study:
    return experiment.study(study) if isinstance(study, str) else study


def load_study(
    experiment: Experiment, study: Study | str, storage: str | None = None
) -> optuna.Study:
    """An existing study; InputError when it was never tuned."""
    import optuna

    study = _study_of(experiment, study)
    url = storage or experiment.storage_url
    backend = open_storage(url, must_exist=True)
    try:
        return optuna.load_study(
            study_name=study.name,
            storage=backend,
            sampler=make_sampler(study),
            pruner=make_pruner(study),
        )
    except KeyError:
        raise InputError(
            f"study {study.name!r} not found in {shown_url(url)}: run "
            f"`tuner tune {experiment.path.name}` first"
        ) from None


def best_params(
    experiment: Experiment, study: Study | str, storage: str | None = None
) -> dict[str, float]:
    """Parameters of the best COMPLETE trial that ran every training seed."""
    study = _study_of(experiment, study)
    trial = best_trial(load_study(experiment, study, storage))
    if trial is None:
        raise InputError(
            f"study {study.name!r} has no complete trial yet: run `tuner tune "
            f"{experiment.path.name}`"
        )
    return study.with_ties(dict(trial.params))


def is_complete(
    experiment: Experiment,
    study: Study | str,
    storage: str | None = None,
    trials: int | None = None,
) -> bool:
    """Whether the study has its target number of finished trials, or has converged
    (`stop = "converged"`); False if missing."""
    study = _study_of(experiment, study)
    try:
        optuna_study = load_study(experiment, study, storage)
    except InputError:
        return False
    return batches.stopped(study, optuna_study, target_trials(study, trials))


def tune(
    experiment: Experiment,
    only: str | None = None,
    jobs: int = 1,
    trials: int | None = None,
    storage: str | None = None,
) -> list[Outcome]:
    """Create or resume every study of an experiment (or the one named `only`)."""
    if jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    if trials is not None and trials < 1:
        raise InputError(f"--trials: must be >= 1, got {trials}")
    studies = [experiment.study(only)] if only is not None else list(experiment.studies)
    if storage is None:
        experiment.storage_path.parent.mkdir(parents=True, exist_ok=True)
    url = storage or experiment.storage_url
    open_storage(url)  # fail on a bad storage before any work
    return [run_search(ControllerSearch(experiment, s), url, jobs, trials) for s in studies]


# ---------------------------------------------------------------- command line


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "tune",
        help="create or resume the Optuna studies of an experiment file",
        description="Tune each study of an experiment file with Optuna: every trial is "
        "simulated seed by seed on the training seeds and pruned (Wilcoxon) when significantly "
        "worse than the best. Studies live in ROOT/studies/<name>.db unless --storage says "
        "otherwise; rerunning the command resumes them up to their trial target.",
        epilog="examples:\n  tuner tune studies/smoke.toml\n"
        "  tuner tune studies/paper.toml --only profile1-ql --jobs 2\n"
        "  tuner tune studies/cologne1.toml --jobs 2    # RESCO's real intersection\n"
        "  optuna studies --storage sqlite:///studies/smoke.db",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="an experiment file, e.g. studies/quick.toml")
    parser.add_argument("--only", metavar="NAME", help="tune only this study (e.g. profile1-ql)")
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="worker processes sharing the storage (default 1; one simulation each)",
    )
    parser.add_argument(
        "--trials",
        type=int,
        metavar="N",
        help="finished trials to reach per study (default: the file's)",
    )
    parser.add_argument(
        "--storage",
        metavar="URL",
        help="an Optuna storage URL (default: sqlite:///ROOT/studies/<name>.db); "
        "postgresql://user:password@host/db shares the studies between machines",
    )
    add_root_argument(parser)
    parser.set_defaults(func=_command)


def _command(args: argparse.Namespace) -> None:
    experiment = load_experiment(args.experiment, args.root)
    for outcome in tune(experiment, args.only, args.jobs, args.trials, args.storage):
        print(outcome.line())
