"""Optuna (TPE + Wilcoxon pruning) against the paper's grid search: `make bench-tuning`.

Profile 1, typical actuated controller. The grid is the full one the paper's
method implies, gmax1 30..90 step 5 x gmax2 10..40 step 5 (91 points), each on
every training seed. The sampler is tuner's default (seeded TPE with Wilcoxon
pruning over seeds, run through `tuner.stages.tuning.tune`) on the same stepped space
and the same training seeds, with a much smaller trial budget. Each method's
chosen parameters are then simulated on held-out seeds (the same seeds for
both, so the comparison is paired) and the table reports the simulations each
used, the held-out delay of each choice, and a 95 % confidence interval of the
paired difference. Target: within 1 % of the grid's held-out delay with at most
25 % of its simulations; with `--stop converged` (issue 19), at most 10 %, at the
grid's optimum or statistically tied with it.

The full run is about 1,300 one-hour simulations (15-25 minutes on 2 cores);
`--horizon 600` checks the machinery in about a minute.

One sampler seed is one draw of the search. `--replay N` replays it for sampler
seeds 0 .. N-1 on the grid's own per-seed delays, in seconds and without a
simulation: tuner's batch loop (sampling, Wilcoxon pruning against the earlier
batches' best, recall, the stopping rule) runs in this process with each seed's
delay looked up instead of simulated, so a replay picks the trials the real
search would; the replay of the real run's seed is checked against it. Each
replay's choice is scored on the held-out seeds with the others.
"""

from __future__ import annotations

import argparse
import collections
import concurrent.futures
import contextlib
import dataclasses
import hashlib
import json
import math
import statistics
import sys
import tempfile
import time
import types
from pathlib import Path

from joblib import Parallel, delayed
from scipy import stats

from tuner.experiment.file import load_experiment
from tuner.search import batches
from tuner.search.trials import best_trial, finished, simulations_used
from tuner.simulation.cache import cache_dir
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.site.intersection import INTERSECTION_FILE, load_intersection
from tuner.site.profile import load_profile
from tuner.stages import tuning

PROFILE = "profile1"
CONTROLLER = "typical"
GMAX1 = (30, 90, 5)
GMAX2 = (10, 40, 5)


def _delay(gmax1: int, gmax2: int, seed: int, horizon_s: float | None) -> float:
    """One simulation in a joblib worker process (libsumo: one per process)."""
    intersection = load_intersection(INTERSECTION_FILE)
    demand = Demand(load_profile(PROFILE), "random", 1.0, 1.0, horizon_s)
    params = {"gmax1": gmax1, "gmax2": gmax2}
    return evaluate(intersection, demand, CONTROLLER, params, seed).overall.delay_s


def _grid_points() -> list[tuple[int, int]]:
    g1 = range(GMAX1[0], GMAX1[1] + 1, GMAX1[2])
    g2 = range(GMAX2[0], GMAX2[1] + 1, GMAX2[2])
    return [(a, b) for a in g1 for b in g2]


def _simulate(jobs: int, runs: list[tuple[int, int, int]], horizon_s) -> list[float]:
    parallel = Parallel(n_jobs=jobs, backend="loky")
    return parallel(delayed(_delay)(a, b, seed, horizon_s) for a, b, seed in runs)


MODEL_PACKAGES = ("controllers", "simulation", "site")  # what a simulated delay runs


def _model_digest() -> str:
    """What a simulated delay depends on: the model's code, the intersection and profile."""
    import tuner

    package = Path(tuner.__file__).parent
    digest = hashlib.sha256()
    for path in sorted(p for name in MODEL_PACKAGES for p in (package / name).glob("*.py")):
        digest.update(path.read_bytes())
    digest.update(INTERSECTION_FILE.read_bytes())
    digest.update(repr(load_profile(PROFILE)).encode())
    return digest.hexdigest()[:16]


def _grid_values(jobs: int, runs: list[tuple[int, int, int]], horizon_s) -> tuple[list, float]:
    """The grid's delays and wall time, cached run by run in tuner's cache directory.

    The cache is keyed by the model's code, so a change to the simulation starts
    afresh; an interrupted grid resumes where it stopped.
    """
    key = json.dumps({"horizon_s": horizon_s, "model": _model_digest()})
    path = cache_dir() / f"bench_tuning-grid-{hashlib.sha256(key.encode()).hexdigest()[:16]}.json"
    cached = json.loads(path.read_text()) if path.exists() else {"values": {}, "wall_s": 0.0}
    todo = [r for r in runs if ",".join(map(str, r)) not in cached["values"]]
    if len(todo) < len(runs):
        print(f"grid: {len(runs) - len(todo)} simulations from {path}", flush=True)
    chunk = 10 * jobs * 7
    for i in range(0, len(todo), chunk):
        started = time.monotonic()
        part = todo[i : i + chunk]
        for run, value in zip(part, _simulate(jobs, part, horizon_s)):
            cached["values"][",".join(map(str, run))] = value
        cached["wall_s"] += time.monotonic() - started
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(cached))
        print(
            f"grid: {len(runs) - len(todo) + i + len(part)}/{len(runs)} simulations, "
            f"{cached['wall_s']:.0f} s",
            file=sys.stderr,
            flush=True,
        )
    return [cached["values"][",".join(map(str, r))] for r in runs], cached["wall_s"]


