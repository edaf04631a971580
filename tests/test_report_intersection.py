"""tuner.report.intersection: the simulator, calibration and scenario 1-1 sections."""

from __future__ import annotations

import csv
import dataclasses

import pandas as pd

from tuner.report import intersection as ri
from tuner.report.inputs import load_area_scores, load_scores
from tuner.simulation.measures import Cycle, CycleGreen
from tuner.site.intersection import EvaluationSettings, load_intersection
from tuner.site.profile import load_profile

COLUMNS = [
    "role",
    "label",
    "profile",
    "arrivals",
    "controller",
    "street",
    "measure",
    "period",
    "weight",
    "observed",
    "simulated",
    "ci_low",
    "ci_high",
    "seeds",
    "error_pct",
]


def _score(
    role, label, measure, observed, simulated, arrivals="random", controller="typical", weight=1
):
    return {
        "role": role,
        "label": label,
        "profile": "profile1",
        "arrivals": arrivals,
        "controller": controller,
        "street": "overall",
        "measure": measure,
        "period": "",
        "weight": weight,
        "observed": observed,
        "simulated": simulated,
        "ci_low": simulated - 1,
        "ci_high": simulated + 1,
        "seeds": 10,
        "error_pct": 100 * (simulated / observed - 1),
    }


def write_scores(path, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def write_calibrated(tmp_path, rows):
    write_scores(tmp_path / "cal.scores.csv", rows)
    provenance = {
        "source": "paper.toml",
        "base": "hcm",
        "trials": 5,
        "pruned": 2,
        "simulations": 40,
        "training_seeds": [0, 1, 2],
        "objective_value": 0.1,
        "objective": "weighted mean absolute relative error over the targets",
        "saturation_flow_veh_h": 2500.0,
        "scores": "cal.scores.csv",
        "sumo": "SUMO 1.28.0",
    }
    return dataclasses.replace(load_intersection("hcm"), calibration=provenance)


def section(intersection, tmp_path, paper=True):
    scores = load_scores(tmp_path / "cal.toml", intersection.calibration)
    return ri.calibration(intersection, tmp_path / "cal.toml", scores, paper)


def test_calibration_section_reports_delay_errors_and_validation(tmp_path):
    rows = [
        _score("calibration", "1-1", "delay_s", 40.0, 20.0),  # -50 %
        _score("calibration", "1-2", "delay_s", 10.0, 11.0),  # +10 %
        _score("calibration", "1-3", "delay_s", 10.0, 9.7),  # -3 %
        _score("calibration", "1-3", "stops", 1.0, 0.5, weight=0),
        _score("validation", "1-1", "delay_s", 20.0, 25.0, controller="ql"),  # +25 %
    ]
    intersection = write_calibrated(tmp_path, rows)
    text = section(intersection, tmp_path)
    # median of |-50|, |+10|, |-3| is 10; the largest except 1-1 is also 10
    assert "median |error| **10.0 %** over the 3 targets" in text
    assert "largest 50.0 % (1-1), largest except 1-1 10.0 %" in text
    assert "| 1-3 | stops/veh | overall | 0 | 1.00 | 0.50 | [-0.50, 1.50] | -50.0 % |" in text
    assert "| QL-B, random arrivals | delay (s/veh) | 1 | 25.0 % | 25.0 % |" in text
    assert "**2,500 veh/h**" in text
    assert "minimising the weighted mean absolute relative error over the targets" in text
    assert "Table 6's platoon delays of 30-37 s" in text
    # The engineer's report folds the targets away and says nothing of the paper's tables.
    own = section(intersection, tmp_path, paper=False)
    assert "median |error| **10.0 %**" in own and "<details>" in own
    assert "| QL-B, random arrivals | delay (s/veh) | 1 | 25.0 % | 25.0 % |" in own
    assert "Table" not in own


def test_calibration_section_shows_table_6_in_both_evaluation_areas(tmp_path):
    def platoon(label, controller, observed, subject, route, measure="delay_s"):
        args = ("validation", label, measure, observed)
        return (
            _score(*args, subject, "platoon", controller),
            _score(*args, route, "platoon", controller),
        )

    pairs = [
        platoon("1-2", "typical", 30.0, 15.0, 27.0),  # -50 % / -10 %
        platoon("2-1", "typical", 40.0, 16.0, 30.0),  # -60 % / -25 %
        platoon("1-4", "typical", 13.0, 11.7, 18.2),  # -10 % / +40 %
        platoon("1-2", "typical", 4.0, 0.4, 0.9, "stops"),
        platoon("1-2", "ql", 30.0, 15.0, 24.0),
    ]  # -50 % / -20 %
    intersection = write_calibrated(tmp_path, [p[0] for p in pairs])
    alone = section(intersection, tmp_path)
    assert "`tuner calibrate --score-area AREA` scores them in another" in alone
    assert "in each evaluation area" not in alone
    write_scores(tmp_path / "cal.route.scores.csv", [p[1] for p in pairs])
    scores = load_scores(tmp_path / "cal.toml", intersection.calibration)
    area_scores = load_area_scores(tmp_path / "cal.toml", scores)
    assert list(area_scores) == ["route"]
    text = ri.calibration(intersection, tmp_path / "cal.toml", scores, area_scores=area_scores)
    assert (
        "| Rows | Measure | n | Median |error|, `subject` | Median |error|, `route` | "
        "Largest |error|, `subject` | Largest |error|, `route` |"
    ) in text
    assert (
        "| Typical, platoon arrivals | delay (s/veh) | 3 | 50.0 % | 25.0 % | 60.0 % | 40.0 % |"
    ) in text
    assert (
        "Typical, median |error| over 3 rows **25.0 %** in `route` against 50.0 % in "
        "`subject` (25.0 points better; the closer in 2 of the 3 rows: 1-2, 2-1); QL-B, "
        "median |error| over 1 rows **20.0 %** in `route`"
    ) in text
    assert (
        "| 1-2 | Typ | 30.00 | 15.00 [14.00, 16.00] | 27.00 [26.00, 28.00] | -50.0 % | "
        "-10.0 % | 4.00 / 0.40 / 0.90 |"
    ) in text
    assert "| 1-4 | Typ | 13.00 | 11.70 [10.70, 12.70] | 18.20 [17.20, 19.20] |" in text
    # the rows say where they were scored, not the intersection (a copy set to route)
    copy = dataclasses.replace(intersection, evaluation=EvaluationSettings("route"))
    assert ri.calibration(copy, tmp_path / "cal.toml", scores, area_scores=area_scores) == text


def test_uncalibrated_and_missing_scores_are_said(tmp_path):
    hcm = load_intersection("hcm")
    assert "is not calibrated" in ri.calibration(hcm, tmp_path / "hcm.toml", None)
    intersection = write_calibrated(tmp_path, [])
    (tmp_path / "cal.scores.csv").unlink()
    assert "is missing: rerun `make calibrate`" in section(intersection, tmp_path)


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
    table = ri.scenario_1_1(results, "best", cycles)
    r = table[("random", "typical")]
    assert r["runs"] == 2 and r["delay_s"] == 40.0 and r["minor_queue_m"] == 200.0
    assert r["minor_max_outs"] == 7.0 and r["major_max_outs"] == 3.0
    assert (r["major_green_s"], r["minor_green_s"], r["cycle_s"]) == (50.0, 16.0, 72.0)
    timing = load_intersection("hcm").timing
    args = (load_profile("profile1"), timing, 0.2, {"gmax1": 75, "gmax2": 15})
    text = ri.scenario_1_1_section(table, 2400.0, *args)
    row = "| random | Typ | 2 | 40.00 (39.94) | 70.00 | 200.0 | 400 | 3.0 (17) | 7.0 (30) |"
    assert row in text
    # 2,400 veh/h x 15 s / 72 s = 500 veh/h at most on the minor street, against
    # profile 1's 400 veh/h peak + 20 %
    assert "held to its 15 s max serves at most about 500 veh/h" in text
    assert "against the 480 veh/h demanded in the peak" in text
    assert "a 96 s cycle" in text  # 75 + 15 + 2 x (2 s yellow + 1 s all-red)
    assert "Poisson arrivals at 1,620 veh/h" in text
    assert "Parameters here: Typ gmax1 75, gmax2 15." in text
    assert ri.scenario_1_1_section({}, None, *args) == ""


def test_simulator_section_has_the_papers_column_only_for_the_paper():
    from types import SimpleNamespace

    from tuner.experiment.file import load_experiment
    from tuner.site.intersection import SCENARIOS_DIR

    experiment = load_experiment(SCENARIOS_DIR.parent / "studies" / "smoke.toml")
    inputs = SimpleNamespace(
        experiment=experiment, saturation_flow_veh_h=None, sumo_version="SUMO x"
    )
    paper = ri.simulator(inputs, paper=True)
    assert "| | Here | Paper |".replace("| |", "|  |") in paper and "VISSIM" in paper
    own = ri.simulator(inputs, paper=False)
    assert "VISSIM" not in own and "| Simulator | SUMO x, driven through libsumo |" in own
    assert "| Saturation flow | not measured" in own
    assert "| Evaluation area | `subject`: delay and stops at the subject intersection;" in own
