"""tuner's cost on sites of several lights: RESCO's multi-signal maps
(scenarios/intersections/, from scenarios/networks/).

1. ingolstadt21 under every light's own program: `evaluate(site, None, "fixed", {},
   seed)` (tuner's loop recording every light's greens and every incoming lane's
   queue, each run in a fresh process) against bare `sumo` on the same files
   (`loop.sumo_args`), interleaved, seeds 1-5, in `--runs` separate runs; the target is
   a median ratio of at most 1.15 in every run.
2. The cost per simulated hour as the number of lights tuner's controller drives
   grows: typical actuated control with each light's program greens as its max greens
   (`gmax_scale = 1`) on ingolstadt1 (1 light), ingolstadt7 (7), cologne8 (8) and
   ingolstadt21 (21), each against bare `sumo` on its files, seeds 1-3 interleaved.

    python benchmarks/bench_network.py [--runs 3]
"""

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from tuner.controllers import registry
from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import sumo_args
from tuner.simulation.network import build_scenario, sumo_version
from tuner.simulation.sites import load_site

PROGRAM_SITE = "ingolstadt21"
PROGRAM_SEEDS = tuple(range(1, 6))
SCALING_SITES = ("ingolstadt1", "ingolstadt7", "cologne8", "ingolstadt21")
SCALING_SEEDS = (1, 2, 3)
TARGET_RATIO = 1.15


def bare_sumo_s(site_name: str, seed: int) -> float:
    """Wall time of bare `sumo` on tuner's files of the site (s)."""
    files = build_scenario(load_site(site_name), None)
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run(sumo_args(files, seed, Path(tmp) / "tripinfo.xml"), check=True)
        return time.perf_counter() - start


def tuner_s(site_name: str, controller: str, params: dict[str, float], seed: int) -> float:
    """Wall time of one evaluation (s)."""
    site = load_site(site_name)
    start = time.perf_counter()
    evaluate(site, None, controller, params, seed)
    return time.perf_counter() - start


def program_runs(runs: int) -> bool:
    """Part 1; whether every run met the target."""
    met = []
    for run in range(1, runs + 1):
        ratios = []
        for seed in PROGRAM_SEEDS:
            bare = bare_sumo_s(PROGRAM_SITE, seed)
            ours = tuner_s(PROGRAM_SITE, registry.NETWORK_PROGRAM, {}, seed)
            ratios.append(ours / bare)
            print(f"  run {run} seed {seed}: tuner {ours:.2f} s, bare sumo {bare:.2f} s")
        median = statistics.median(ratios)
        met.append(median <= TARGET_RATIO)
        print(
            f"{PROGRAM_SITE}, every light's program, run {run}: median ratio {median:.3f} "
            f"(target <= {TARGET_RATIO})"
        )
    return all(met)


def scaling() -> None:
    """Part 2."""
    print("typical actuated control on every light (gmax_scale = 1), per simulated hour:")
    for name in SCALING_SITES:
        site = load_site(name)
        params = (
            {"gmax_scale": 1.0}
            if len(site.lights) > 1
            else dict(zip((f"gmax{k}" for k in range(1, 9)), site.lights[0].program_green_s))
        )
        hours = site.duration_s / 3600.0
        ours, bare = [], []
        for seed in SCALING_SEEDS:
            bare.append(bare_sumo_s(name, seed) / hours)
            ours.append(tuner_s(name, "typical", params, seed) / hours)
        ours_s, bare_s = statistics.median(ours), statistics.median(bare)
        print(
            f"  {name}: {len(site.lights)} lights, tuner {ours_s:.2f} s, bare sumo "
            f"{bare_s:.2f} s, ratio {ours_s / bare_s:.2f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="separate runs of part 1")
    args = parser.parse_args()
    print(f"SUMO {sumo_version()}")
    for name in {PROGRAM_SITE, *SCALING_SITES}:  # warm the file cache and imports
        evaluate(load_site(name), None, registry.NETWORK_PROGRAM, {}, seed=0)
    met = program_runs(args.runs)
    scaling()
    print(f"target met in every run: {'yes' if met else 'NO'}")


if __name__ == "__main__":
    main()