_Seed = collections.namedtuple("_Seed", ("delay_s", "stops", "queue_m"))


class _GridObjective(tuning.Objective):
    """The tuning objective with each seed's delay looked up in the grid, not simulated."""

    def __init__(self, experiment, study, delays: dict):
        super().__init__(experiment, study)
        self.delays = delays

    def run(self, params: dict, seed: int) -> tuple[float, int]:
        delay_s = self.delays[(int(params["gmax1"]), int(params["gmax2"]), seed)]
        self.measures[seed] = _Seed(delay_s, 0.0, 0.0)
        return delay_s, 1


@dataclasses.dataclass(frozen=True)
class _GridSearch(tuning.ControllerSearch):
    delays: dict

    def objective(self, lock=None) -> _GridObjective:
        return _GridObjective(self.experiment, self.study, self.delays)


class _InProcess(concurrent.futures.Executor):
    """A pool that runs each call when it is submitted, in this process."""

    def submit(self, fn, /, *args, **kwargs) -> concurrent.futures.Future:
        future = concurrent.futures.Future()
        future.set_result(fn(*args, **kwargs))
        return future


def _replay(experiment, delays: dict, sampler_seed: int) -> tuple[int, int, tuple[int, int]]:
    """The study searched with `sampler_seed` on the grid's delays by tuner's own batch
    loop (`tuner.search.batches.run_batches`), one trial at a time in this process:
    (trials, simulations, choice)."""
    import optuna

    study = dataclasses.replace(experiment.studies[0], sampler_seed=sampler_seed)
    storage = optuna.storages.InMemoryStorage()
    optuna_study = optuna.create_study(storage=storage, direction="minimize")
    silent = types.SimpleNamespace(update=lambda snapshot: None, note=print)
    batches.run_batches(
        _GridSearch(experiment, study, delays),
        optuna_study,
        storage,
        contextlib.nullcontext(),
        lambda jobs: _InProcess(),
        study.trials,
        study.batch_size,
        1,
        silent,
        0.0,
    )
    best = best_trial(optuna_study).params
    choice = (int(best["gmax1"]), int(best["gmax2"]))
    return len(finished(optuna_study.trials)), simulations_used(optuna_study), choice


