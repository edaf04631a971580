"""The paper's queue-estimation experiment (section 2.2, Table 3 and the p sweep).

A single approach (the minor street, alone) under a fixed-time signal with a
45 s red and a capacity of about 1,000 veh/h; Poisson arrivals at degrees of
saturation rho; at the end of every red the true queue and the connected
vehicles' observation (l, t, m, R) at each penetration rate p. Each estimator's
cycle-by-cycle error against the true queue gives the paper's Table 3 (at
p = 0.5) and the errors against p.

The overflow-queue case (section 2.2, "Q > 0", its Table of %dEN errors): beside
est1-est3 (Eq. 5), ``est_overflow`` (Eq. 6 with known p and lambda, Akcelik's
E(Q_i) for cycle i of the run) is scored too, and every estimator's %dEN, the
difference of the mean queue from the true mean relative to it, is summarised
for rho above `OVERFLOW_RHO`, where overflow queues form (`overflow_errors`).
For a queued CV, Eq. 6 with (p_hat_1, lambda_hat_1) or (p_hat_2, lambda_hat_2)
is est2 or est3 (its t' term cannot be observed here; see `est_overflow`), so
their %dEN is the analogue of the paper's columns. The paper's %dCV rests on
its model variance V(D_i), whose terms it leaves undefined: not computed.

Each finished (rho, seed) run is saved in `RUNS_DIR` beside the tables, under
the settings that change it, so an interrupted experiment resumes with the runs
it lacks (and one with more seeds reuses the runs it has).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from tuner.errors import InputError, ignore_ctrl_c_in_worker, workers_ignore_ctrl_c
from tuner.experiment.root import add_root_argument
from tuner.simulation import simulator
from tuner.simulation.estimators import (
    ESTIMATORS,
    akcelik_overflow_queue_veh,
    est_overflow,
    estimate_queue_veh,
)
from tuner.simulation.network import build_scenario
from tuner.simulation.saturation import saturation_flow_veh_h
from tuner.site.demand import Demand
from tuner.site.intersection import Intersection, simulated_settings
from tuner.site.profile import Profile

RHOS = (0.5, 0.6, 0.7, 0.8, 0.88, 0.985)
PENETRATIONS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
RED_S = 45.0
CAPACITY_VEH_H = 1000.0
TABLE3_PENETRATION = 0.5
ESTIMATES = (*ESTIMATORS, "est_overflow")  # the estimate columns of every table
OVERFLOW_RHO = 0.8  # "Overflow queue becomes more important when rho > 0.80"


def green_for_capacity_s(saturation_veh_h: float) -> float:
    """Whole-second green giving CAPACITY_VEH_H with a RED_S red: s g / (g + R) = c."""
    if saturation_veh_h <= CAPACITY_VEH_H:
        raise InputError(f"saturation flow {saturation_veh_h:.0f} veh/h is below the capacity")
    return float(round(RED_S * CAPACITY_VEH_H / (saturation_veh_h - CAPACITY_VEH_H)))


def observe(
    intersection: Intersection,
    rho: float,
    seed: int,
    green_s: float,
    horizon_s: float,
    penetrations: Sequence[float] = PENETRATIONS,
) -> pd.DataFrame:
    """One run: a row per end of red and penetration rate, with every estimate."""
    from tuner.simulation.probes import observe_fixed_time_queues

    ignore_ctrl_c_in_worker()
    volume_veh_h = rho * CAPACITY_VEH_H
    rate_veh_s = volume_veh_h / 3600.0
    # X, vehicles per cycle at the design capacity; so rho_hat = lambda C / X = rho.
    capacity_veh_per_cycle = CAPACITY_VEH_H * (green_s + RED_S) / 3600.0
    profile = Profile(f"estimation-rho{rho:g}", "", horizon_s, (0.0,), (volume_veh_h,))
    files = build_scenario(intersection, Demand(profile))
    rows = []
    for cycle, row in enumerate(
        observe_fixed_time_queues(files, seed, green_s, RED_S, horizon_s, penetrations)
    ):
        for p, obs in row["observations"].items():
            out = {
                "rho": rho,
                "seed": seed,
                "cycle": cycle,
                "penetration": p,
                "true_veh": row["true_veh"],
                "l": obs.last_cv_position_veh,
                "t_s": obs.last_cv_join_time_s,
                "m": obs.cvs_in_queue,
            }
            for name in ESTIMATORS:
                out[name] = estimate_queue_veh(name, obs, p, rate_veh_s)
            overflow_veh = akcelik_overflow_queue_veh(rho, capacity_veh_per_cycle, cycle + 1)
            out["est_overflow"] = est_overflow(obs, p, rate_veh_s, overflow_veh)
            rows.append(out)
    return pd.DataFrame(rows)


def errors(observations: pd.DataFrame) -> pd.DataFrame:
    """Per rho and p: the true mean queue, each estimate's mean, RMSE, and RMSE
    relative to the true mean (%), as in the paper's Table 3, and its %dEN:
    100 (true mean - mean) / true mean (positive: it underestimates)."""
    rows = []
    for (rho, p), group in observations.groupby(["rho", "penetration"]):
        true = group["true_veh"].to_numpy(float)
        true_mean = true.mean()
        row = {"rho": rho, "penetration": p, "cycles": len(group), "true_mean_veh": true_mean}
        for name in ESTIMATES:
            estimate = group[name].to_numpy(float)
            rmse = float(np.sqrt(np.mean((estimate - true) ** 2)))
            row[f"{name}_mean_veh"] = estimate.mean()
            row[f"{name}_rmse_veh"] = rmse
            row[f"{name}_rmse_pct"] = 100.0 * rmse / true_mean if true_mean > 0 else np.nan
            row[f"{name}_den_pct"] = (
                100.0 * (true_mean - estimate.mean()) / true_mean if true_mean > 0 else np.nan
            )
        rows.append(row)
    return pd.DataFrame(rows)


def overflow_errors(table: pd.DataFrame) -> pd.DataFrame:
    """The overflow-queue summary from `errors`: per p and rho above
    `OVERFLOW_RHO`, the true mean queue and each estimate's %dEN."""
    columns = ["penetration", "rho", "cycles", "true_mean_veh"] + [
        f"{name}_den_pct" for name in ESTIMATES
    ]
    high = table[table["rho"] > OVERFLOW_RHO]
    return high[columns].sort_values(["penetration", "rho"]).reset_index(drop=True)


