"""Fake inputs for the report's tests: tiny Optuna studies written to a temporary
SQLite file, and robustness results, runs and sweep served through a monkeypatched
tuner.stages.results. No simulation runs.

The `fake` fixture is registered for every test in conftest.py (pytest_plugins)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from tests import stage_files
from tuner.experiment.file import load_experiment
from tuner.simulation.estimators import TRUE_QUEUES
from tuner.simulation.measures import Cycle, CycleGreen, StreetMeasures, TimeSeriesBin
from tuner.simulation.outcome import Evaluation
from tuner.vocabulary import profile_numbers, scenarios

PAPER_SCENARIOS = [f"{p}-{s}" for p in (1, 2, 3) for s in (1, 2, 3, 4)]


# An engineer's own profile, as in the README (no paper values; a reference for typical only).
OWN_PROFILE = """description = "Main St and 5th Ave, weekday pm peak"
interval_s = 900.0
major_veh_h = [900, 1250, 1300, 950]
minor_veh_h = [250, 380, 420, 300]

[paper_optimum]
typical = { gmax1 = 60, gmax2 = 20 }
"""


def write_own_profile(tmp_path) -> str:
    """The README's main-and-5th profile in tmp_path; its path for an experiment file."""
    path = tmp_path / "main-and-5th.toml"
    path.write_text(OWN_PROFILE)
    return str(path)


# --------------------------------------------------------------------------- fake inputs


def write_experiment(
    tmp_path,
    profiles=("profile1", "profile2", "profile3"),
    name="fake",
    horizon_s=None,
    seeds=3,
    sweep="",
    estimation=False,
    perturbation=0.2,
    pruner="wilcoxon",
):
    """An experiment file in tmp_path/studies/ (stage_files.write_experiment), so
    storage, results and report directories all land under tmp_path."""
    return stage_files.write_experiment(
        tmp_path,
        name,
        profiles=profiles,
        intersection=None,
        horizon_s=horizon_s,
        trials=12,
        pruner=pruner,
        seeds=seeds,
        arrivals=("random", "platoon"),
        sweep=sweep,
        perturbation=perturbation,
        tail="[estimation]" if estimation else "",
    )


def _fake_delay(controller: str, params: dict, profile_index: int) -> float:
    if controller == "typical":
        return (
            20
            + profile_index
            + ((params["gmax1"] - 70) / 15) ** 2
            + ((params["gmax2"] - 18) / 5) ** 2
        )
    return (
        19
        + profile_index
        + (params["beta"] - 2.8) ** 2
        + ((params["lb1"] - 60) / 20) ** 2
        + ((params["lb2"] - 11) / 4) ** 2
    )


