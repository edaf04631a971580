"""Evaluation speed: tuner's evaluate() against the bare `sumo` binary.

One hour of profile 1 at base demand, random arrivals. The bare binary runs
the same network and demand with SUMO's own actuated program (the paper's
timings, Table 4 max greens) and the same tripinfo output; tuner drives the
signal from Python, senses every step and computes every measure. Prints the
median of 11 interleaved runs of each and their ratio, in wall time and in
CPU time (steadier when other programs share the cores); target: at most 1.10.

    python benchmarks/bench_evaluation.py [--intersection NAME_OR_PATH]

The intersection defaults to the package's own (`load_intersection()`).
"""

import argparse
import resource
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import sumo_args
from tuner.simulation.network import build_scenario
from tuner.site.demand import Demand
from tuner.site.intersection import INTERSECTION_FILE, load_intersection
from tuner.site.profile import load_profile

REPEATS = 11


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--intersection", help="intersection name or .toml file")
    args = parser.parse_args()
    intersection = load_intersection(args.intersection or INTERSECTION_FILE)
    demand = Demand(load_profile("profile1"))
    files = build_scenario(intersection, demand)
    params = {"gmax1": 75, "gmax2": 15}
    evaluate(intersection, demand, "typical", params, seed=0)  # warm the file cache
    ours, bare, ours_cpu, bare_cpu = [], [], [], []
    for seed in range(REPEATS):
        start, cpu = time.perf_counter(), time.process_time()
        evaluate(intersection, demand, "typical", params, seed=seed)
        ours.append(time.perf_counter() - start)
        ours_cpu.append(time.process_time() - cpu)
        with tempfile.TemporaryDirectory() as tmp:
            start, children = time.perf_counter(), _children_cpu_s()
            subprocess.run(sumo_args(files, seed, Path(tmp) / "tripinfo.xml"), check=True)
            bare.append(time.perf_counter() - start)
            bare_cpu.append(_children_cpu_s() - children)
    step_s = intersection.simulation.step_length_s
    print(
        f"one simulated hour at step {step_s:g} s, profile 1, base demand, "
        f"median of {REPEATS} interleaved runs"
    )
    for label, a, b in (("wall", ours, bare), ("CPU", ours_cpu, bare_cpu)):
        ours_s, bare_s = statistics.median(a), statistics.median(b)
        print(
            f"  {label:4} tuner evaluate {ours_s:.3f} s, bare sumo {bare_s:.3f} s, "
            f"ratio {ours_s / bare_s:.2f} (target <= 1.10)"
        )


def _children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


if __name__ == "__main__":
    main()
