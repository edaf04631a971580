"""The cost of TraCI against libsumo on the same SUMO (the wheel's): one evaluation's
wall time through each, interleaved, on the paper's site (typical control, profile 1)
and on RESCO's cologne1 (max pressure, the network's program), seeds 1-3, in a process
of its own per run (TUNER_SUMO_HOME is read as tuner starts); the median ratio per
case. The runs are the same bit for bit (tests/test_simulator.py).

    python benchmarks/bench_simulator.py
"""

import argparse
import os
import statistics
import subprocess
import sys
import time

import sumo

from tuner.simulation.simulator import wheel_version

CASES = {
    "paper site, typical": ("calibrated", "profile1", "typical", {"gmax1": 75, "gmax2": 15}),
    "cologne1, max pressure": (
        "cologne1",
        None,
        "max-pressure",
        {"interval_s": 5, "margin_veh": 1},
    ),
    "cologne1, its program": ("cologne1", None, "fixed", {}),
}
SEEDS = (1, 2, 3)


def child(case: str, seed: int) -> None:
    """One evaluation in this process; prints its wall time (s)."""
    from tuner.simulation.evaluation import evaluate
    from tuner.simulation.sites import load_site
    from tuner.site.demand import Demand
    from tuner.site.profile import load_profile

    site_name, profile, controller, params = CASES[case]
    site = load_site(site_name)
    demand = None if profile is None else Demand(load_profile(profile))
    evaluate(site, demand, controller, params, seed=0)  # files built, imports done
    start = time.perf_counter()
    evaluate(site, demand, controller, params, seed)
    print(time.perf_counter() - start)


def timed(case: str, seed: int, traci: bool) -> float:
    env = {k: v for k, v in os.environ.items() if k != "TUNER_SUMO_HOME"}
    if traci:
        env["TUNER_SUMO_HOME"] = sumo.SUMO_HOME
    out = subprocess.run(
        [sys.executable, __file__, "--child", case, str(seed)],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    ).stdout
    return float(out.split()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--child", nargs=2, metavar=("CASE", "SEED"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.child[0], int(args.child[1]))
        return
    print(f"SUMO {wheel_version()}: one evaluation through TraCI against libsumo")
    for case in CASES:
        ratios, libsumo_s, traci_s = [], [], []
        for seed in SEEDS:
            lib, tra = timed(case, seed, traci=False), timed(case, seed, traci=True)
            libsumo_s.append(lib)
            traci_s.append(tra)
            ratios.append(tra / lib)
        print(
            f"  {case}: libsumo {statistics.median(libsumo_s):.2f} s, TraCI "
            f"{statistics.median(traci_s):.2f} s, median ratio {statistics.median(ratios):.2f}"
        )


if __name__ == "__main__":
    main()
