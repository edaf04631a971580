"""tuner.stages.calibration_targets: reading a targets CSV, one simulation per run key,
period targets from the time series, and the objective."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from tuner.errors import InputError
from tuner.simulation.measures import TimeSeriesBin
from tuner.site.intersection import load_intersection
from tuner.stages import calibration_targets as ct

HEADER = ",".join(ct.TARGET_COLUMNS[:11])
DELAY_ROW = '1-1,profile1,1.2,1.2,random,typical,"gmax1=75,gmax2=15",overall,delay_s,39.94,1'
SATURATION_ROW = "sat,,,,,,,,saturation_flow_veh_h,2400,0.5"


def load(tmp_path, *rows, header=HEADER, comments=()):
    path = tmp_path / "targets.csv"
    path.write_text("\n".join([*comments, header, *rows]) + "\n")
    return ct.load_targets(path, load_intersection("hcm"))


def test_targets_load_with_defaults_and_share_one_simulation(tmp_path):
    stops = DELAY_ROW.replace("delay_s,39.94", "stops,3.84")
    delay, stops, saturation = load(tmp_path, DELAY_ROW, stops, SATURATION_ROW)
    assert delay.profile.name == "profile1" and delay.params == (("gmax1", 75.0), ("gmax2", 15.0))
    assert (delay.major_scale, delay.minor_scale, delay.weight) == (1.2, 1.2, 1.0)
    assert saturation.weight == 0.5 and saturation.profile is None
    assert list(ct.groups((delay, stops, saturation)).values()) == [[0, 1], [2]]
    (minor,) = load(tmp_path, '1-1 QL,profile1,,,,ql,"beta=2.5,lb1=55,lb2=10",minor,delay_s,30,')
    assert (minor.major_scale, minor.arrivals, minor.weight, minor.street) == (
        1.0,
        "random",
        1.0,
        "minor",
    )


def test_period_targets_read_the_time_series():
    bins = [
        TimeSeriesBin("major", 0.0, delay_s=10.0, stops=1.0, queue_m=4.0, vehicles=30),
        TimeSeriesBin("major", 300.0, delay_s=20.0, stops=2.0, queue_m=8.0, vehicles=10),
        TimeSeriesBin("minor", 0.0, delay_s=40.0, stops=3.0, queue_m=2.0, vehicles=10),
    ]
    result = SimpleNamespace(time_series=bins)

    def target(street, measure, end_s=600.0):
        return ct.Target(
            "t", None, 1, 1, "random", "typical", (), street, measure, 1.0, 1.0, 0.0, end_s
        )

    assert ct._value(result, target("major", "delay_s")) == pytest.approx(12.5)  # (300+200)/40
    assert ct._value(result, target("overall", "delay_s", 300.0)) == pytest.approx(17.5)
    assert ct._value(result, target("major", "vehicles")) == 40
    assert ct._value(result, target("major", "queue_m")) == pytest.approx(6.0)


def test_a_period_row_loads_and_is_checked(tmp_path):
    header = ",".join(ct.TARGET_COLUMNS)
    (target,) = load(tmp_path, DELAY_ROW + ",0,900", header=header)
    assert (target.begin_s, target.end_s) == (0.0, 900.0)
    with pytest.raises(InputError, match=r"targets\.csv:2: end_s: 950 must be a multiple of 300"):
        load(tmp_path, DELAY_ROW + ",0,950", header=header)
    with pytest.raises(InputError, match=r"targets\.csv:2: end_s: give 0 <= begin_s < end_s"):
        load(tmp_path, DELAY_ROW + ",600,", header=header)


def test_objective_is_the_weighted_rms_relative_error():
    # Observed 10 and 40 with weights 1 and 3, simulated 12 and 36: relative
    # errors +0.2 and -0.1, so E = sqrt((1 * 0.04 + 3 * 0.01) / 4) = 0.132288.
    targets = tuple(SimpleNamespace(value=v, weight=w) for v, w in ((10.0, 1.0), (40.0, 3.0)))
    assert ct.objective_value(targets, [12.0, 36.0]) == pytest.approx(math.sqrt(0.0175))
    assert ct.objective_value(targets, [10.0, 40.0]) == 0.0
    # mean absolute: (1 * 0.2 + 3 * 0.1) / 4 = 0.125
    assert ct.objective_value(targets, [12.0, 36.0], "mean_abs") == pytest.approx(0.125)


@pytest.mark.parametrize(
    ("rows", "message"),
    [
        ([DELAY_ROW.replace("delay_s", "delay")], r'targets\.csv:2: measure: unknown "delay"'),
        ([DELAY_ROW.replace("overall", "east")], r'targets\.csv:2: street: unknown "east"'),
        (
            [DELAY_ROW.replace("profile1", "nowhere")],
            r"targets\.csv:2: profile: unknown profile 'nowhere'",
        ),
        ([DELAY_ROW.replace("39.94", "-3")], r"targets\.csv:2: value: observed values must be > 0"),
        ([DELAY_ROW.replace("39.94", "lots")], r"targets\.csv:2: value: must be a number, got"),
        ([DELAY_ROW.replace("39.94", "nan")], r"targets\.csv:2: value: must be a number"),
        ([DELAY_ROW.replace("1.2,1.2", "-1,1.2")], r"targets\.csv:2: major_scale: must be >= 0"),
        (
            [DELAY_ROW.replace("gmax2=15", "gmax2=2")],
            r"targets\.csv:2: params\.gmax2: 2 s is below the min green",
        ),
        ([DELAY_ROW[:-1] + "0"], r"targets\.csv: weight: every weight is 0"),
        ([DELAY_ROW + ",3"], r"targets\.csv:2: 12 values under a header of 11 columns"),
        ([], r"targets\.csv: no targets"),
    ],
)
def test_bad_rows_name_the_line_and_column(tmp_path, rows, message):
    with pytest.raises(InputError, match=message):
        load(tmp_path, *rows)


def test_errors_give_the_file_line_after_comments(tmp_path):
    comments = ("# observed in 2024", "# by hand", "")
    with pytest.raises(InputError, match=r"targets\.csv:6: measure"):
        load(tmp_path, DELAY_ROW, DELAY_ROW.replace("delay_s", "delay"), comments=comments)


def test_an_unknown_column_is_refused_with_a_suggestion(tmp_path):
    with pytest.raises(
        InputError,
        match=r"targets\.csv:1: wieght: unknown column; did you mean "
        r"weight\?",
    ):
        load(tmp_path, DELAY_ROW, header=HEADER.replace("weight", "wieght"))
