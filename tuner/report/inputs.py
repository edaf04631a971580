"""Everything the report reads, gathered once into one frozen `Inputs`.

The only module of the report that reads the other stages: the tuned studies
(tuner.stages.tuning), the robustness results, runs and penetration sweep
(tuner.stages.results), the estimator experiment's files (`tuner estimation`), the
calibration's held-out scores and the stored saturation flow. It simulates
nothing. Every other module of tuner.report receives the `Inputs`.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from tuner.controllers import registry
from tuner.errors import InputError
from tuner.experiment.file import Experiment
from tuner.experiment.study import Study
from tuner.paths import shown, shown_url
from tuner.report.labels import (
    ESTIMATION_FILES,
    FIGURE_SCENARIOS,
    PAPER_PROFILES,
    PARAMS,
    has_paper_values,
    paper_key,
)
from tuner.search.storage import open_storage
from tuner.search.trials import simulations_used
from tuner.simulation.measures import Cycle
from tuner.simulation.outcome import Evaluation
from tuner.site.intersection import EVALUATION_AREAS
from tuner.site.profile import Profile
from tuner.stages import results as results_db
from tuner.stages import robustness_plan, tuning
from tuner.stages.calibration_scores import area_scores_path
from tuner.vocabulary import is_base

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

# The estimator experiment (`tuner estimation`) writes here, beside reports/<name>/.
SCORE_NUMBERS = ("observed", "simulated", "ci_low", "ci_high", "error_pct", "weight")
# One row of a calibration scores file (`load_scores`): text, SCORE_NUMBERS as floats.
ScoreRow = dict[str, Any]


@dataclass(frozen=True)
class StudyData:
    """One tuned study as the report needs it."""

    study: Study
    trials: pd.DataFrame  # one row per finished trial, in trial-number order
    best: dict[str, float]
    simulations: int

    @property
    def complete(self) -> pd.DataFrame:
        return self.trials[~self.trials["pruned"]]


@dataclass(frozen=True)
class EstimatorExperiment:
    """What `tuner estimation` wrote (None where a file is absent or unreadable)."""

    dir: Path
    table3: pd.DataFrame | None = None
    errors: pd.DataFrame | None = None
    cycles: pd.DataFrame | None = None  # each cycle's true queue and estimates


@dataclass(frozen=True)
class ScenarioRuns:
    """The runs a pair of figures draws: one scenario and arrival type, each seed
    run by both controllers (no seeds: the results have none).

    `label` is the paper's label ("1-1") for its Figs. 7-10 (`paper_figures`
    their numbers), else our scenario label."""

    label: str
    profile: str | None
    scenario: str | None
    arrivals: str
    seeds: tuple[int, ...] = ()
    runs: Mapping[str, tuple[Evaluation, ...]] = field(default_factory=dict)
    paper_figures: tuple[int, int] | None = None


@dataclass(frozen=True)
class Inputs:
    """Every input of one report."""

    experiment: Experiment
    studies: tuple[StudyData, ...]
    results: pd.DataFrame  # tuner.stages.results.load_results
    source: str  # the params_source of the perturbed scenarios
    estimation: EstimatorExperiment | None  # None: the experiment has no [estimation]
    sweep: pd.DataFrame  # tuner.stages.results.load_sweep (empty: no sweep runs)
    sweep_scenarios: tuple[str, ...]  # the sweep's scenario labels in this experiment
    sweep_skipped: tuple[str, ...]  # sweep scenarios whose profile is not in the experiment
    scores: tuple[ScoreRow, ...] | None  # the calibration's held-out scores
    # the same rows scored in the other evaluation areas (`tuner calibrate --score-area`)
    area_scores: Mapping[str, tuple[ScoreRow, ...]]
    figure_runs: tuple[ScenarioRuns, ...]
    # (arrivals, controller) -> cycles
    cycles_1_1: Mapping[tuple[str, str], tuple[Cycle, ...]]
    # the paper's Table 4, profile -> controller -> parameters
    paper_optimum: Mapping[str, Mapping[str, dict[str, float]]]
    saturation_flow_veh_h: float | None
    sumo_version: str
    notes: tuple[str, ...]  # what could not be read, and why

    @property
    def paper_profiles(self) -> tuple[str, ...]:
        """The experiment's profiles that have the paper's values (profile1-3)."""
        return tuple(p for p in self.experiment.profiles if has_paper_values(p))

    @property
    def own_profiles(self) -> tuple[str, ...]:
        """The engineer's own profiles: no paper values to compare against."""
        return tuple(p for p in self.experiment.profiles if not has_paper_values(p))


