"""Robustness-stage scale: wall time of --jobs 1 against --jobs 2 on a subset,
and the full paper.toml stage extrapolated from it.

The subset is profile 1, every scenario, both arrival types, 2 seeds, the
paper's parameters: 40 one-hour runs. Each setting runs twice, alternated;
medians are quoted. The extrapolation scales the subset's time per run by the
number of runs in studies/paper.toml (with --params paper; `best` adds the
paper's parameters at base demand) and the profiles' relative cost is ignored.
"""

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tuner.experiment.file import load_experiment
from tuner.stages.robustness_plan import plan

ROOT = Path(__file__).resolve().parents[1]
SUBSET = """name = "bench"
training_seeds = { count = 10 }
[defaults]
trials = 1
pruner = "none"
space.typical = { gmax1 = [20, 120, 1], gmax2 = [5, 60, 1] }
space.ql = { beta = [0.5, 8.0], lb1 = [10, 120, 1], lb2 = [5, 60, 1] }
[[study]]
profile = "profile1"
controller = "typical"
[[study]]
profile = "profile1"
controller = "ql"
[robustness]
seeds = { first = 10000, count = 2 }
arrivals = ["random", "platoon"]
"""


def stage_wall_s(jobs: int) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "studies").mkdir()
        (Path(tmp) / "studies" / "bench.toml").write_text(SUBSET)
        start = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "tuner.cli",
                "robustness",
                "studies/bench.toml",
                "--params",
                "paper",
                "--jobs",
                str(jobs),
            ],
            cwd=tmp,
            check=True,
            capture_output=True,
        )
        return time.perf_counter() - start


def main() -> None:
    walls: dict[int, list[float]] = {1: [], 2: []}
    for order in ((1, 2), (2, 1)):
        for jobs in order:
            walls[jobs].append(stage_wall_s(jobs))
    one, two = statistics.median(walls[1]), statistics.median(walls[2])
    n_subset = 5 * 2 * 2 * 2
    paper = load_experiment(ROOT / "studies" / "paper.toml")
    n_paper = len(plan(paper, "paper"))
    print(
        f"robustness subset: {n_subset} one-hour runs (profile 1, 5 demand levels, "
        "2 arrival types, 2 controllers, 2 seeds), median of 2"
    )
    print(
        f"  --jobs 1: {one:.1f} s   --jobs 2: {two:.1f} s   speed-up {one / two:.2f}, "
        f"parallel efficiency {one / two / 2:.2f}"
    )
    print(
        f"  paper.toml (--params paper): {n_paper} runs, about "
        f"{n_paper * two / n_subset / 60:.0f} min with --jobs 2"
    )


if __name__ == "__main__":
    main()