def _experiment_file(directory: Path, args) -> Path:
    horizon = f"horizon_s = {args.horizon}\n" if args.horizon else ""
    path = directory / "bench_tuning.toml"
    path.write_text(
        'name = "bench_tuning"\n'
        f'intersection = "{INTERSECTION_FILE.resolve()}"\n'
        f"{horizon}"
        f"training_seeds = {{ count = {args.seeds} }}\n"
        "[[study]]\n"
        f'profile = "{PROFILE}"\n'
        f'controller = "{CONTROLLER}"\n'
        f"trials = {args.trials}\n"
        f'stop = "{args.stop}"\n'
        'sampler = "tpe"\n'
        f"sampler_seed = {args.sampler_seed}\n"
        'pruner = "wilcoxon"\n'
        f"enqueue_paper = {'true' if args.enqueue_paper else 'false'}\n"
        f"space = {{ gmax1 = [{GMAX1[0]}, {GMAX1[1]}, {GMAX1[2]}], "
        f"gmax2 = [{GMAX2[0]}, {GMAX2[1]}, {GMAX2[2]}] }}\n"
        "[robustness]\n"
        "seeds = { first = 10000, count = 1 }\n"
    )
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--horizon", type=float, help="simulated seconds (default: the hour)")
    parser.add_argument("--seeds", type=int, default=10, help="training seeds (default 10)")
    parser.add_argument(
        "--trials",
        type=int,
        default=25,
        help="sampler's trials, or their cap with --stop converged (default 25)",
    )
    parser.add_argument(
        "--stop",
        choices=("trials", "converged"),
        default="trials",
        help="run every trial, or stop when converged (tuner.search.stopping)",
    )
    parser.add_argument("--holdout", type=int, default=50, help="held-out seeds (default 50)")
    parser.add_argument("--holdout-first", type=int, default=20_000, help="first held-out seed")
    parser.add_argument("--jobs", type=int, default=2, help="processes (default 2)")
    parser.add_argument("--sampler-seed", type=int, default=0)
    parser.add_argument(
        "--replay",
        type=int,
        default=0,
        metavar="N",
        help="also replay the search for sampler seeds 0 .. N-1 on the grid",
    )
    parser.add_argument(
        "--enqueue-paper",
        action="store_true",
        help="also enqueue the paper's (75, 15) as the sampler's first trial (off: a pure test)",
    )
    args = parser.parse_args(argv)
    seeds = list(range(args.seeds))
    holdout = list(range(args.holdout_first, args.holdout_first + args.holdout))
    horizon = f"{args.horizon:g} s" if args.horizon else "one hour"
    print(
        f"{PROFILE}, {CONTROLLER}, {horizon}, {len(seeds)} training seeds, "
        f"{len(holdout)} held-out seeds, {args.jobs} processes, stop = {args.stop} "
        f"({args.trials} trials{' at most' if args.stop == 'converged' else ''})",
        flush=True,
    )

    # The grid: every point on every training seed.
    points = _grid_points()
    runs = [(a, b, s) for a, b in points for s in seeds]
    values, grid_wall = _grid_values(args.jobs, runs, args.horizon)
    grid_mean = {
        p: statistics.fmean(values[i * len(seeds) : (i + 1) * len(seeds)])
        for i, p in enumerate(points)
    }
    grid_choice = min(points, key=lambda p: grid_mean[p])
    print(f"grid: {len(runs)} simulations in {grid_wall:.0f} s", flush=True)

    # The sampler, through the same code path as `tuner tune`.
    with tempfile.TemporaryDirectory(prefix="bench_tuning-") as tmp:
        experiment = load_experiment(_experiment_file(Path(tmp), args), root=tmp)
        study = experiment.studies[0]
        started = time.monotonic()
        (outcome,) = tuning.tune(experiment, jobs=args.jobs)
        tpe_wall = time.monotonic() - started
        optuna_study = tuning.load_study(experiment, study)
        tpe_sims = simulations_used(optuna_study)
        chosen = tuning.best_params(experiment, study)
        delays = dict(zip(runs, values))
        replays = {
            seed: _replay(experiment, delays, seed)
            for seed in sorted({args.sampler_seed, *range(args.replay)})
        }
    tpe_choice = (int(chosen["gmax1"]), int(chosen["gmax2"]))
    ranked = sorted(points, key=lambda p: grid_mean[p])
    rank = ranked.index(tpe_choice) + 1
    real = (outcome.complete, tpe_sims, tpe_choice)
    if replays[args.sampler_seed] != real:
        print(
            f"REPLAY DIFFERS from the run it replays: {replays[args.sampler_seed]} "
            f"against {real} (trials, simulations, choice)",
            flush=True,
        )

    # Held-out seeds, paired: the same seeds for every choice (and the paper's).
    paper = load_profile(PROFILE).paper_optimum[CONTROLLER]
    paper_choice = (int(paper["gmax1"]), int(paper["gmax2"]))
    started = time.monotonic()
    replayed = [choice for _, _, choice in replays.values()]
    choices = list(dict.fromkeys([grid_choice, tpe_choice, paper_choice, *replayed]))
    held = _simulate(args.jobs, [(a, b, s) for a, b in choices for s in holdout], args.horizon)
    per_choice = {c: held[i * len(holdout) : (i + 1) * len(holdout)] for i, c in enumerate(choices)}
    held_wall = time.monotonic() - started
    grid_avg = statistics.fmean(per_choice[grid_choice])

    def paired(choice) -> tuple[float, float]:
        """Mean and 95 % half-width of choice - grid on the held-out seeds."""
        diffs = [c - g for c, g in zip(per_choice[choice], per_choice[grid_choice])]
        sd = statistics.stdev(diffs) if len(diffs) > 1 else 0.0
        half = stats.t.ppf(0.975, len(diffs) - 1) * sd / math.sqrt(len(diffs)) if sd else 0.0
        return statistics.fmean(diffs), half

    mean_diff, half = paired(tpe_choice)
    paper_diff, paper_half = paired(paper_choice)
    share = tpe_sims / len(runs)

    def pct(x: float) -> str:
        return f"{100 * x / grid_avg:+.2f} %"

    def held_avg(choice) -> str:
        return f"{statistics.fmean(per_choice[choice]):.2f}"

    paper_rank = sorted(points, key=lambda p: grid_mean[p]).index(paper_choice) + 1
    rows = [
        ("", "grid search", "TPE + Wilcoxon", "paper's Table 4"),
        (
            "trials",
            f"{len(points)}",
            f"{outcome.complete} ({outcome.pruned} pruned"
            + (", converged" if outcome.converged else "")
            + ")",
            "-",
        ),
        ("simulations", f"{len(runs)}", f"{tpe_sims} ({100 * share:.1f} % of the grid's)", "-"),
        ("wall time (2 processes)", f"{grid_wall:.0f} s", f"{tpe_wall:.0f} s", "-"),
        (
            "chosen gmax1, gmax2",
            f"{grid_choice[0]}, {grid_choice[1]}",
            f"{tpe_choice[0]}, {tpe_choice[1]} (rank {rank} of {len(points)})",
            f"{paper_choice[0]}, {paper_choice[1]} (rank {paper_rank})",
        ),
        (
            "training delay s/veh",
            f"{grid_mean[grid_choice]:.2f}",
            f"{grid_mean[tpe_choice]:.2f}",
            f"{grid_mean[paper_choice]:.2f}",
        ),
        (
            f"held-out delay s/veh ({len(holdout)} seeds)",
            held_avg(grid_choice),
            held_avg(tpe_choice),
            held_avg(paper_choice),
        ),
        (
            "minus grid's, 95 % CI",
            "-",
            f"{mean_diff:+.2f} [{mean_diff - half:+.2f}, {mean_diff + half:+.2f}]",
            f"{paper_diff:+.2f} [{paper_diff - paper_half:+.2f}, {paper_diff + paper_half:+.2f}]",
        ),
    ]
    width = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    print()
    print(f"| {' | '.join(h.ljust(w) for h, w in zip(rows[0], width))} |")
    print(f"|{'|'.join('-' * (w + 2) for w in width)}|")
    for row in rows[1:]:
        print(f"| {' | '.join(c.ljust(w) for c, w in zip(row, width))} |")
    print()
    print(
        f"paired difference TPE - grid: {mean_diff:+.3f} s/veh ({pct(mean_diff)}), "
        f"95 % CI [{mean_diff - half:+.3f}, {mean_diff + half:+.3f}] s/veh "
        f"([{pct(mean_diff - half)}, {pct(mean_diff + half)}])"
    )
    print(
        f"paired difference paper - grid: {paper_diff:+.3f} s/veh ({pct(paper_diff)}), "
        f"95 % CI [{pct(paper_diff - paper_half)}, {pct(paper_diff + paper_half)}]"
    )
    within = mean_diff <= 0.01 * grid_avg
    budget = 0.10 if args.stop == "converged" else 0.25
    tied = tpe_choice == grid_choice or mean_diff - half <= 0 <= mean_diff + half
    print(
        f"target: within 1 % of the grid's held-out delay: {'yes' if within else 'NO'} "
        f"({pct(mean_diff)}; CI upper end {pct(mean_diff + half)}); the grid's optimum or "
        f"tied with it: {'yes' if tied else 'NO'}; <= {100 * budget:.0f} % of its "
        f"simulations: {'yes' if share <= budget else 'NO'} ({100 * share:.1f} %)"
    )
    print(f"held-out evaluation: {len(held)} simulations in {held_wall:.0f} s")
    if args.replay:
        print(
            f"\nreplayed on the grid's delays, sampler seeds 0-{max(replays)} "
            f"(held-out: minus grid's, {len(holdout)} seeds, 95 % CI):"
        )
        shares, tied_count = [], 0
        for seed, (trials, sims, choice) in sorted(replays.items()):
            shares.append(sims / len(runs))
            diff, half = paired(choice)
            tied_count += choice == grid_choice or diff - half <= 0 <= diff + half
            print(
                f"  seed {seed}: {trials} trials, {sims} simulations "
                f"({100 * shares[-1]:.1f} %), {choice[0]}, {choice[1]} (rank "
                f"{ranked.index(choice) + 1}), held-out {pct(diff)} "
                f"[{pct(diff - half)}, {pct(diff + half)}]"
            )
        print(
            f"  median {100 * statistics.median(shares):.1f} % of the grid's simulations "
            f"(range {100 * min(shares):.1f}-{100 * max(shares):.1f} %; within "
            f"{100 * budget:.0f} %: {sum(x <= budget for x in shares)} of {len(shares)}); "
            f"the grid's optimum or tied with it: {tied_count} of {len(replays)}"
        )


if __name__ == "__main__":
    sys.exit(main())
