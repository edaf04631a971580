"""tuner.calibration: target files, the objective, bad input, and a smoke calibration."""

from __future__ import annotations

import csv
import math
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import optuna
import pytest

from tuner import calibration as cal
from tuner.errors import InputError
from tuner.scenario import INTERSECTIONS_DIR, load_intersection

TUNER = [sys.executable, "-m", "tuner.cli"]
HEADER = ",".join(cal.TARGET_COLUMNS[:11])
DELAY_ROW = '1-1,profile1,1.2,1.2,random,typical,"gmax1=75,gmax2=15",overall,delay_s,39.94,1'
SATURATION_ROW = "sat,,,,,,,,saturation_flow_veh_h,2400,0.5"
VALIDATION_ROW = '1-1 QL,profile1,1.2,1.2,random,ql,"beta=2.5,lb1=55,lb2=10",minor,delay_s,30.0,'


def write_calibration(tmp_path: Path, *, rows=(DELAY_ROW, SATURATION_ROW), space=None,
                      extra: str = "", trials: int = 2) -> Path:  # fmt: skip
    (tmp_path / "targets.csv").write_text("\n".join([HEADER, *rows]) + "\n")
    (tmp_path / "validation.csv").write_text("\n".join([HEADER, VALIDATION_ROW]) + "\n")
    space = space or "step_length_s = [0.5, 1.0]\ntau = [1.0, 1.3]\nstartupDelay = [0.0, 1.0]"
    path = tmp_path / "cal.toml"
    path.write_text(
        'name = "mini"\nbase = "hcm"\ntargets = "targets.csv"\nvalidation = "validation.csv"\n'
        f'output = "mini.toml"\ntrials = {trials}\npruner = "none"\n'
        "training_seeds = { count = 1 }\nheldout_seeds = { first = 100, count = 2 }\n"
        f"horizon_s = 300\n{extra}\n[space]\n{space}\n"
    )
    return path


def test_objective_is_the_weighted_rms_relative_error():
    # Observed 10 and 40 with weights 1 and 3, simulated 12 and 36: relative
    # errors +0.2 and -0.1, so E = sqrt((1 * 0.04 + 3 * 0.01) / 4) = 0.132288.
    targets = tuple(SimpleNamespace(value=v, weight=w) for v, w in ((10.0, 1.0), (40.0, 3.0)))
    assert cal.objective_value(targets, [12.0, 36.0]) == pytest.approx(math.sqrt(0.0175))
    assert cal.objective_value(targets, [10.0, 40.0]) == 0.0
    # mean absolute: (1 * 0.2 + 3 * 0.1) / 4 = 0.125
    assert cal.objective_value(targets, [12.0, 36.0], "mean_abs") == pytest.approx(0.125)


def test_targets_load_with_defaults_and_share_one_simulation(tmp_path):
    rows = [DELAY_ROW, DELAY_ROW.replace("delay_s,39.94", "stops,3.84"), SATURATION_ROW]
    c = cal.load_calibration(write_calibration(tmp_path, rows=rows))
    delay, stops, saturation = c.targets
    assert delay.profile.name == "profile1" and delay.params == (("gmax1", 75.0), ("gmax2", 15.0))
    assert saturation.weight == 0.5 and saturation.profile is None
    groups = cal.groups(c.targets)
    assert list(groups.values()) == [[0, 1], [2]]  # delay and stops from one run
    assert c.validation[0].weight == 1.0 and c.validation[0].street == "minor"
    assert c.output == (tmp_path / "mini.toml").resolve()


def test_settings_apply_step_and_vtype_attributes():
    c = SimpleNamespace(base=load_intersection("hcm"))
    intersection = cal.Calibration.settings(c, {"step_length_s": 0.5, "tau": 0.8, "minGap": 2.0})
    assert intersection.simulation.step_length_s == 0.5
    assert intersection.simulation.vehicle == {"sigma": 0.3, "tau": 0.8, "minGap": 2.0}
    assert intersection.geometry == c.base.geometry


