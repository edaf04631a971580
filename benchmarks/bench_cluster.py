"""Many machines, measured on one: `make bench-cluster`.

1. The robustness stage on a Dask LocalCluster (2 worker processes of one thread,
   started once, as a standing cluster) against the local pool (`--jobs 2`):
   the subset of bench_robustness.py, 40 one-hour runs, through `tuner robustness`.
2. Tuning throughput: 2 `tuner tune --jobs 1` processes on one PostgreSQL study
   (as on 2 machines) against one `tuner tune --jobs 2` on SQLite: profile 1,
   typical control, 16 trials of 4 training seeds x 30 minutes, no pruning.
   `--site NAME` (say ingolstadt21) measures this part only, on that SUMO-network
   site: typical control on every light, one parameter set for the network, 6
   trials of 1 training seed (its whole period), no pruning.

Each pair runs interleaved, alternating which goes first, `--repeats` times
(3); medians are quoted, and the load average around them, since others' work
on the machine slows both sides alike. The PostgreSQL server is the tests'
throw-away one (tests/pg_server.py).
"""

from __future__ import annotations

import argparse
import logging
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_robustness import SUBSET

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
import pg_server  # noqa: E402

TUNER = [sys.executable, "-m", "tuner.cli"]
TRIALS = 16
TUNING = f"""name = "bench"
intersection = "calibrated"
horizon_s = 1800.0
training_seeds = {{ count = 4 }}
[[study]]
profile = "profile1"
controller = "typical"
trials = {TRIALS}
pruner = "none"
space = {{ gmax1 = [20, 120, 1], gmax2 = [5, 60, 1] }}
[robustness]
seeds = {{ first = 10000, count = 1 }}
"""
SITE_TRIALS = 6
SITE_TUNING = """name = "bench"
intersection = "{site}"
training_seeds = {{ count = 1 }}
[[study]]
controller = "typical"
share = "network"
trials = {trials}
pruner = "none"
[robustness]
seeds = {{ first = 10000, count = 1 }}
"""


def _timed(commands: list[list[str]], cwd: Path) -> float:
    """Wall seconds until every command, started at once, has finished."""
    start = time.perf_counter()
    processes = [
        subprocess.Popen(c, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        for c in commands
    ]
    for p in processes:
        _, err = p.communicate()
        if p.returncode:
            raise SystemExit(f"{' '.join(p.args)} failed:\n{err[-2000:]}")
    return time.perf_counter() - start


def _experiment(text: str) -> tuple[tempfile.TemporaryDirectory, Path]:
    tmp = tempfile.TemporaryDirectory(prefix="bench_cluster-")
    (Path(tmp.name) / "studies").mkdir()
    (Path(tmp.name) / "studies" / "bench.toml").write_text(text)
    return tmp, Path(tmp.name)


def robustness_s(extra: list[str]) -> float:
    tmp, root = _experiment(SUBSET)
    with tmp:
        return _timed(
            [[*TUNER, "robustness", "studies/bench.toml", "--params", "paper", *extra]], root
        )


def tuning_s(server, storage: str, text: str = TUNING) -> float:
    tmp, root = _experiment(text)
    with tmp:
        command = [*TUNER, "tune", "studies/bench.toml"]
        if storage == "sqlite":
            return _timed([[*command, "--jobs", "2"]], root)
        url = pg_server.create_database(server, f"bench_{time.monotonic_ns()}")
        return _timed([[*command, "--storage", url]] * 2, root)


def _load_line(load: tuple[float, ...], repeats: int) -> str:
    """The load average before and after a benchmark, and what its medians are of."""
    return (
        f"load average (1, 5, 15 min) before {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}, "
        f"after {load[3]:.1f} {load[4]:.1f} {load[5]:.1f}; {os.cpu_count()} cores; "
        f"medians of {repeats}"
    )


def interleaved(repeats: int, measures: dict) -> dict[str, list[float]]:
    walls = {name: [] for name in measures}
    names = list(measures)
    for i in range(repeats):
        for name in names if i % 2 == 0 else names[::-1]:
            walls[name].append(measures[name]())
            print(f"  {name}: {walls[name][-1]:.1f} s", file=sys.stderr, flush=True)
    return walls


def main(argv: list[str] | None = None) -> int:
    from distributed import LocalCluster

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="runs of each setting (3)")
    parser.add_argument("--site", help="tuning throughput only, on this SUMO-network site")
    args = parser.parse_args(argv)
    if args.site:
        return site_tuning(args.site, args.repeats)
    load_before = os.getloadavg()
    with (
        pg_server.running() as server,
        LocalCluster(
            n_workers=2,
            processes=True,
            threads_per_worker=1,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
        ) as cluster,
    ):
        address = cluster.scheduler_address
        robustness_s(["--seeds", "1", "--cluster", address])  # warm: scenario files, imports
        stage = interleaved(
            args.repeats,
            {
                "local pool (--jobs 2)": lambda: robustness_s(["--jobs", "2"]),
                "Dask LocalCluster (2 x 1 thread)": lambda: robustness_s(["--cluster", address]),
            },
        )
        tuning = interleaved(
            args.repeats,
            {
                "SQLite, 1 process x 2 workers": lambda: tuning_s(server, "sqlite"),
                "PostgreSQL, 2 processes x 1 worker": lambda: tuning_s(server, "postgresql"),
            },
        )
    load = (*load_before, *os.getloadavg())
    print(_load_line(load, args.repeats))
    (pool, dask), (sqlite, postgres) = (
        [statistics.median(v) for v in w.values()] for w in (stage, tuning)
    )
    print(
        f"robustness, 40 one-hour runs: local pool {pool:.1f} s, Dask {dask:.1f} s: "
        f"Dask's efficiency against the pool {pool / dask:.2f} "
        f"({2 * pool / 40:.2f} core-s a run on the pool)"
    )
    print(
        f"tuning, {TRIALS} trials: SQLite {sqlite:.1f} s "
        f"({60 * TRIALS / sqlite:.1f} trials/min), PostgreSQL {postgres:.1f} s "
        f"({60 * TRIALS / postgres:.1f} trials/min): "
        f"ratio {sqlite / postgres:.2f}"
    )
    return 0


def site_tuning(site: str, repeats: int) -> int:
    """Part 2 on a SUMO-network site (the module docstring)."""
    text = SITE_TUNING.format(site=site, trials=SITE_TRIALS)
    load_before = os.getloadavg()
    with pg_server.running() as server:
        tuning_s(server, "sqlite", text.replace(f"trials = {SITE_TRIALS}", "trials = 1"))  # warm
        walls = interleaved(
            repeats,
            {
                "SQLite, 1 process x 2 workers": lambda: tuning_s(server, "sqlite", text),
                "PostgreSQL, 2 processes x 1 worker": lambda: tuning_s(server, "postgresql", text),
            },
        )
    load = (*load_before, *os.getloadavg())
    sqlite, postgres = (statistics.median(v) for v in walls.values())
    print(_load_line(load, repeats))
    print(
        f"tuning on {site}, {SITE_TRIALS} trials of one seed: SQLite {sqlite:.1f} s "
        f"({60 * SITE_TRIALS / sqlite:.2f} trials/min), PostgreSQL {postgres:.1f} s "
        f"({60 * SITE_TRIALS / postgres:.2f} trials/min): PostgreSQL's efficiency "
        f"against one process {sqlite / postgres:.2f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
