"""What stopping at convergence costs in quality: `stop = "converged"` against the full
trial budget, on held-out seeds (issue 19).

Each named study of an experiment file (by default `make paper`'s profile 1 studies)
is tuned twice, as its file says (`stop = "converged"`, `trials` the cap) and with
every trial of the cap (`stop = "trials"`), each in a fresh temporary root. Batches
make the converged study the full one's first trials, so the comparison is of where
each stops. Both choices are then simulated on the same held-out seeds (paired), and
the table gives trials, simulations, the choices, their held-out delays and the 95 %
confidence interval of the paired difference: tied when it holds 0.

    python benchmarks/bench_converged.py [--experiment studies/paper.toml]
        [--study profile1-typical --study profile1-ql] [--holdout 30] [--jobs 2]
"""

from __future__ import annotations

import argparse
import math
import statistics
import tempfile
import time
from pathlib import Path

from joblib import Parallel, delayed
from scipy import stats

from tuner.experiment import load_experiment
from tuner.search.trials import finished, simulations_used
from tuner.simulation.evaluation import evaluate
from tuner.stages import tuning

HOLDOUT_FIRST = 30_000  # disjoint from the training seeds (0-9) and the stage's (10000-)


def _delay(experiment_path: str, study_name: str, params: dict, seed: int) -> float:
    """One held-out simulation in a joblib worker process (libsumo: one per process)."""
    from tuner.site.demand import Demand

    experiment = load_experiment(experiment_path)
    study = experiment.study(study_name)
    demand = Demand(study.profile, study.arrivals, 1.0, 1.0, experiment.horizon_s)
    return evaluate(experiment.intersection, demand, study.controller, params, seed).overall.delay_s


def _tuned(text: str, name: str, root: Path, jobs: int) -> dict:
    """Tune study `name` of the experiment `text` under `root`: its trials, simulations,
    wall time and chosen parameters."""
    path = root / "experiment.toml"
    path.write_text(text)
    experiment = load_experiment(path, root=root)
    started = time.monotonic()
    tuning.tune(experiment, only=name, jobs=jobs)
    wall_s = time.monotonic() - started
    optuna_study = tuning.load_study(experiment, name)
    return {
        "trials": len(finished(optuna_study.get_trials(deepcopy=False))),
        "simulations": simulations_used(optuna_study),
        "wall_s": wall_s,
        "params": tuning.best_params(experiment, name),
    }


def _shown(params: dict) -> str:
    return ", ".join(f"{k} {v:g}" for k, v in params.items())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--experiment", default="studies/paper.toml")
    parser.add_argument("--study", action="append", help="a study name (repeatable)")
    parser.add_argument("--holdout", type=int, default=30, help="held-out seeds (default 30)")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    names = args.study or ["profile1-typical", "profile1-ql"]
    text = Path(args.experiment).read_text()
    if 'stop = "converged"' not in text:
        parser.error(f"{args.experiment}: no stop = \"converged\" to compare against")
    full_text = text.replace('stop = "converged"', 'stop = "trials"')
    seeds = list(range(HOLDOUT_FIRST, HOLDOUT_FIRST + args.holdout))
    print(f"{args.experiment}: converged against every trial; {args.holdout} held-out seeds "
          f"from {HOLDOUT_FIRST}, {args.jobs} processes", flush=True)  # fmt: skip
    rows = []
    for name in names:
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            converged = _tuned(text, name, Path(a), args.jobs)
            full = _tuned(full_text, name, Path(b), args.jobs)
        runs = [(p, s) for p in (converged["params"], full["params"]) for s in seeds]
        held = Parallel(n_jobs=args.jobs, backend="loky")(
            delayed(_delay)(str(Path(args.experiment).resolve()), name, p, s) for p, s in runs)
        ours, theirs = held[: len(seeds)], held[len(seeds) :]
        diffs = [c - f for c, f in zip(ours, theirs)]
        mean = statistics.fmean(diffs)
        sd = statistics.stdev(diffs)
        half = stats.t.ppf(0.975, len(diffs) - 1) * sd / math.sqrt(len(diffs)) if sd else 0.0
        rows.append((name, converged, full, statistics.fmean(ours), statistics.fmean(theirs),
                     mean, half))  # fmt: skip
    print("\n| study | stop | trials | simulations | wall (s) | chosen | held-out delay (s/veh) |")
    print("|:--|:--|--:|--:|--:|:--|--:|")
    for name, converged, full, ours, theirs, _, _ in rows:
        for label, run, delay in (("converged", converged, ours), ("every trial", full, theirs)):
            print(f"| {name} | {label} | {run['trials']} | {run['simulations']} | "
                  f"{run['wall_s']:.0f} | {_shown(run['params'])} | {delay:.3f} |")
    print()
    for name, converged, full, _, theirs, mean, half in rows:
        tied = "tied" if mean - half <= 0 <= mean + half else "NOT tied"
        share = converged["simulations"] / full["simulations"]
        print(f"{name}: converged - every trial {mean:+.3f} s/veh ({100 * mean / theirs:+.2f} %), "
              f"95 % CI [{mean - half:+.3f}, {mean + half:+.3f}]: {tied}; "
              f"{100 * share:.0f} % of the simulations")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
