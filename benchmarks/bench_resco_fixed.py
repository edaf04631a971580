"""RESCO's fixed-time reference on this SUMO: bare `sumo` on RESCO's cologne1 and
ingolstadt1 (scenarios/networks/) under each network's own program.

SUMO runs as RESCO runs it (`resco_benchmark/multi_signal.py`: `--time-to-teleport -1`,
`--tripinfo-output.write-unfinished`, no step log, no warnings; the net and route file
over RESCO's begin and end times), with `--seed` 1-3 in place of RESCO's `--random` so a
run can be repeated. The delay is RESCO's (`utils/readXML.py`): the mean over every
tripinfo record, unfinished vehicles included, of timeLoss + departDelay. Its term for
vehicles never inserted counts only `<vehicle>` elements; both route files hold
`<trip>`s, so it adds nothing here, and a trip still waiting for insertion at the end
is left out (one on ingolstadt1 on SUMO 1.28: 1,715 of 1,716 records; tuner's
delay, with `write-undeparted`, counts it). Prints each run and the median of three in delay
and wall time; RESCO recorded 56.6 s (cologne1) and 39.4 s (ingolstadt1) on SUMO 1.9.

    python benchmarks/bench_resco_fixed.py
"""

import statistics
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from tuner.simulation.network import sumo_binary, sumo_version
from tuner.simulation.sumo_net import read_signal
from tuner.site.intersection import SCENARIOS_DIR

# name: (traffic light, begin s, end s), from RESCO's config/map_config.py
SITES = {
    "cologne1": ("GS_cluster_357187_359543", 25200, 28800),
    "ingolstadt1": ("gneJ207", 57600, 61200),
}
SEEDS = (1, 2, 3)


def resco_delay_s(tripinfo: Path) -> tuple[float, int]:
    """RESCO's mean delay (s) over the tripinfo records, and how many there are."""
    trips = ET.parse(tripinfo).getroot().findall("tripinfo")
    total_s = sum(float(t.get("timeLoss")) + float(t.get("departDelay")) for t in trips)
    return total_s / len(trips), len(trips)


def main() -> None:
    print(f"bare sumo ({sumo_version()}), each network's own program, RESCO's options")
    for name, (tls_id, begin_s, end_s) in SITES.items():
        folder = SCENARIOS_DIR / "networks" / name
        program = read_signal(folder / f"{name}.net.xml", tls_id).program
        cycle = "/".join(f"{p.duration_s:g}" for p in program)
        delays_s, walls_s = [], []
        for seed in SEEDS:
            with tempfile.TemporaryDirectory() as tmp:
                tripinfo = Path(tmp) / "tripinfo.xml"
                args = [
                    sumo_binary("sumo"),
                    "--net-file", str(folder / f"{name}.net.xml"),
                    "--route-files", str(folder / f"{name}.rou.xml"),
                    "--begin", str(begin_s), "--end", str(end_s), "--seed", str(seed),
                    "--time-to-teleport", "-1",
                    "--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished",
                    "--no-step-log", "true", "--no-warnings", "true",
                ]  # fmt: skip
                start = time.perf_counter()
                subprocess.run(args, check=True, timeout=600)
                walls_s.append(time.perf_counter() - start)
                delay_s, vehicles = resco_delay_s(tripinfo)
                delays_s.append(delay_s)
            print(f"  {name} seed {seed}: delay {delay_s:.2f} s over {vehicles} vehicles, "
                  f"wall {walls_s[-1]:.2f} s")  # fmt: skip
        print(f"{name} (program {cycle} s): median delay {statistics.median(delays_s):.2f} s, "
              f"median wall {statistics.median(walls_s):.2f} s")  # fmt: skip


if __name__ == "__main__":
    main()