SETTINGS_FILE = "estimation_settings.json"
RUNS_DIR = "runs"  # one CSV per finished (rho, seed) run, and the settings they were run with


def _settings(intersection: Intersection, seeds: int, horizon_s: float) -> dict:
    site = simulated_settings(intersection)
    site.pop("evaluation", None)  # the minor approach alone: the same in every area
    return {
        "intersection": site,
        "seeds": seeds,
        "horizon_s": horizon_s,
        "rhos": RHOS,
        **simulator.identity_settings(),
        "penetrations": PENETRATIONS,
        "estimates": ESTIMATES,
    }


def _run_settings(intersection: Intersection, horizon_s: float) -> dict:
    """What changes one (rho, seed) run's observations: not how many seeds or rhos."""
    every = _settings(intersection, 0, horizon_s)
    return {key: value for key, value in every.items() if key not in ("seeds", "rhos")}


def is_current(out_dir: Path, intersection: Intersection, seeds: int, horizon_s: float) -> bool:
    """Whether `out_dir` holds this experiment's results for this intersection
    and these settings."""
    stored = _read_json(out_dir / SETTINGS_FILE)
    return stored == _as_stored(_settings(intersection, seeds, horizon_s))


def _read_json(path: Path) -> object:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def _as_stored(settings: dict) -> dict:
    return json.loads(json.dumps(settings))  # tuples as lists


def _write_atomically(path: Path, text: str) -> None:
    """Write `path` whole or not at all (a Ctrl-C or a kill leaves the old file or none)."""
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text)
    os.replace(partial, path)


def _runs_for(runs_dir: Path, settings: dict) -> Path:
    """`runs_dir`, holding only runs made with `settings`: runs of other settings
    (another intersection or horizon) are deleted."""
    runs_dir.mkdir(parents=True, exist_ok=True)
    if _read_json(runs_dir / SETTINGS_FILE) != _as_stored(settings):
        for stale in runs_dir.glob("*.csv"):
            stale.unlink()
        _write_atomically(runs_dir / SETTINGS_FILE, json.dumps(settings) + "\n")
    return runs_dir


def _run_path(runs_dir: Path, rho: float, seed: int) -> Path:
    return runs_dir / f"rho{rho:g}-seed{seed}.csv"


def _read_run(path: Path) -> pd.DataFrame:
    """A saved run's observations, exactly as observed: the python engine parses with
    float(), which gives back every value `to_csv` wrote (shortest repr)."""
    return pd.read_csv(path, engine="python")


def _observe_run(
    intersection: Intersection, rho: float, seed: int, green_s: float, horizon_s: float
) -> tuple[float, int, pd.DataFrame]:
    """Worker: one run, and which it was."""
    return rho, seed, observe(intersection, rho, seed, green_s, horizon_s)


