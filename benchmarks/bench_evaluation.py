"""Evaluation speed: tuner's evaluate() against the bare `sumo` binary.

One hour of profile 1 at base demand, random arrivals. The bare binary runs
the same network and demand with SUMO's own actuated program (the paper's
timings, Table 4 max greens) and the same tripinfo output; tuner drives the
signal from Python, senses every step and computes every measure. Prints the
median of 5 runs of each and their ratio (target: at most 1.25).
"""

import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from tuner.evaluation import evaluate
from tuner.network import Demand, build_scenario
from tuner.scenario import load_intersection, load_profile
from tuner.simulation import sumo_args

REPEATS = 5


def main() -> None:
    intersection = load_intersection()
    demand = Demand(load_profile("profile1"))
    files = build_scenario(intersection, demand)
    params = {"gmax1": 75, "gmax2": 15}
    evaluate(intersection, demand, "typical", params, seed=0)  # warm the file cache
    ours, bare = [], []
    for seed in range(REPEATS):
        start = time.perf_counter()
        evaluate(intersection, demand, "typical", params, seed=seed)
        ours.append(time.perf_counter() - start)
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            subprocess.run(sumo_args(files, seed, Path(tmp) / "tripinfo.xml"), check=True)
            bare.append(time.perf_counter() - start)
    ours_s, bare_s = statistics.median(ours), statistics.median(bare)
    print(f"one simulated hour, profile 1, base demand, median of {REPEATS} runs")
    print(f"  tuner evaluate (libsumo, Python controller, all measures): {ours_s:.3f} s")
    print(f"  bare sumo binary (SUMO's actuated program, tripinfo):      {bare_s:.3f} s")
    print(f"  ratio: {ours_s / bare_s:.2f} (target <= 1.25)")


if __name__ == "__main__":
    main()
