"""Calibration: fit the intersection's SUMO settings to observed values (`tuner calibrate`).

Traffic engineers calibrate a simulation model before they optimise signal
timing: capacity first, then system performance. A calibration file
(`scenarios/calibration/*.toml`) names a base intersection, a targets file of
observed values, an optional validation file (scored and reported, never
fitted), a search space over the step length and SUMO vType attributes, and a
budget. One Optuna study searches the space with the engine `tuner tune` uses
(seeded TPE, worker processes, Wilcoxon pruning, resume, heartbeats); the best
settings are written as an intersection file with their provenance and
saturation flow; then every target and validation row is scored on held-out
seeds. `--score-area` scores a written intersection again, in an evaluation area.

The objective, the weighted RMS (or mean absolute) relative error over the
targets, is defined in `tuner.stages.calibration_targets`; each (seed, simulation) is
one pruning step reporting that error over the targets the simulation measures.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics as stats
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.config import Table, as_written, read_toml
from tuner.errors import InputError
from tuner.experiment.root import add_root_argument, output_root
from tuner.paths import digest, shown, shown_url
from tuner.search.engine import run_search, search_budget, search_mode
from tuner.search.objective import Parallel, Pruner, Sampler, Search, Stop, TrialObjective
from tuner.search.storage import open_storage
from tuner.simulation.network import sumo_version
from tuner.site.intersection import (
    EVALUATION_AREAS,
    Intersection,
    check_vtype_attribute,
    intersection_path,
    load_intersection,
)
from tuner.stages.calibration_scores import score, score_area, summary, write_scores
from tuner.stages.calibration_targets import (
    Target,
    groups,
    load_targets,
    objective_value,
    simulate,
)

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    from multiprocessing.synchronize import Lock

    import optuna

    from tuner.search.objective import ObjectiveTrial
    from tuner.search.postgres import StudyLock

ROOT_HELP = (
    "the directory for outputs: ROOT/scenarios/intersections/<output>.toml with its "
    "scores, and the study in ROOT/scenarios/calibration/<file>.db (default: the "
    "output the file names, relative to it, and the study beside the file)"
)
STEP = "step_length_s"
TAU_DEFAULT_S = 1.0  # SUMO's default tau
OBJECTIVES = {
    "rms": "weighted RMS relative error over the targets",
    "mean_abs": "weighted mean absolute relative error over the targets",
}
FIELDS = (
    "name",
    "description",
    "base",
    "targets",
    "validation",
    "output",
    "objective",
    "trials",
    "sampler_seed",
    "pruner",
    "p_threshold",
    "parallel",
    "batch_size",
    "stop",
    "training_seeds",
    "heldout_seeds",
    "horizon_s",
    "space",
    "start",
)


@dataclass(frozen=True)
class Dimension:
    """One setting searched: the step length (choices) or a vType attribute [low, high]."""

    name: str
    choices: tuple[float, ...] = ()
    low: float = 0.0
    high: float = 0.0


@dataclass(frozen=True)
class Calibration:
    """A calibration file, resolved and validated. Its fields named as an
    experiment's `Study` are the ones the trial engine reads."""

    name: str
    path: Path
    description: str
    base: Intersection
    base_name: str
    targets: tuple[Target, ...]
    validation: tuple[Target, ...]
    output: Path
    objective: str
    trials: int
    sampler_seed: int
    pruner: Pruner
    p_threshold: float
    parallel: Parallel  # "batches" (the same trials whatever the workers) or "async"
    batch_size: int
    training_seeds: tuple[int, ...]
    heldout_seeds: tuple[int, ...]
    horizon_s: float | None
    dimensions: tuple[Dimension, ...]
    start: tuple[tuple[str, float], ...]
    storage_path: Path  # the default storage's SQLite file
    sampler: Sampler = "tpe"
    stop: Stop = "trials"  # or "converged" (`tuner.search.stopping`), `trials` the cap

    @property
    def storage_url(self) -> str:
        return f"sqlite:///{self.storage_path}"

    @property
    def scores_path(self) -> Path:
        """Held-out scores of every target and validation row, beside the output."""
        return self.output.with_suffix(".scores.csv")

    def settings(self, params: dict[str, float]) -> Intersection:
        """The base intersection with a trial's step length and vType attributes."""
        sim = self.base.simulation
        vehicle = {**sim.vehicle, **{k: v for k, v in params.items() if k != STEP}}
        simulation = dataclasses.replace(
            sim, step_length_s=params.get(STEP, sim.step_length_s), vehicle=vehicle
        )
        return dataclasses.replace(self.base, simulation=simulation, calibration={})


# ---------------------------------------------------------------- loading