def profile_of(study: Study) -> Profile:
    """The profile a study is tuned on: every study has one off a SUMO-network site."""
    assert study.profile is not None, "on a SUMO-network site"
    return study.profile


def gather(experiment: Experiment, storage: str | None = None) -> Inputs:
    """Read every input of the report once.

    InputError (exit 2) when no study is tuned yet or the robustness stage has
    not run; anything else missing is left out and said in `notes`."""
    notes: list[str] = []
    studies = _load_studies(experiment, storage, notes)
    results = results_db.load_results(experiment)
    source = main_source(results)
    present = tuple(label for _, label, _, _ in robustness_plan.sweep_scenarios(experiment))
    runs = _RunCache(experiment, source)
    scores = load_scores(experiment.intersection_file, experiment.template.calibration)
    return Inputs(
        experiment=experiment,
        studies=studies,
        results=results,
        source=source,
        estimation=_load_estimation(experiment, notes) if experiment.estimation else None,
        sweep=_load_sweep(experiment) if present else pd.DataFrame(),
        sweep_scenarios=present,
        sweep_skipped=tuple(
            s
            for s in experiment.robustness.sweep_scenarios
            if experiment.robustness.penetration_rates and s not in present
        ),
        scores=scores,
        area_scores=load_area_scores(experiment.intersection_file, scores),
        figure_runs=tuple(_figure_runs(experiment, results, source, runs)),
        cycles_1_1=_cycles_1_1(results, source, runs),
        paper_optimum=_paper_optimum(experiment),
        saturation_flow_veh_h=results_db.saturation_flow_veh_h(experiment),
        sumo_version=results_db.simulated_on(experiment) or _sumo_version(),
        notes=tuple(notes),
    )


def main_source(results: pd.DataFrame) -> str:
    """The params_source of the perturbed scenarios: "best" unless the stage ran
    with --params paper."""
    perturbed = results.loc[~results["scenario"].map(is_base), "params_source"].unique()
    return "best" if "best" in perturbed or len(perturbed) == 0 else str(perturbed[0])


# --------------------------------------------------------------------------- studies


def _trials_frame(optuna_study: optuna.Study, study: Study) -> pd.DataFrame:
    """Finished trials (complete, or pruned with a partial mean) in number order,
    with cumulative simulations and the best complete value so far."""
    import optuna

    rows = []
    for trial in sorted(optuna_study.get_trials(deepcopy=False), key=lambda t: t.number):
        attrs = trial.user_attrs
        value = trial.value if trial.state == optuna.trial.TrialState.COMPLETE else None
        sims = int(attrs.get("simulations", len(trial.intermediate_values)))
        rows.append(
            {
                "number": trial.number,
                "finished": value is not None,
                "value": math.nan if value is None else float(value),
                "pruned": bool(attrs.get("pruned", False))
                or trial.state == optuna.trial.TrialState.PRUNED,
                "paper": bool(attrs.get("paper", False)),
                "simulations": sims,
                **{p: trial.params.get(p, math.nan) for p in PARAMS[study.controller]},
            }
        )
    columns = [
        "number",
        "finished",
        "value",
        "pruned",
        "paper",
        "simulations",
        *PARAMS[study.controller],
    ]
    df = pd.DataFrame(rows, columns=columns)
    df["cum_simulations"] = df["simulations"].cumsum()
    df = df[df["finished"]].drop(columns="finished").reset_index(drop=True)
    complete_values = df["value"].where(~df["pruned"])
    df["best_so_far"] = complete_values.cummin().ffill()
    return df