def test_period_targets_read_the_time_series():
    bins = [
        {"street": "major", "begin_s": 0.0, "delay_s": 10.0, "stops": 1.0, "queue_m": 4.0,
         "vehicles": 30},
        {"street": "major", "begin_s": 300.0, "delay_s": 20.0, "stops": 2.0, "queue_m": 8.0,
         "vehicles": 10},
        {"street": "minor", "begin_s": 0.0, "delay_s": 40.0, "stops": 3.0, "queue_m": 2.0,
         "vehicles": 10},
    ]  # fmt: skip
    result = SimpleNamespace(time_series=bins)

    def target(street, measure, end_s=600.0):
        return cal.Target("t", None, 1, 1, "random", "typical", (), street, measure, 1.0, 1.0,
                          0.0, end_s)  # fmt: skip

    assert cal._value(result, target("major", "delay_s")) == pytest.approx(12.5)  # (300+200)/40
    assert cal._value(result, target("overall", "delay_s", 300.0)) == pytest.approx(17.5)
    assert cal._value(result, target("major", "vehicles")) == 40
    assert cal._value(result, target("major", "queue_m")) == pytest.approx(6.0)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"space": "tau = [1.0, 1.3]\nspeed = [1, 2]"}, r"space\.speed: unknown vType attribute"),
        ({"space": "tau = [1.3, 1.0]"}, r"space\.tau: need 0 <= low < high"),
        ({"space": "step_length_s = [0.5, 1.0]\ntau = [0.6, 1.2]"},
         r"space\.tau: 0\.6 s can fall below the step length 1 s"),
        ({"rows": [DELAY_ROW.replace("delay_s", "delay")]}, r"targets\.csv:2: measure: unknown"),
        ({"rows": [DELAY_ROW.replace("overall", "east")]}, r"targets\.csv:2: street: unknown"),
        ({"rows": [DELAY_ROW.replace("profile1", "nowhere")]},
         r"targets\.csv:2: profile: unknown profile 'nowhere'"),
        ({"rows": [DELAY_ROW.replace("39.94", "-3")]}, r"targets\.csv:2: value: .* must be > 0"),
        ({"rows": [DELAY_ROW.replace("gmax2=15", "gmax2=2")]},
         r"targets\.csv:2: params\.gmax2: 2 s is below the min green"),
        ({"rows": []}, r"targets\.csv: no targets"),
        ({"extra": "colour = 1"}, r"cal\.toml\.colour: unknown field"),
        ({"extra": 'objective = "max"'}, r"cal\.toml\.objective: unknown 'max'"),
        ({"extra": 'start = { tau = 5.0 }'}, r"start\.tau: 5\.0 is outside"),
    ],
)  # fmt: skip
def test_bad_calibration_input_names_the_field(tmp_path, change, message):
    with pytest.raises(InputError, match=message):
        cal.load_calibration(write_calibration(tmp_path, **change))


def test_bad_input_via_cli_is_one_line_exit_2(tmp_path):
    path = write_calibration(tmp_path, space="sigma = [0.5, 0.1]")
    out = subprocess.run([*TUNER, "calibrate", str(path)], capture_output=True, text=True)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "space.sigma" in out.stderr, out.stderr


def test_intersection_file_rejects_tau_below_the_step(tmp_path):
    text = (INTERSECTIONS_DIR / "hcm.toml").read_text()
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("step_length_s = 1.0", "step_length_s = 1.5"))
    with pytest.raises(InputError, match=r"vehicle\.tau: 1 s is below the step length 1\.5 s"):
        load_intersection(path)


@pytest.mark.sumo
def test_smoke_calibration_writes_a_usable_intersection_and_resumes(tmp_path):
    path = write_calibration(tmp_path, extra='start = { step_length_s = 0.5, tau = 1.0 }')
    out = subprocess.run([*TUNER, "calibrate", str(path), "--jobs", "2"], capture_output=True,
                         text=True, cwd=tmp_path)  # fmt: skip
    assert out.returncode == 0, out.stderr
    calibrated = load_intersection(tmp_path / "mini.toml")
    provenance = calibrated.calibration
    assert provenance["source"] == "cal.toml" and provenance["trials"] == 2
    assert 1500 < provenance["saturation_flow_veh_h"] < 3000
    assert calibrated.geometry == load_intersection("hcm").geometry
    study = optuna.load_study(study_name="mini", storage=f"sqlite:///{tmp_path / 'cal.db'}")
    first = study.trials[0]
    assert first.user_attrs["start"] and first.params["tau"] == 1.0  # the [start] point
    best = study.best_trial.params
    assert calibrated.simulation.step_length_s == best["step_length_s"]
    assert calibrated.simulation.vehicle["tau"] == pytest.approx(best["tau"], abs=5e-4)
    with open(tmp_path / "mini.scores.csv") as handle:
        scores = list(csv.DictReader(handle))
    assert [(r["role"], r["measure"]) for r in scores] == [
        ("calibration", "delay_s"), ("calibration", "saturation_flow_veh_h"),
        ("validation", "delay_s"),
    ]  # fmt: skip
    assert all(r["seeds"] == "2" for r in scores)
    journal = tmp_path / "mini.journal.jsonl"
    runs = len(journal.read_text().splitlines())
    assert runs == 3 * 2  # three simulations (two targets' runs and the validation's) x 2 seeds

    # Resume to 3 trials: one more trial; scores of unchanged settings come from the journal.
    out = subprocess.run([*TUNER, "calibrate", str(path), "--trials", "3"], capture_output=True,
                         text=True, cwd=tmp_path)  # fmt: skip
    assert out.returncode == 0, out.stderr
    study = optuna.load_study(study_name="mini", storage=f"sqlite:///{tmp_path / 'cal.db'}")
    assert len(study.trials) == 3
    assert load_intersection(tmp_path / "mini.toml").calibration["trials"] == 3
    same = study.best_trial.number != 2
    assert (len(journal.read_text().splitlines()) == runs) == same