def _dimensions(space: Table, base: Intersection) -> tuple[Dimension, ...]:
    space.check(bool(space.data), None, "give at least one setting to calibrate")
    dims = []
    for name in space.data:
        if name == STEP:
            steps = space.numbers(name, gt=0)
            space.check(bool(steps), name, "give the step lengths to choose from, e.g. [0.5, 1.0]")
            dims.append(Dimension(name, choices=tuple(sorted(steps))))
            continue
        check_vtype_attribute(space, name)
        low, high, _ = space.interval(name)
        space.check(low >= 0, name, f"a vType attribute is >= 0, got low {low:g}")
        dims.append(Dimension(name, low=low, high=high))
    steps = next((d.choices for d in dims if d.name == STEP), (base.simulation.step_length_s,))
    tau = next((d for d in dims if d.name == "tau"), None)
    lowest_tau_s = tau.low if tau else base.simulation.vehicle.get("tau", TAU_DEFAULT_S)
    space.check(
        lowest_tau_s >= max(steps),
        "tau",
        f"{lowest_tau_s:g} s can fall below the step length {max(steps):g} s, where "
        "SUMO's vehicles collide",
        "raise tau's low bound or drop the longer steps",
    )
    return tuple(dims)


def _start(start: Table | None, dims: tuple[Dimension, ...]) -> tuple[tuple[str, float], ...]:
    if start is None:
        return ()
    known = {d.name: d for d in dims}
    start.allow(known, "setting of [space]")
    points = []
    for name in start.data:
        d, value = known[name], start.number(name)
        inside = value in d.choices if d.choices else d.low <= value <= d.high
        start.check(inside, name, f"{value!r} is outside its [space] range")
        points.append((name, value))
    return tuple(points)


def _input(table: Table, key: str, folder: Path) -> Path:
    """A file the calibration file names, relative to its folder."""
    path = _path(table.string(key), folder)
    table.check(
        path.is_file(),
        key,
        f"{path} does not exist",
        "give a path relative to the calibration file",
    )
    return path


def _path(value: str, folder: Path) -> Path:
    path = Path(value)
    return path if path.is_absolute() else folder / path


def load_calibration(path: Path | str, root: Path | str | None = None) -> Calibration:
    """Read and validate a calibration file and its targets. Its outputs go where
    the file says, the study beside it; with a `root`, under ROOT/scenarios/ (`ROOT_HELP`)."""
    path = Path(path)
    table = read_toml(path, "calibration")
    table.allow(FIELDS)
    base_name = table.string("base")
    base = table.located("base", load_intersection, intersection_path(base_name, path.parent))
    targets = load_targets(_input(table, "targets", path.parent), base)
    validation: tuple[Target, ...] = ()
    if "validation" in table:
        validation = load_targets(_input(table, "validation", path.parent), base)
    output_text = table.string("output")
    table.check(
        output_text.endswith(".toml"),
        "output",
        f"{as_written(output_text)} is not a .toml file",
        "give the calibrated intersection's path, relative to this file, e.g. "
        '"../intersections/calibrated.toml"',
    )
    if root is None:
        output = _path(output_text, path.parent)
        storage = path.with_suffix(".db")
    else:
        scenarios = output_root(root) / "scenarios"
        output = scenarios / "intersections" / f"{Path(output_text).stem}.toml"
        storage = scenarios / "calibration" / f"{path.stem}.db"
    training_seeds = table.seeds("training_seeds")
    heldout_seeds = table.seeds("heldout_seeds", 10_000)
    table.check(
        not set(training_seeds) & set(heldout_seeds),
        "heldout_seeds",
        "overlaps the training seeds",
        "raise heldout_seeds.first",
    )
    steps = len(groups(targets)) * len(training_seeds)
    parallel, batch_size, stop = search_mode(table)
    trials, pruner, p_threshold = search_budget(
        table, steps, "simulations per trial", "add training seeds"
    )
    dims = _dimensions(table.table("space"), base)
    return Calibration(
        name=table.string("name", path.stem),
        path=path.resolve(),
        description=table.string("description", ""),
        base=base,
        base_name=base_name,
        targets=targets,
        validation=validation,
        output=output.resolve(),
        objective=table.string("objective", "rms", choices=OBJECTIVES),
        trials=trials,
        sampler_seed=table.integer("sampler_seed", 0),
        pruner=pruner,
        p_threshold=p_threshold,
        parallel=parallel,
        batch_size=batch_size,
        training_seeds=training_seeds,
        heldout_seeds=heldout_seeds,
        horizon_s=table.number("horizon_s", None, gt=0),
        dimensions=dims,
        start=_start(table.table("start", None), dims),
        storage_path=storage.resolve(),
        stop=stop,
    )