def write_studies(experiment, trials: int = 14) -> None:
    """Tiny Optuna studies under the names tuning uses, with its user_attrs."""
    import optuna
    from optuna.distributions import FloatDistribution, IntDistribution

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    rng = np.random.default_rng(7)
    for index, study in enumerate(experiment.studies):
        optuna_study = optuna.create_study(
            storage=experiment.storage_url, study_name=study.name, direction="minimize"
        )
        dists = {
            p.name: FloatDistribution(p.low, p.high)
            if not p.integer
            else IntDistribution(int(p.low), int(p.high))
            for p in study.space
        }
        for number in range(trials):
            if number == 0 and study.paper_params:
                params, paper = dict(study.paper_params), True
            else:
                params = {
                    p.name: (
                        float(rng.uniform(p.low, min(p.high, p.low + 80)))
                        if not p.integer
                        else int(rng.integers(p.low, min(p.high, p.low + 80)))
                    )
                    for p in study.space
                }
                paper = False
            value = _fake_delay(study.controller, params, index // 2)
            pruned = study.pruner == "wilcoxon" and number % 4 == 3
            sims = 3 if pruned else len(study.training_seeds)
            attrs = {
                "pruned": pruned,
                "simulations": sims,
                "paper": paper,
                "delay_s": [value] * sims,
            }
            optuna_study.add_trial(
                optuna.trial.create_trial(
                    params=params, distributions=dists, value=value, user_attrs=attrs
                )
            )


def fake_results(experiment, seeds=None) -> pd.DataFrame:
    """One row per run and street, like tuner.stages.results.load_results."""
    from tuner.stages import tuning

    rng = np.random.default_rng(3)
    seeds = seeds or list(experiment.robustness.seeds)
    rows = []
    numbers = profile_numbers(experiment.profiles)
    for p_index, profile in enumerate(experiment.profiles):
        number = numbers[profile]
        best = {
            s.controller: tuning.best_params(experiment, s)
            for s in experiment.studies
            if s.profile.name == profile
        }
        paper = {
            s.controller: s.paper_params for s in experiment.studies if s.profile.name == profile
        }
        for k, (scenario, major_scale, minor_scale) in enumerate(
            scenarios(number, experiment.robustness.perturbation)
        ):
            sources = ["best", "paper"] if k == 0 and all(paper.values()) else ["best"]
            for source in sources:
                for arrivals in ("random", "platoon"):
                    for seed in seeds:
                        noise = rng.normal(0, 0.6)
                        for controller in ("typical", "ql"):
                            params = (best if source == "best" else paper)[controller]
                            level = 12 + 4 * p_index + 10 * (major_scale + minor_scale - 2)
                            gain = 0.9 if controller == "ql" else 1.0
                            if source == "paper":
                                gain += 0.03
                            for street, factor in (
                                ("overall", 1.0),
                                ("major", 0.8),
                                ("minor", 1.5),
                            ):
                                delay = (level + noise) * gain * factor + (
                                    2.0 if arrivals == "platoon" else 0.0
                                )
                                rows.append(
                                    {
                                        "profile": profile,
                                        "scenario": scenario,
                                        "major_scale": major_scale,
                                        "minor_scale": minor_scale,
                                        "arrivals": arrivals,
                                        "controller": controller,
                                        "params_source": source,
                                        "params": json.dumps(params, sort_keys=True),
                                        "seed": seed,
                                        "street": street,
                                        "delay_s": delay,
                                        "stops": delay / 20,
                                        "queue_m": delay * 0.8,
                                        "max_queue_m": delay * 3,
                                        "vehicles": 900,
                                        "served": 880,
                                        "max_outs": int(
                                            (
                                                minor_scale * 20
                                                if street == "minor"
                                                else major_scale * 8
                                            )
                                            * gain
                                        ),
                                    }
                                )
    return pd.DataFrame(rows)


def fake_run(experiment, profile, scenario, arrivals, controller, seed, params_source=None):
    """One run, like tuner.stages.results.load_run: 60 cycles, 12 bins (no measures:
    the report reads those from the results table)."""
    rng = np.random.default_rng([seed, controller == "ql", int(scenario[-1])])
    cycles, t = [], 0.0
    for k in range(60):
        surge = 1.0 + (15 <= k < 40) * 0.6
        major_max = 75.0 if controller == "typical" else float(max(55, 40 + rng.normal(20, 8)))
        minor_max = 15.0 if controller == "typical" else float(max(10, rng.normal(14, 4) * surge))
        major = float(min(major_max, max(10, rng.normal(30, 8) * surge)))
        minor = float(min(minor_max + 2, max(5, rng.normal(10, 3) * surge)))
        length = major + minor + 6
        greens = (
            CycleGreen("major", major, major_max, major >= major_max, 5.0),
            CycleGreen("minor", minor, minor_max, minor >= minor_max, 3.0),
        )
        cycles.append(Cycle(t, length, k < 59, greens))
        t += length
    series = []
    for street in ("major", "minor"):
        for b in range(12):
            height = 1.0 if controller == "typical" else 0.6
            peak = 1 + 2 * math.exp(-(((b - 5) / 2.5) ** 2)) * height
            series.append(
                TimeSeriesBin(
                    street=street,
                    begin_s=300.0 * b,
                    delay_s=10 * peak + rng.normal(0, 0.5),
                    stops=0.5 * peak,
                    queue_m=20 * peak * (2 if street == "minor" else 1),
                    vehicles=80,
                )
            )
    levels = scenarios(1, experiment.robustness.perturbation) if experiment else scenarios(1)
    _, major_scale, minor_scale = levels[int(scenario[-1])]
    unmeasured = StreetMeasures(0.0, 0.0, 0.0, 0.0, 0, 0, 0)
    return Evaluation(
        controller=controller,
        params={},
        seed=seed,
        arrivals=arrivals,
        major_scale=major_scale,
        minor_scale=minor_scale,
        queue_source=TRUE_QUEUES,
        overall=unmeasured,
        streets={},
        cycles=cycles,
        time_series=series,
    )


def fake_sweep(results: pd.DataFrame, rates) -> pd.DataFrame:
    """QL-B runs of scenarios 1-1 and 3-1 from est2 estimates, like
    tuner.stages.results.load_sweep: the true-queue run's measures, 10 % worse at p -> 0."""
    from tuner.stages import results as results_db

    ql = results[
        results["scenario"].isin(["1-1", "3-1"])
        & (results["controller"] == "ql")
        & (results["params_source"] == "best")
    ]
    frames = []
    for p in rates:
        frame = ql.assign(estimator="est2", penetration=float(p))
        for measure in ("delay_s", "stops", "queue_m"):
            frame[measure] = frame[measure] * (1 + 0.1 * (1 - p))
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)[list(results_db.SWEEP_COLUMNS)]


