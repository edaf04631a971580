"""What stopping at convergence costs in quality: `stop = "converged"` against the full
trial budget, on held-out seeds (issue 19), for the shipped patience and others.

Each study of an experiment file (by default every study of `make paper`'s
`studies/paper.toml`) is tuned once with every trial of its cap (`stop = "trials"`).
A converged study is the first trials of that very run: batch k is sampled from
batches 0 .. k-1 alone with a sampler seeded by the file's seed and k
(`tuner.search.batches`), and the rule, read between batches, sees only finished
ones; so the rule (`tuner.search.stopping.converged`) is replayed on the run's batch
prefixes, once for each patience. Each choice is then simulated on the same held-out
seeds (paired) and the table gives, per patience, the trials and simulations to the
stop, the choice, and the 95 % confidence interval of its held-out delay less the
full budget's: tied when it holds 0.

    python benchmarks/bench_converged.py [--experiment studies/paper.toml]
        [--study profile1-typical ...] [--patience 24 ...] [--holdout 30] [--jobs 2]
        [--root DIR]

About 700 simulations a study for the full run (`--root` keeps the studies, so a rerun
adds only what is missing) and 30 per distinct choice; on 2 cores about 4 minutes a
study.
"""

from __future__ import annotations

import argparse
import math
import statistics
import tempfile
from pathlib import Path
from types import SimpleNamespace

from joblib import Parallel, delayed
from scipy import stats

from tuner.experiment.file import load_experiment
from tuner.search import stopping
from tuner.search.trials import best_trial
from tuner.stages import tuning

HOLDOUT_FIRST = 30_000  # disjoint from the training seeds (0-9) and the stage's (10000-)


def _delay(experiment_path: str, study_name: str, params: dict, seed: int) -> float:
    """One held-out simulation in a joblib worker process (libsumo: one per process)."""
    from tuner.simulation.evaluation import evaluate
    from tuner.site.demand import Demand

    experiment = load_experiment(experiment_path)
    study = experiment.study(study_name)
    demand = Demand(study.profile, study.arrivals, 1.0, 1.0, experiment.horizon_s)
    return evaluate(experiment.intersection, demand, study.controller, params, seed).overall.delay_s


def _as_study(trials: list) -> SimpleNamespace:
    """What the stopping rule and `best_trial` read of a study: its trials."""
    return SimpleNamespace(get_trials=lambda deepcopy=False, states=None: trials)


def _run(trials: list) -> dict:
    """The trials, simulations and choice of a study that ran `trials`."""
    simulations = sum(int(t.user_attrs.get("simulations", 0)) for t in trials)
    return {
        "trials": len(trials),
        "simulations": simulations,
        "params": best_trial(_as_study(trials)).params,
    }


def _stop(trials: list, batch_size: int, patience: int) -> dict:
    """Where a converged study capped at len(trials) with `patience` stops: the first
    batch end at which the rule holds (`tuner.search.batches.stopped`), else the cap."""
    minimum = stopping.minimum_trials(len(trials))
    ends = range(batch_size, len(trials), batch_size)
    stop = next(
        (
            end
            for end in ends
            if stopping.converged(_as_study(trials[:end]), patience=patience, min_trials=minimum)
        ),
        len(trials),
    )
    return _run(trials[:stop])


def _shown(params: dict) -> str:
    return ", ".join(
        f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in params.items()
    )


def _paired(ours: list[float], theirs: list[float]) -> tuple[float, float]:
    """Mean and 95 % half-width of ours - theirs."""
    diffs = [a - b for a, b in zip(ours, theirs, strict=True)]
    sd = statistics.stdev(diffs)
    half = stats.t.ppf(0.975, len(diffs) - 1) * sd / math.sqrt(len(diffs)) if sd else 0.0
    return statistics.fmean(diffs), half


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--experiment", default="studies/paper.toml")
    parser.add_argument("--study", action="append", help="a study name (default: every one)")
    parser.add_argument(
        "--patience",
        action="append",
        type=int,
        help=f"finished trials (default: {stopping.PATIENCE}, the shipped one, and 16, 32, 40)",
    )
    parser.add_argument("--holdout", type=int, default=30, help="held-out seeds (default 30)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--root", type=Path, help="keep the full studies here (default: a temporary directory)"
    )
    args = parser.parse_args(argv)
    patiences = sorted(set(args.patience or [16, stopping.PATIENCE, 32, 40]))
    text = Path(args.experiment).read_text()
    with tempfile.TemporaryDirectory() as tmp:
        root = args.root or Path(tmp)
        root.mkdir(parents=True, exist_ok=True)
        path = root / "every_trial.toml"
        path.write_text(text.replace('stop = "converged"', 'stop = "trials"'))
        experiment = load_experiment(path, root=root)
        names = args.study or [s.name for s in experiment.studies]
        seeds = list(range(HOLDOUT_FIRST, HOLDOUT_FIRST + args.holdout))
        print(
            f"{args.experiment}: the converged rule replayed on every trial's run; "
            f"{args.holdout} held-out seeds from {HOLDOUT_FIRST}, {args.jobs} processes",
            flush=True,
        )
        results = {p: [] for p in patiences}
        for name in names:
            tuning.tune(experiment, only=name, jobs=args.jobs)
            trials = sorted(
                tuning.load_study(experiment, name).get_trials(deepcopy=False),
                key=lambda t: t.number,
            )
            full = _run(trials)
            stops = {p: _stop(trials, experiment.study(name).batch_size, p) for p in patiences}
            choices = list(
                {str(r["params"]): r["params"] for r in (full, *stops.values())}.values()
            )
            held = Parallel(n_jobs=args.jobs, backend="loky")(
                delayed(_delay)(str(path), name, params, seed)
                for params in choices
                for seed in seeds
            )
            delay = {
                str(p): held[k * len(seeds) : (k + 1) * len(seeds)] for k, p in enumerate(choices)
            }
            reference = delay[str(full["params"])]
            print(
                f"\n{name}: every trial ({full['trials']}): {full['simulations']} simulations, "
                f"{_shown(full['params'])}, held-out {statistics.fmean(reference):.3f} s/veh"
            )
            print(
                "| patience | trials | simulations | chosen | held-out - every trial (s/veh) "
                "| 95 % CI | |"
            )
            print("|--:|--:|--:|:--|--:|:--|:--|")
            for p, stop in stops.items():
                mean, half = _paired(delay[str(stop["params"])], reference)
                tied = mean - half <= 0 <= mean + half
                results[p].append((stop["simulations"], full["simulations"], tied))
                print(
                    f"| {p} | {stop['trials']} | {stop['simulations']} | "
                    f"{_shown(stop['params'])} | {mean:+.3f} "
                    f"({100 * mean / statistics.fmean(reference):+.2f} %) | "
                    f"[{mean - half:+.3f}, {mean + half:+.3f}] | "
                    f"{'tied' if tied else 'NOT tied'} |",
                    flush=True,
                )
    print(f"\nover {len(names)} studies:")
    for p, rows in results.items():
        used, every = sum(r[0] for r in rows), sum(r[1] for r in rows)
        print(
            f"  patience {p}: {used} simulations ({100 * used / every:.0f} % of every trial's "
            f"{every}), tied in {sum(r[2] for r in rows)} of {len(rows)}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