# ---------------------------------------------------------------- the search


class CalibrationObjective(TrialObjective):
    """A trial: every target's simulation on every training seed, seed by seed."""

    def __init__(self, calibration: Calibration, lock: Lock | StudyLock | None = None) -> None:
        super().__init__(calibration.pruner, lock)
        self.calibration = calibration
        self.groups = groups(calibration.targets)
        self.intersection: Intersection | None = None
        self.simulated: dict[int, list[float]] = {}

    def suggest(self, trial: ObjectiveTrial) -> dict[str, float]:
        params: dict[str, float] = {}
        for d in self.calibration.dimensions:
            if d.choices:
                params[d.name] = trial.suggest_categorical(d.name, list(d.choices))
            else:
                params[d.name] = trial.suggest_float(d.name, d.low, d.high)
        self.intersection = self.calibration.settings(params)
        self.simulated = {}
        return params

    def instances(self) -> list[tuple[int, tuple]]:
        return [(seed, key) for seed in self.calibration.training_seeds for key in self.groups]

    def run(self, params: dict, instance: tuple[int, tuple]) -> tuple[float, int]:
        assert self.intersection is not None, "suggest sets the trial's intersection"
        seed, key = instance
        indices = self.groups[key]
        targets = [self.calibration.targets[i] for i in indices]
        values = simulate(self.intersection, targets, seed, self.calibration.horizon_s)
        for i, value in zip(indices, values):
            self.simulated.setdefault(i, []).append(value)
        return objective_value(targets, values, self.calibration.objective), 1

    def value(self, trial: ObjectiveTrial, done: list) -> float:
        targets = self.calibration.targets
        measured = [i for i in range(len(targets)) if i in self.simulated]
        means = [stats.fmean(self.simulated[i]) for i in measured]
        trial.set_user_attr("simulated_means", dict(zip(map(str, measured), means)))
        return objective_value([targets[i] for i in measured], means, self.calibration.objective)


@dataclass(frozen=True)
class CalibrationSearch(Search):
    """The calibration study, for the trial engine of `tuner.search.engine`."""

    study: Calibration

    @property
    def owner(self) -> str:
        return self.study.name

    @property
    def unit(self) -> str:
        return {"rms": "RMS", "mean_abs": "mean |error|"}[self.study.objective]

    def config(self) -> dict:
        c = self.study
        config = {
            # as before [evaluation] existed, its own [calibration] record left out
            "base": digest({**c.base.record(), "calibration": {}}),
            "targets": [dataclasses.asdict(t) | {"profile": t.row()["profile"]} for t in c.targets],
            "training_seeds": list(c.training_seeds),
            "horizon_s": c.horizon_s,
            "space": [dataclasses.asdict(d) for d in c.dimensions],
            "objective": c.objective,
        }
        return json.loads(json.dumps(config))  # as stored: tuples become lists

    def objective(self, lock: Lock | StudyLock | None = None) -> CalibrationObjective:
        return CalibrationObjective(self.study, lock)

    def enqueue(self, optuna_study: optuna.Study) -> None:
        """The file's `[start]` point, once."""
        start = dict(self.study.start)
        if not start or any(t.user_attrs.get("start") for t in optuna_study.get_trials()):
            return
        optuna_study.enqueue_trial(start, user_attrs={"start": True})


# ---------------------------------------------------------------- output


def write_intersection(
    calibration: Calibration, params: dict[str, float], provenance: dict
) -> Path:
    """The calibrated intersection: the base file's site with the best settings."""
    import tomli_w

    intersection = calibration.settings(params)
    table = intersection.record()
    table["timing"]["min_green_s"] = list(table["timing"]["min_green_s"])
    table["calibration"] = provenance
    header = (
        f"# Written by `tuner calibrate {shown(calibration.path)}`: the "
        f"{Path(calibration.base_name).stem} intersection\n# with the simulation settings that "
        "fit the calibration targets best (see [calibration]).\n"
        "# Regenerate with `make calibrate`; do not edit by hand.\n\n"
    )
    calibration.output.parent.mkdir(parents=True, exist_ok=True)
    tmp = calibration.output.with_suffix(".toml.tmp")
    tmp.write_text(header + tomli_w.dumps(table))
    tmp.replace(calibration.output)
    return calibration.output