def _load_studies(
    experiment: Experiment, storage: str | None, notes: list[str]
) -> tuple[StudyData, ...]:
    """Every study of the experiment found in storage with a complete trial."""
    url = storage or experiment.storage_url
    open_storage(url, must_exist=True)  # a storage that cannot be opened says why, not below
    loaded = []
    for study in experiment.studies:
        try:
            optuna_study = tuning.load_study(experiment, study, storage)
        except InputError:
            notes.append(f"Study {study.name} is not in {shown_url(url)} (not tuned yet).")
            continue
        trials = _trials_frame(optuna_study, study)
        if not (~trials["pruned"]).any():
            notes.append(f"Study {study.name} has no complete trial yet.")
            continue
        try:
            best = dict(tuning.best_params(experiment, study, storage))
        except InputError as error:
            notes.append(f"Study {study.name}: {error}")
            continue
        loaded.append(StudyData(study, trials, best, int(simulations_used(optuna_study))))
    if not loaded:
        raise InputError(
            f"no tuned studies for {experiment.name} in {shown_url(url)}: "
            f"run `tuner tune {shown(experiment.path)}` first"
        )
    return tuple(loaded)


# --------------------------------------------------------------------------- other stages


def _load_estimation(experiment: Experiment, notes: list[str]) -> EstimatorExperiment:
    """The estimator experiment's tables and figure (None where absent)."""
    folder = experiment.estimation_dir
    table3_path = folder / ESTIMATION_FILES["table3"]
    if not table3_path.exists():
        notes.append(
            f"Table 3 (queue estimators): no {shown(table3_path)}; run `tuner estimation` first."
        )
        return EstimatorExperiment(folder)
    errors_path, cycles_path = (folder / ESTIMATION_FILES[k] for k in ("errors", "cycles"))
    try:
        table3 = pd.read_csv(table3_path)
        errors = pd.read_csv(errors_path) if errors_path.exists() else None
        cycles = pd.read_csv(cycles_path) if cycles_path.exists() else None
    except (OSError, ValueError, pd.errors.ParserError) as error:
        notes.append(
            f"Table 3 (queue estimators): cannot read {shown(folder)} ({error}); rerun "
            "`tuner estimation`."
        )
        return EstimatorExperiment(folder)
    return EstimatorExperiment(folder, table3, errors, cycles)


def _load_sweep(experiment: Experiment) -> pd.DataFrame:
    """The penetration sweep's runs (empty when the stage stored none)."""
    try:
        return results_db.load_sweep(experiment)
    except InputError:
        return pd.DataFrame(columns=list(results_db.SWEEP_COLUMNS))


def _number(text: str | None) -> float:
    """A scores file's cell as a number; NaN when it is empty, absent or not one."""
    if text is None:
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def load_scores(
    intersection_file: Path, provenance: Mapping[str, Any]
) -> tuple[ScoreRow, ...] | None:
    """The held-out scores `tuner calibrate` wrote beside a calibrated intersection,
    or None."""
    name = provenance.get("scores")
    path = Path(intersection_file).parent / name if name else None
    if path is None or not path.exists():
        return None
    return _read_scores(path, "subject")  # a file older than the area column: subject


def _read_scores(path: Path, area: str) -> tuple[ScoreRow, ...]:
    """A scores file's rows, in evaluation `area` unless they say which."""
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        row["area"] = row.get("area") or area
        for key in SCORE_NUMBERS:
            row[key] = _number(row.get(key))
    return tuple(rows)


def load_area_scores(
    intersection_file: Path, scores: Sequence[ScoreRow] | None
) -> dict[str, tuple[ScoreRow, ...]]:
    """Beside a calibrated intersection's held-out `scores` (`load_scores`), the
    same rows in the other evaluation areas that `tuner calibrate --score-area`
    wrote, by area."""
    if not scores:
        return {}
    out: dict[str, tuple[ScoreRow, ...]] = {}
    for area in EVALUATION_AREAS:
        path = area_scores_path(intersection_file, area)
        if area != scores[0]["area"] and path.exists():
            out[area] = _read_scores(path, area)
    return out


def _paper_optimum(experiment: Experiment) -> dict[str, dict[str, dict[str, float]]]:
    """The paper's Table 4 from its profile files, when the experiment has one of them."""
    if not any(has_paper_values(p) for p in experiment.profiles):
        return {}
    found: dict[str, dict[str, dict[str, float]]] = {}
    for name in PAPER_PROFILES:
        try:
            found[name] = dict(registry.load_profile(name).paper_optimum)
        except InputError:
            continue
    return found


