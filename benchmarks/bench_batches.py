"""What reproducible searches cost: `make bench-batches`.

`tuner tune --jobs 2` of one study (profile 1, typical control, 16 trials of 6
training seeds x 30 minutes, Wilcoxon pruning, so trials differ in length as
they do in a real study) in batches of 4 (`parallel = "batches"`, the default:
the same trials whatever the workers) against asynchronous workers
(`parallel = "async"`). A batch waits for its last trial before the next is
sampled; the ratio of trials per minute is the parallel efficiency of the
deterministic mode. Interleaved, alternating which goes first, `--repeats`
times (3); medians quoted, with the load average around them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys

from bench_cluster import TUNER, _experiment, _timed, interleaved

TRIALS = 16
EXPERIMENT = """name = "bench"
intersection = "calibrated"
horizon_s = 1800.0
training_seeds = {{ count = 6 }}
[[study]]
profile = "profile1"
controller = "typical"
trials = {trials}
pruner = "wilcoxon"
{mode}
space = {{ gmax1 = [20, 120, 1], gmax2 = [5, 60, 1] }}
[robustness]
seeds = {{ first = 10000, count = 1 }}
"""
MODES = {"batches of 4": 'parallel = "batches"\nbatch_size = 4', "async": 'parallel = "async"'}


def tuning_s(mode: str, trials: int = TRIALS) -> float:
    tmp, root = _experiment(EXPERIMENT.format(trials=trials, mode=MODES[mode]))
    with tmp:
        return _timed([[*TUNER, "tune", "studies/bench.toml", "--jobs", "2"]], root)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="runs of each mode (3)")
    args = parser.parse_args(argv)
    load_before = os.getloadavg()
    tuning_s("async", trials=2)  # warm: scenario files, imports
    walls = interleaved(args.repeats, {mode: (lambda m=mode: tuning_s(m)) for mode in MODES})
    load = (*load_before, *os.getloadavg())
    batches, free = (statistics.median(walls[mode]) for mode in MODES)
    print(
        f"load average (1, 5, 15 min) before {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}, "
        f"after {load[3]:.1f} {load[4]:.1f} {load[5]:.1f}; {os.cpu_count()} cores; "
        f"medians of {args.repeats}"
    )
    print(
        f"tuning, {TRIALS} trials on 2 workers: batches of 4 {batches:.1f} s "
        f"({60 * TRIALS / batches:.1f} trials/min), async {free:.1f} s "
        f"({60 * TRIALS / free:.1f} trials/min): efficiency of batches {free / batches:.2f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
