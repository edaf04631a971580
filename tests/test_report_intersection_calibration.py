"""tuner.report.intersection.calibration and .validation: the calibration section, its
targets and the validation rows in each evaluation area."""

from __future__ import annotations

import csv
import dataclasses

from tuner.report.inputs import load_area_scores, load_scores
from tuner.report.intersection.calibration import calibration
from tuner.site.intersection import EvaluationSettings, load_intersection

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
    return calibration(intersection, tmp_path / "cal.toml", scores, paper)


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
    text = calibration(intersection, tmp_path / "cal.toml", scores, area_scores=area_scores)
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
    assert calibration(copy, tmp_path / "cal.toml", scores, area_scores=area_scores) == text


def test_uncalibrated_and_missing_scores_are_said(tmp_path):
    hcm = load_intersection("hcm")
    assert "is not calibrated" in calibration(hcm, tmp_path / "hcm.toml", None)
    intersection = write_calibrated(tmp_path, [])
    (tmp_path / "cal.scores.csv").unlink()
    assert "is missing: rerun `make calibrate`" in section(intersection, tmp_path)