def _sumo_version() -> str:
    from tuner.simulation.network import sumo_version

    try:
        return sumo_version()
    except Exception as error:  # noqa: BLE001 - a version string must not stop the report
        return f"unknown ({error.__class__.__name__})"


# --------------------------------------------------------------------------- runs


class _RunCache:
    """Each stored run read once (a figure and the 1-1 section share some)."""

    def __init__(self, experiment: Experiment, source: str) -> None:
        self.experiment, self.source = experiment, source
        self.runs: dict[tuple[str, str, str, str, int], Evaluation] = {}

    def get(
        self, profile: str, scenario: str, arrivals: str, controller: str, seed: int
    ) -> Evaluation:
        key = (profile, scenario, arrivals, controller, int(seed))
        if key not in self.runs:
            self.runs[key] = results_db.load_run(self.experiment, *key, self.source)
        return self.runs[key]


def _scenario_runs(
    results: pd.DataFrame,
    runs: _RunCache,
    label: str,
    profile: str | None,
    scenario: str | None,
    arrivals: str,
    paper_figures: tuple[int, int] | None = None,
) -> ScenarioRuns:
    """Every seed of one scenario and arrival type run by both controllers."""
    if profile is None or scenario is None:  # not in the results: no seeds
        return ScenarioRuns(label, profile, scenario, arrivals, paper_figures=paper_figures)
    found = results[
        (results["profile"] == profile)
        & (results["scenario"] == scenario)
        & (results["arrivals"] == arrivals)
        & (results["street"] == "overall")
    ]
    seeds = sorted(
        set.intersection(
            *(set(found.loc[found["controller"] == c, "seed"]) for c in registry.PAPER_CONTROLLERS)
        )
    )
    by_controller = (
        {
            c: tuple(runs.get(profile, scenario, arrivals, c, s) for s in seeds)
            for c in registry.PAPER_CONTROLLERS
        }
        if seeds
        else {}
    )
    return ScenarioRuns(
        label,
        profile,
        scenario,
        arrivals,
        tuple(int(s) for s in seeds),
        by_controller,
        paper_figures,
    )


def _figure_runs(
    experiment: Experiment, results: pd.DataFrame, source: str, runs: _RunCache
) -> Iterator[ScenarioRuns]:
    """The paper's Figs. 7-10 scenarios (platoon arrivals) when its profiles are in the
    experiment; for each of the engineer's own profiles, its base demand."""
    mine = results[results["params_source"] == source]
    if any(has_paper_values(p) for p in experiment.profiles):
        platoon = mine[mine["arrivals"] == "platoon"]
        for key, figures in FIGURE_SCENARIOS.items():
            profile = next((p for p in experiment.profiles if paper_key(p, key) == key), None)
            labels = platoon.loc[platoon["profile"] == profile, "scenario"].unique()
            scenario = (
                next((str(s) for s in labels if paper_key(profile, s) == key), None)
                if profile is not None
                else None
            )
            yield _scenario_runs(platoon, runs, key, profile, scenario, "platoon", figures)
    for profile in experiment.profiles:
        if has_paper_values(profile):
            continue
        base = mine[(mine["profile"] == profile) & mine["scenario"].map(is_base)]
        arrivals = (
            "random"
            if (base["arrivals"] == "random").any()
            else next(iter(base["arrivals"]), "random")
        )
        scenario = next(iter(base["scenario"]), None)
        yield _scenario_runs(mine, runs, scenario or profile, profile, scenario, arrivals)


def _cycles_1_1(
    results: pd.DataFrame, source: str, runs: _RunCache
) -> dict[tuple[str, str], tuple[Cycle, ...]]:
    """Scenario 1-1's complete cycles over every run, per arrivals and controller."""
    wanted = results[
        (results["profile"] == "profile1")
        & (results["scenario"] == "1-1")
        & (results["params_source"] == source)
        & (results["street"] == "overall")
    ]
    cycles: dict[tuple[str, str], list[Cycle]] = {}
    for r in wanted.itertuples(index=False):
        run = runs.get(r.profile, r.scenario, r.arrivals, r.controller, r.seed)
        cycles.setdefault((r.arrivals, r.controller), []).extend(
            c for c in run.cycles if c.complete
        )
    return {key: tuple(value) for key, value in cycles.items()}
