"""tuner.report.intersection.scenario_1_1: scenario 1-1's means and its section."""

from __future__ import annotations

import pandas as pd

from tuner.report.intersection.scenario_1_1 import scenario_1_1, scenario_1_1_section
from tuner.simulation.measures import Cycle, CycleGreen
from tuner.site.intersection import load_intersection
from tuner.site.profile import load_profile


def test_scenario_1_1_means_per_arrivals_and_controller():
    def row(controller, street, seed, delay, queue, max_outs):
        return {
            "profile": "profile1",
            "scenario": "1-1",
            "arrivals": "random",
            "controller": controller,
            "params_source": "best",
            "seed": seed,
            "street": street,
            "delay_s": delay,
            "queue_m": queue,
            "max_queue_m": 2 * queue,
            "max_outs": max_outs,
            "params": '{"gmax1": 75, "gmax2": 15}',
        }

    results = pd.DataFrame(
        [
            row("typical", "overall", 1, 30.0, 10.0, 9),
            row("typical", "overall", 2, 50.0, 30.0, 11),
            row("typical", "minor", 1, 60.0, 100.0, 6),
            row("typical", "minor", 2, 80.0, 300.0, 8),
            row("typical", "major", 1, 10.0, 5.0, 3),
            row("typical", "major", 2, 20.0, 7.0, 3),
        ]
    )

    def cycle(major_s: float, minor_s: float, length_s: float) -> Cycle:
        greens = (CycleGreen("major", major_s, 75.0, False, 3.0),)
        return Cycle(0.0, length_s, True, (*greens, CycleGreen("minor", minor_s, 15.0, True, 5.0)))

    cycles = {("random", "typical"): [cycle(60.0, 15.0, 81.0), cycle(40.0, 17.0, 63.0)]}
    table = scenario_1_1(results, "best", cycles)
    r = table[("random", "typical")]
    assert r["runs"] == 2 and r["delay_s"] == 40.0 and r["minor_queue_m"] == 200.0
    assert r["minor_max_outs"] == 7.0 and r["major_max_outs"] == 3.0
    assert (r["major_green_s"], r["minor_green_s"], r["cycle_s"]) == (50.0, 16.0, 72.0)
    timing = load_intersection("hcm").timing
    args = (load_profile("profile1"), timing, 0.2, {"gmax1": 75, "gmax2": 15})
    text = scenario_1_1_section(table, 2400.0, *args)
    row = "| random | Typ | 2 | 40.00 (39.94) | 70.00 | 200.0 | 400 | 3.0 (17) | 7.0 (30) |"
    assert row in text
    # 2,400 veh/h x 15 s / 72 s = 500 veh/h at most on the minor street, against
    # profile 1's 400 veh/h peak + 20 %
    assert "held to its 15 s max serves at most about 500 veh/h" in text
    assert "against the 480 veh/h demanded in the peak" in text
    assert "a 96 s cycle" in text  # 75 + 15 + 2 x (2 s yellow + 1 s all-red)
    assert "Poisson arrivals at 1,620 veh/h" in text
    assert "Parameters here: Typ gmax1 75, gmax2 15." in text
    assert scenario_1_1_section({}, None, *args) == ""