def run_estimation(
    intersection: Intersection,
    out_dir: Path,
    seeds: int = 5,
    horizon_s: float = 3600.0,
    jobs: int | None = None,
) -> dict[str, Path]:
    """Run every rho and seed on `intersection`'s minor approach, in parallel
    processes; write the CSVs. Each run's observations are saved as it finishes
    (`RUNS_DIR`, at full precision), so an interrupted experiment resumes with
    the runs it lacks, and the tables come from the saved runs either way."""
    from joblib import Parallel, delayed
    from tqdm import tqdm

    if seeds < 1:
        raise InputError(f"--seeds: must be >= 1, got {seeds}")
    saturation_veh_h = saturation_flow_veh_h(intersection)
    green_s = green_for_capacity_s(saturation_veh_h)
    runs_dir = _runs_for(out_dir / RUNS_DIR, _run_settings(intersection, horizon_s))
    tasks = [(rho, seed) for rho in RHOS for seed in range(seeds)]
    pending = [(rho, seed) for rho, seed in tasks if not _run_path(runs_dir, rho, seed).exists()]
    bar = tqdm(
        total=len(tasks),
        initial=len(tasks) - len(pending),
        desc="estimation runs",
        unit="run",
        file=sys.stderr,
        dynamic_ncols=True,
    )
    try:
        if pending:
            n_jobs = min(jobs or os.cpu_count() or 1, len(pending))
            parallel = Parallel(
                n_jobs=n_jobs, backend="loky", batch_size=1, return_as="generator_unordered"
            )
            runs = (
                delayed(_observe_run)(intersection, rho, seed, green_s, horizon_s)
                for rho, seed in pending
            )
            with workers_ignore_ctrl_c():  # the pool starts here
                finished = parallel(runs)
            try:
                for rho, seed, frame in finished:
                    _write_atomically(_run_path(runs_dir, rho, seed), frame.to_csv(index=False))
                    bar.update(1)
            finally:
                with warnings.catch_warnings():  # "N tasks ... have been cancelled" after Ctrl-C
                    warnings.simplefilter("ignore", UserWarning)
                    finished.close()
    finally:
        bar.close()
    frames = [_read_run(_run_path(runs_dir, rho, seed)) for rho, seed in tasks]
    observations = pd.concat(frames).sort_values(["rho", "seed", "cycle", "penetration"])
    table = errors(observations)
    paths = {
        "observations": out_dir / "estimation_cycles.csv",
        "errors": out_dir / "estimation_errors.csv",
        "table3": out_dir / "table3_estimators.csv",
        "overflow": out_dir / "estimation_overflow.csv",
    }
    (out_dir / SETTINGS_FILE).unlink(missing_ok=True)  # the tables are being rewritten
    observations.to_csv(paths["observations"], index=False, float_format="%.4f")
    table.to_csv(paths["errors"], index=False, float_format="%.4f")
    table[table["penetration"] == TABLE3_PENETRATION].to_csv(
        paths["table3"], index=False, float_format="%.4f"
    )
    overflow = overflow_errors(table)
    overflow.to_csv(paths["overflow"], index=False, float_format="%.4f")
    # Last: the settings say the tables are current (`is_current`).
    settings = _settings(intersection, seeds, horizon_s)
    _write_atomically(out_dir / SETTINGS_FILE, json.dumps(settings) + "\n")
    print(
        f"saturation flow {saturation_veh_h:.0f} veh/h; fixed time green {green_s:g} s, "
        f"red {RED_S:g} s"
    )
    print(table[table["penetration"] == TABLE3_PENETRATION].round(2).to_string(index=False))
    print(f"\n%dEN with an overflow queue (rho > {OVERFLOW_RHO:g}):")
    print(overflow.to_string(index=False, float_format="{:.3g}".format))
    return paths


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "estimation",
        help="reproduce the paper's queue-estimator experiment (Table 3, errors against p)",
        description="On the experiment's intersection, the minor approach alone under a "
        "fixed-time signal (45 s red, about 1,000 veh/h capacity) at rho = 0.5 ... 0.985: the "
        "true end-of-red queue against estimators est1-est3 from connected vehicles at "
        "p = 0.1 ... 1.0, and est_overflow (the paper's Eq. 6, with an overflow queue) with "
        "its %dEN errors for rho > 0.8. Writes CSVs where the experiment's report reads "
        "them (and draws them); an interrupted experiment resumes.",
        epilog="example:\n  tuner estimation studies/quick.toml --seeds 5",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="an experiment file, e.g. studies/quick.toml")
    parser.add_argument(
        "--seeds", type=int, help="one-hour runs per rho (default: the file's [estimation], else 5)"
    )
    parser.add_argument(
        "--horizon",
        type=float,
        help="seconds per run (default: the file's [estimation], else 3600)",
    )
    parser.add_argument("--jobs", type=int, help="worker processes (default: all cores)")
    parser.add_argument(
        "--out",
        type=Path,
        help="output directory (default: where the report reads it, ROOT/reports/estimation/)",
    )
    add_root_argument(parser)
    parser.set_defaults(func=_command)


def _command(args: argparse.Namespace) -> None:
    from tuner.experiment.file import Estimation, load_experiment

    experiment = load_experiment(args.experiment, args.root)
    if not experiment.intersection.paper_template:
        raise InputError(
            f"{experiment.path.name}: the queue-estimator experiment runs on the "
            "paper's one-lane approaches, and "
            f"{experiment.intersection_file.stem} is a SUMO-network site; run it "
            "with studies/quick.toml or another experiment on the paper's site"
        )
    settings = experiment.estimation or Estimation()
    run_estimation(
        experiment.template,
        experiment.estimation_dir if args.out is None else args.out,
        settings.seeds if args.seeds is None else args.seeds,
        settings.horizon_s if args.horizon is None else args.horizon,
        args.jobs,
    )