def write_estimation(root: Path, with_errors: bool = True) -> Path:
    """reports/estimation/ as `tuner estimation` writes it (made-up numbers)."""
    folder = root / "reports" / "estimation"
    folder.mkdir(parents=True, exist_ok=True)
    rows = []
    for k, rho in enumerate((0.5, 0.6, 0.7, 0.8, 0.88, 0.985)):
        for p in (0.1, 0.5, 1.0):
            true = 6.0 + 3 * k
            row = {"rho": rho, "penetration": p, "cycles": 195, "true_mean_veh": true}
            for j, name in enumerate(("est1", "est2", "est3")):
                rmse = (1 - p + 0.1) * (1 + j) * (1 + k / 5)
                row[f"{name}_mean_veh"] = true * (1 + 0.01 * j)
                row[f"{name}_rmse_veh"] = rmse
                row[f"{name}_rmse_pct"] = 100 * rmse / true
            rows.append(row)
    errors = pd.DataFrame(rows)
    errors[errors["penetration"] == 0.5].to_csv(
        folder / "table3_estimators.csv", index=False, float_format="%.4f"
    )
    if with_errors:
        errors.to_csv(folder / "estimation_errors.csv", index=False, float_format="%.4f")
    cycles = pd.DataFrame(
        [
            {
                "rho": rho,
                "seed": 0,
                "cycle": c,
                "penetration": p,
                "true_veh": 6.0 + c % 4,
                **{name: 6.0 + c % 4 + j - 1 for j, name in enumerate(("est1", "est2", "est3"))},
            }
            for rho in (0.5, 0.985)
            for c in range(10)
            for p in (0.1, 0.5, 1.0)
        ]
    )
    cycles.to_csv(folder / "estimation_cycles.csv", index=False, float_format="%.4f")
    return folder


_STUDIES_CACHE: dict[tuple, bytes] = {}


def _placeholder(*args, **kwargs):
    path = next(a for a in args if isinstance(a, Path))
    path.write_bytes(b"placeholder")
    return path


@pytest.fixture
def fake(tmp_path, monkeypatch):
    """Build an experiment with fake studies and results; returns a factory. A profile
    "own" is the README's main-and-5th (no paper values)."""
    from tuner.report.plots import cv as cv_plots
    from tuner.report.plots import paper as paper_plots
    from tuner.report.plots import tuning as tuning_plots
    from tuner.stages import results as results_db

    def make(
        profiles=("profile1", "profile2", "profile3"),
        name="fake",
        horizon_s=None,
        figures=False,
        sweep="",
        estimation=False,
        perturbation=0.2,
        pruner="wilcoxon",
    ):
        if not figures:  # drawing is slow; tests that look at figures ask for them
            drawings = {
                paper_plots: ("green_times", "time_series", "improvements"),
                tuning_plots: ("convergence", "landscape"),
                cv_plots: ("penetration_sweep", "estimation"),
            }
            for module, names in drawings.items():
                for name_ in names:
                    monkeypatch.setattr(module, name_, _placeholder)
        files = [write_own_profile(tmp_path) if p == "own" else p for p in profiles]
        path = write_experiment(
            tmp_path,
            files,
            name,
            horizon_s,
            sweep=sweep,
            estimation=estimation,
            perturbation=perturbation,
            pruner=pruner,
        )
        experiment = load_experiment(path)
        db = path.with_suffix(".db")
        if (profiles, pruner) in _STUDIES_CACHE:  # writing trials one by one to SQLite is slow
            db.write_bytes(_STUDIES_CACHE[profiles, pruner])
        else:
            write_studies(experiment)
            _STUDIES_CACHE[profiles, pruner] = db.read_bytes()
        results = fake_results(experiment)
        monkeypatch.setattr(results_db, "load_results", lambda e: results.copy())
        monkeypatch.setattr(results_db, "load_run", fake_run)
        stored_flow = experiment.intersection.calibration.get("saturation_flow_veh_h")
        monkeypatch.setattr(results_db, "saturation_flow_veh_h", lambda e: stored_flow)
        if experiment.robustness.penetration_rates:
            sweep = fake_sweep(results, experiment.robustness.penetration_rates)
            monkeypatch.setattr(results_db, "load_sweep", lambda e: sweep.copy())
        return experiment

    monkeypatch.chdir(tmp_path)
    return make


def read(path) -> pd.DataFrame:
    return pd.read_csv(path, keep_default_na=False, na_values=[""])
