"""RESCO's yardstick: tuner's tuned controllers on RESCO's cologne1 and ingolstadt1
against each network's own program, on held-out seeds, beside RESCO's recorded
figures as ratios to that program.

Reads the studies `tuner tune studies/cologne1.toml` and `studies/ingolstadt1.toml`
wrote under ROOT (the current directory), takes each study's best trial (its mean
delay over the training seeds) and scores it, and the network's program, on held-out
seeds 10000 to 10000 + N - 1, paired by seed: the mean delay, its ratio to the
program's, and the paired difference with its 95 % t-interval. RESCO's figures are
from SUMO 1.9, whose program delays are about 25 % higher than 1.28's for the same
program (../shared/notes/measured-facts.md), so only ratios carry over, loosely.

    python benchmarks/resco_yardstick.py [N]    (default N = 20; make resco)
"""

import sys

import numpy as np
from scipy import stats

from tuner.experiment import load_experiment
from tuner.search.trials import best_trial
from tuner.simulation.evaluation import evaluate
from tuner.stages import tuning

# RESCO's recorded delays (s), SUMO 1.9 (the table; Your-Cheese/RESCO's re-run
# for the best deep-RL figure): the network's program, and the others as ratios to it.
RESCO = {
    "cologne1": {"fixed": 56.6, "greedy": 27.8, "max pressure (median)": 31.1,
                 "best deep RL (IDQN, re-run)": 25.3},
    "ingolstadt1": {"fixed": 39.4, "greedy": 28.3, "max pressure": 23.6,
                    "best deep RL (IPPO)": 20.9},
}  # fmt: skip


def delays_s(site, controller: str, params: dict, seeds) -> np.ndarray:
    return np.array([evaluate(site, None, controller, params, s).overall.delay_s for s in seeds])


def main(n_seeds: int) -> None:
    seeds = range(10_000, 10_000 + n_seeds)
    for name, resco in RESCO.items():
        experiment = load_experiment(f"studies/{name}.toml")
        site = experiment.intersection
        fixed = delays_s(site, "fixed", {}, seeds)
        print(f"\n{name}: held-out seeds {seeds[0]}-{seeds[-1]}; the network's program "
              f"{fixed.mean():.2f} s/veh (RESCO, SUMO 1.9: {resco['fixed']} s)")  # fmt: skip
        print(f"  {'controller':14} {'trials':>6} {'train':>7} {'held-out':>9} {'ratio':>6}  "
              "paired difference [95 % CI]  best parameters")  # fmt: skip
        for study in experiment.studies:
            optuna_study = tuning.load_study(experiment, study.name)
            best = best_trial(optuna_study)
            tuned = delays_s(site, study.controller, best.params, seeds)
            diff = tuned - fixed
            half = stats.t.ppf(0.975, n_seeds - 1) * diff.std(ddof=1) / np.sqrt(n_seeds)
            params = ", ".join(f"{k}={v:g}" for k, v in best.params.items())
            print(f"  {study.controller:14} {len(optuna_study.trials):6d} {best.value:7.2f} "
                  f"{tuned.mean():9.2f} {tuned.mean() / fixed.mean():6.3f}  "
                  f"{diff.mean():+6.2f} [{diff.mean() - half:+.2f}, {diff.mean() + half:+.2f}]"
                  f"  {params}")  # fmt: skip
        print("  RESCO's, as ratios to its program: " + ", ".join(
            f"{label} {value / resco['fixed']:.3f}" for label, value in resco.items()
            if label != "fixed"))  # fmt: skip


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
