"""Calibration: fit the intersection's SUMO settings to observed values (`tuner calibrate`).

Traffic engineers calibrate a simulation model before they optimise signal
timing: capacity first, then system performance. A calibration file
(`scenarios/calibration/*.toml`, read by `tuner.stages.calibration_file`) names a
base intersection, a targets file of observed values, an optional validation file
(scored and reported, never fitted), a search space over the step length and SUMO
vType attributes, and a budget. One Optuna study searches the space with the engine
`tuner tune` uses (seeded TPE, worker processes, Wilcoxon pruning, resume,
heartbeats); the best settings are written as an intersection file with their
provenance and saturation flow; then every target and validation row is scored on
held-out seeds. `--score-area` scores a written intersection again, in an evaluation
area.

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

from tuner.errors import InputError
from tuner.experiment.root import add_root_argument
from tuner.paths import digest, shown, shown_url
from tuner.search.engine import run_search
from tuner.search.objective import Search, TrialObjective
from tuner.search.storage import open_storage
from tuner.simulation.network import sumo_version
from tuner.site.intersection import EVALUATION_AREAS, Intersection
from tuner.stages.calibration_file import OBJECTIVES, ROOT_HELP, Calibration, load_calibration
from tuner.stages.calibration_scores import score, score_area, summary, write_scores
from tuner.stages.calibration_targets import groups, objective_value, simulate

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    from multiprocessing.synchronize import Lock

    import optuna

    from tuner.search.objective import ObjectiveTrial
    from tuner.search.postgres import StudyLock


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