def calibrate(
    calibration: Calibration, jobs: int = 1, trials: int | None = None, storage: str | None = None
) -> Path:
    """Search, write the calibrated intersection, score it on held-out seeds."""
    from tuner.simulation.probes import measure_saturation_flow

    if jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    if trials is not None and trials < 1:
        raise InputError(f"--trials: must be >= 1, got {trials}")
    if storage is None:
        calibration.storage_path.parent.mkdir(parents=True, exist_ok=True)
    url = storage or calibration.storage_url
    open_storage(url)  # fail on a bad storage before any work
    calibration.output.parent.mkdir(parents=True, exist_ok=True)  # its journal comes first
    print(
        f"[1/3] calibrating {calibration.name}: {len(calibration.targets)} targets, "
        f"{len(groups(calibration.targets))} simulations x {len(calibration.training_seeds)} "
        "seeds per trial",
        flush=True,
    )
    outcome = run_search(CalibrationSearch(calibration), url, jobs, trials)
    print(outcome.line(), flush=True)
    if outcome.best_params is None or outcome.best_value is None:
        raise InputError(
            f"calibration {calibration.name!r}: no trial ran every simulation; raise --trials"
        )
    # Written to the file to 3 decimals, so scored as written.
    params = {k: round(v, 3) for k, v in outcome.best_params.items()}
    intersection = calibration.settings(params)
    print("[2/3] saturation flow of the calibrated settings", flush=True)
    saturation = measure_saturation_flow(intersection, seeds=calibration.heldout_seeds)
    print("[3/3] scoring every target and validation row on held-out seeds", flush=True)
    scores = score(calibration, intersection, jobs)
    write_scores(calibration.scores_path, scores)
    provenance = {
        "source": shown(calibration.path),
        "description": calibration.description,
        "base": calibration.base_name,
        "storage": shown_url(url),
        "study": calibration.name,
        "objective": OBJECTIVES[calibration.objective],
        "objective_value": round(outcome.best_value, 5),
        "trials": outcome.complete,
        "pruned": outcome.pruned,
        "simulations": outcome.simulations,
        "training_seeds": list(calibration.training_seeds),
        "heldout_seeds": [calibration.heldout_seeds[0], calibration.heldout_seeds[-1]],
        "saturation_flow_veh_h": round(saturation, 1),
        "scores": calibration.scores_path.name,
        "sumo": sumo_version(),  # no date: a rerun writes the same bytes (git has the date)
        **{k: round(v, 4) for k, v in summary(scores).items()},
    }
    path = write_intersection(calibration, params, provenance)
    settings = ", ".join(f"{k} {v:.3g}" for k, v in params.items())
    print(f"calibrated settings: {settings}; saturation flow {saturation:,.0f} veh/h")
    for key, value in summary(scores).items():
        print(f"held-out {key.replace('_', ' ')}: {value:.1f}")
    print(f"intersection: {shown(path)}\nscores: {shown(calibration.scores_path)}")
    return path


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "calibrate",
        help="fit the intersection's SUMO settings (step length, vType) to observed values",
        description="Calibrate the simulation to observed values: an Optuna study over the "
        "step length and SUMO vType attributes of a calibration file's [space], minimising the "
        "weighted RMS relative error over its targets on paired training seeds. Writes the "
        "calibrated intersection file (its [calibration] table says where it came from) and "
        "every target and validation row scored on held-out seeds. Resumable: rerun to finish.",
        epilog="example:\n  tuner calibrate scenarios/calibration/paper.toml --jobs 2\n"
        "  tuner evaluate --intersection calibrated --profile profile1 --controller typical "
        "--params gmax1=75,gmax2=15 --seed 1",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "calibration", type=Path, help="a calibration file, e.g. scenarios/calibration/paper.toml"
    )
    parser.add_argument(
        "--trials", type=int, metavar="N", help="finished trials to reach (default: the file's)"
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="worker processes (default 1; one simulation each)",
    )
    parser.add_argument(
        "--storage",
        metavar="URL",
        help="an Optuna storage URL (default: "
        "sqlite:///<file>.db beside the calibration file, or under ROOT)",
    )
    parser.add_argument(
        "--score-area",
        metavar="AREA",
        help="no search: score the intersection the file wrote on its held-out "
        f"seeds in evaluation area AREA ({', '.join(EVALUATION_AREAS)}); "
        "writes <output>.AREA.scores.csv, or <output>.scores.csv in the "
        "output's own area",
    )
    add_root_argument(parser, ROOT_HELP)
    parser.set_defaults(func=_main)


def _main(args: argparse.Namespace) -> None:
    calibration = load_calibration(args.calibration, args.root)
    if args.score_area is not None:
        for name in ("trials", "storage"):
            if getattr(args, name) is not None:
                raise InputError(f"--{name}: --score-area runs no search; leave it out")
        score_area(calibration, args.score_area, args.jobs)
    else:
        calibrate(calibration, args.jobs, args.trials, args.storage)
