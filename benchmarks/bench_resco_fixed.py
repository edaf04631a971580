"""RESCO's fixed-time reference on this SUMO, and tuner's cost on it: RESCO's cologne1
and ingolstadt1 (scenarios/intersections/, from scenarios/networks/) under each
network's own program.

Eleven runs per site, seeds 1-11, interleaved:
- bare `sumo` as RESCO runs it (`resco_benchmark/multi_signal.py`: the net and route
  file over RESCO's begin and end, `--time-to-teleport -1`,
  `--tripinfo-output.write-unfinished`, no step log, no warnings), with `--seed` in
  place of RESCO's `--random` so a run can be repeated; RESCO's delay
  (`utils/readXML.py`): the mean over every tripinfo record, unfinished vehicles
  included, of timeLoss + departDelay. Its term for vehicles never inserted counts only
  `<vehicle>` elements; both route files hold `<trip>`s, so it adds nothing, and a
  trip still waiting for insertion at the end is left out (one on ingolstadt1 on SUMO
  1.28: 1,715 of 1,716 records; tuner's delay, with `write-undeparted`, counts it);
- bare `sumo` on tuner's scenario files for the site (`loop.sumo_args`, the same
  options and tripinfo output tuner's runs use);
- `evaluate(site, None, "fixed", {}, seed)`: tuner's run of the same program, every
  measure computed, each in a fresh process forked from a clean server
  (`tuner.simulation.fresh_process`: in one process a run after others could differ
  from a fresh one); on this machine it gives bare sumo's delay exactly (on the CI
  machine bare sumo's seed 6 differed: README, "Your own junction").
Prints each site's medians and tuner's wall-time ratio to the second (target: at
most 1.25); RESCO recorded 56.6 s (cologne1) and 39.4 s (ingolstadt1) on SUMO 1.9.

    python benchmarks/bench_resco_fixed.py
"""

import statistics
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from tuner.simulation.evaluation import evaluate
from tuner.simulation.loop import sumo_args
from tuner.simulation.network import build_scenario, sumo_binary, sumo_version
from tuner.simulation.sites import load_site

SITES = ("cologne1", "ingolstadt1")
SEEDS = tuple(range(1, 12))  # 11 interleaved runs of each, as bench_evaluation


def resco_delay_s(tripinfo: Path) -> tuple[float, int]:
    """RESCO's mean delay (s) over the tripinfo records, and how many there are."""
    trips = ET.parse(tripinfo).getroot().findall("tripinfo")
    total_s = sum(float(t.get("timeLoss")) + float(t.get("departDelay")) for t in trips)
    return total_s / len(trips), len(trips)


def resco_args(site, seed: int, tripinfo: Path) -> list[str]:
    return [
        sumo_binary("sumo"),
        "--net-file",
        str(site.net_file),
        "--route-files",
        ",".join(str(p) for p in site.route_files),
        "--begin",
        f"{site.begin_s:g}",
        "--end",
        f"{site.end_s:g}",
        "--seed",
        str(seed),
        "--time-to-teleport",
        "-1",
        "--tripinfo-output",
        str(tripinfo),
        "--tripinfo-output.write-unfinished",
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
    ]


def _timed_sumo(args: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(args, check=True, timeout=600)
    return time.perf_counter() - start


def main() -> None:
    seeds = f"seeds {SEEDS[0]}-{SEEDS[-1]}"
    print(f"{sumo_version()}; each network's own program; {seeds}, interleaved")
    for name in SITES:
        site = load_site(name)
        files = build_scenario(site, None)
        evaluate(site, None, "fixed", {}, seed=0)  # warm the file cache and imports
        resco, bare, ours = [], [], []
        for seed in SEEDS:
            with tempfile.TemporaryDirectory() as tmp:
                tripinfo = Path(tmp) / "tripinfo.xml"
                wall_s = _timed_sumo(resco_args(site, seed, tripinfo))
                resco.append((resco_delay_s(tripinfo)[0], wall_s))
                wall_s = _timed_sumo(sumo_args(files, seed, Path(tmp) / "tuner-tripinfo.xml"))
                bare.append(wall_s)
            start = time.perf_counter()
            result = evaluate(site, None, "fixed", {}, seed=seed)
            ours.append((result.overall.delay_s, time.perf_counter() - start))
            print(
                f"  {name} seed {seed}: RESCO's way {resco[-1][0]:.2f} s delay "
                f"({resco[-1][1]:.2f} s wall); tuner {ours[-1][0]:.2f} s delay "
                f"({ours[-1][1]:.2f} s wall, bare sumo on its files {bare[-1]:.2f} s)"
            )
        ours_s, bare_s = statistics.median(w for _, w in ours), statistics.median(bare)
        print(
            f"{name}: delay, median of {len(SEEDS)}: RESCO's way "
            f"{statistics.median(d for d, _ in resco):.2f} s, tuner "
            f"{statistics.median(d for d, _ in ours):.2f} s; wall: tuner {ours_s:.2f} s, "
            f"bare sumo {bare_s:.2f} s, ratio {ours_s / bare_s:.2f}"
        )


if __name__ == "__main__":
    main()
